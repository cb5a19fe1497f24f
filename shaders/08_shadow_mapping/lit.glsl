// Lab 08's lit surfaces: the lab 03 Blinn-Phong (yours) with its direct part times the
// visibility V (scene.h: L = ka Ia + V (Ld + Ls)), V as the stage file's SHADOW_MODE says:
//   0 none (V = 1), 1 one shadow test, 2 PCF, 3 PCSS (your shadow_mapping.glsl),
//   4 the ray-traced V read from uTracedVisibility at this pixel,
//   5 not the shading but |V_PCSS - V_traced| as grey where the surface faces the light.
// A compile-time choice: on llvmpipe a uniform branch costs every branch's work.
// Everything in WORLD space but vLightClip (LIGHT CLIP space).
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"
#include "08_shadow_mapping/shadow_mapping.glsl"

in vec4 vLightClip;

uniform sampler2D uShadowMap;
uniform float uBias;            // shadow-map depth
uniform float uSlopeBias;       // times tan(theta), when uSlopeScaled (already scaled to the map's texels)
uniform bool uSlopeScaled;
uniform float uPcfRadius;       // texels
uniform float uLightSizeTexels; // PCSS: the light's side in texels at the near plane
uniform vec2 uLightNearFar;     // PCSS: the spot light camera's planes
uniform sampler2D uTracedVisibility;  // modes 4, 5: V per pixel of the panel
uniform vec2 uPanelOrigin;            // the panel's bottom-left pixel
uniform bool uMarkPenumbra;     // soft view: umbra and penumbra tinted
uniform vec3 uUmbraColour;
uniform vec3 uPenumbraColour;

out vec4 fragColour;

const float kPcssBiasReach = 4.0;  // texels

float tracedVisibility() {
    return texelFetch(uTracedVisibility, ivec2(gl_FragCoord.xy - uPanelOrigin), 0).r;
}

float shadowMapVisibility(vec3 n, vec3 l) {
    vec3 coords = shadowCoordinates(vLightClip);
    // A kernel r texels wide reaches r times as far over a sloped surface: r times the slope bias.
#if SHADOW_MODE == 2
    float reach = max(1.0, uPcfRadius);
#elif SHADOW_MODE == 3 || SHADOW_MODE == 5
    float reach = kPcssBiasReach;  // a typical penumbra's kernel
#else
    float reach = 1.0;
#endif
    float bias = uSlopeScaled ? slopeScaledBias(n, l, uBias, uSlopeBias * reach) : uBias;
#if SHADOW_MODE == 1
    return shadowTest(uShadowMap, coords, bias);
#elif SHADOW_MODE == 2
    return pcf(uShadowMap, coords, bias, uPcfRadius);
#else
    // The blockers that hide part of the light from a receiver at dR lie within this radius:
    // the cone from the receiver to the light's edges, where it meets the near plane.
    float dR = lightDistance(coords.z, uLightNearFar);
    float search = 0.5 * uLightSizeTexels * (dR - uLightNearFar.x) / dR;
    return pcss(uShadowMap, coords, bias, search, uLightSizeTexels, uLightNearFar);
#endif
}

void main() {
    vec3 n = surfaceNormal();
    vec3 l = normalize(uLight.position - vWorldPosition);
#if SHADOW_MODE == 0
    float V = 1.0;
#elif SHADOW_MODE == 4
    float V = tracedVisibility();
#else
    float V = shadowMapVisibility(n, l);
#endif
#if SHADOW_MODE == 5
    fragColour = vec4(vec3(dot(n, l) > 0.0 ? abs(V - tracedVisibility()) : 0.0), 1.0);
#else
    vec3 direct = blinnPhong(uMaterial, uLight, vec3(0.0), vWorldPosition, n, uEye);  // Ld + Ls
    vec3 colour = uMaterial.ka * uAmbientIntensity + V * direct;
    if (uMarkPenumbra && dot(n, l) > 0.0) {
        if (V <= 0.0) colour = mix(colour, uUmbraColour, 0.5);         // 本影 umbra
        else if (V < 1.0) colour = mix(colour, uPenumbraColour, 0.5);  // 半影 penumbra
    }
    fragColour = vec4(colour, 1.0);
#endif
}
