// Lab 08 — 阴影贴图 Shadow mapping: is this point seen by the light?
// YOUR FILE: fill in the seven TODOs. The shaders that call them are given (lit.glsl and its
// lit_*.frag stage files, compare.frag).
//
// The key idea: a point NOT in shadow is seen both by the light and by the camera. Pass 1
// rendered the scene's depth from the light into the shadow map; here, in pass 2, each point
// the camera sees is projected into the light's view and its depth compared with the map's:
// equal, the light sees it (lit, V = 1); farther, something nearer hid it (in shadow, V = 0).
//
// Spaces: LIGHT CLIP space is the light camera's clip space (light_camera.h); SHADOW-MAP
// space is [0, 1]^3: xy the map's texture coordinates, z the depth the map stores. Vectors
// (n, l) are in WORLD space and unit length. V is 1 lit, 0 in shadow.
//
// Run:   ./sandbox run 08_shadow_mapping --view compare
// Check: ./sandbox check 8
#include "08_shadow_mapping/light_depth.glsl"

// Light clip space -> shadow-map space: the perspective divide (xyz / w), then [-1, 1] -> [0, 1].
vec3 shadowCoordinates(vec4 lightClip) {
    // TODO
    return vec3(0.5, 0.5, 0.0);  // the starter: every point at the map's centre, nearest of all
}

// One shadow test (阴影测试): V = 0 where the point's depth, less the bias, is farther than the
// map's depth at its xy, else 1. A point beyond the light's far plane (z > 1) is lit: nothing
// the map saw can hide it. (Points beside the map read depth 1, the border: lit as well.)
float shadowTest(sampler2D shadowMap, vec3 coords, float bias) {
    // TODO
    return 1.0;  // the starter: everything lit, no shadows
}

// The slope-scaled bias: a surface at angle theta to the light (cos theta = n . l) changes
// depth by about tan(theta) per texel, so bias = constantBias + slopeBias * tan(theta), with
// n . l clamped to at least kMinCosine (tan grows without bound at grazing light).
const float kMinCosine = 0.05;
float slopeScaledBias(vec3 n, vec3 l, float constantBias, float slopeBias) {
    // TODO
    return constantBias;  // the starter: the constant bias only
}

// PCF (percentage-closer filtering): the AVERAGE OF THE SHADOW TESTS (not of the depths) over
// a (2 kTaps + 1) x (2 kTaps + 1) grid of points spread evenly over [-radius, radius]^2
// TEXELS around coords.xy (texel size from textureSize); radius 0 is one test.
const int kTaps = 3;
float pcf(sampler2D shadowMap, vec3 coords, float bias, float radiusTexels) {
    // TODO
    return shadowTest(shadowMap, coords, bias);  // the starter: one tap, hard
}

// PCSS step 1, the blocker search: the average map depth of the texels NEARER than the
// receiver (map depth < coords.z - bias) over the same grid spread over [-radius, radius]^2
// texels; -1 where none is (no blocker: fully lit).
float blockerDepth(sampler2D shadowMap, vec3 coords, float bias, float radiusTexels) {
    // TODO
    return -1.0;  // the starter: never a blocker
}

// PCSS step 2, the penumbra's width at the receiver, from similar triangles (parallel planes:
// the light of size lightSize at distance 0, the blocker at dBlocker, the receiver at dReceiver,
// distances from the light):
//     w = (dReceiver - dBlocker) * lightSize / dBlocker.
float penumbraWidth(float dReceiver, float dBlocker, float lightSize) {
    // TODO
    return 0.0;  // the starter: no penumbra
}

// PCSS (percentage-closer soft shadows), for the spot light (a perspective light camera with
// the planes nearFar): dR = lightDistance(coords.z, nearFar) (light_depth.glsl: map depths are
// not distances); the blocker search over searchTexels; no blocker: lit (1); else the blocker's
// distance dB, and PCF with the radius kPenumbraToRadius * penumbraWidth(dR, dB, lightSizeTexels)
// * nearFar.x / dR texels: w is the penumbra's whole width, and PCF of radius r blends over
// 2 r (from -r to r); the light's size is measured in texels at the near plane, and a texel
// there covers dR / near times as much at the receiver.
const float kPenumbraToRadius = 0.5;
float pcss(sampler2D shadowMap, vec3 coords, float bias, float searchTexels, float lightSizeTexels, vec2 nearFar) {
    // TODO
    return pcf(shadowMap, coords, bias, 0.0);  // the starter: hard
}
