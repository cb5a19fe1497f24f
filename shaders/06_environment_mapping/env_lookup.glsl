// Lab 06: the environment in a direction, through the encoding the stage file picks with
// `#define ENV_LOOKUP` before including this (not a student file: it calls the student's
// functions of environment.glsl). Directions in WORLD space. A compile-time choice, not a
// uniform: llvmpipe runs every branch of an `if` on a uniform, all five lookups per pixel.
#include "06_environment_mapping/environment.glsl"

uniform sampler2DArray uEnvFaces;   // the cube's faces as layers, for cubeLookup()
uniform sampler2D uEnvLatLong;      // the lat-long map, mipmapped, repeating in u
uniform sampler2D uEnvProbe;        // the mirror-ball probe
uniform samplerCube uEnvCube;       // the cube map, for GL's own lookup
uniform float uEnvLod;              // kCubeAtLod: the mip level

// The values of ENV_LOOKUP (env_draw.h, Lookup).
const int kCubeByHand = 0;
const int kLatLong = 1;
const int kProbe = 2;
const int kCube = 3;
const int kCubeAtLod = 4;
const int kLookup = ENV_LOOKUP;  // a constant: the compiler drops the other branches

// The lat-long map at latLongUv(d). At the seam (u jumps from 1 to 0 between neighbouring
// pixels) the screen derivatives of u are huge and GL would pick the coarsest mip level, a
// one-pixel line; the derivatives of u shifted by half a turn have no jump there, so each
// pixel takes whichever of the two is smaller.
vec3 latLongEnvironment(vec3 d) {
    vec2 uv = latLongUv(d);
    vec2 shifted = vec2(fract(uv.x + 0.5), uv.y);
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    vec2 dxShifted = dFdx(shifted), dyShifted = dFdy(shifted);
    if (abs(dxShifted.x) < abs(dx.x)) dx.x = dxShifted.x;
    if (abs(dyShifted.x) < abs(dy.x)) dy.x = dyShifted.x;
    return textureGrad(uEnvLatLong, uv, dx, dy).rgb;
}

vec3 environment(vec3 d) {
    if (kLookup == kCubeByHand) return cubeLookup(uEnvFaces, d).rgb;
    if (kLookup == kLatLong) return latLongEnvironment(d);
    if (kLookup == kProbe) return texture(uEnvProbe, mirrorBallUv(d)).rgb;
    if (kLookup == kCubeAtLod) return textureLod(uEnvCube, d, uEnvLod).rgb;
    return texture(uEnvCube, d).rgb;
}
