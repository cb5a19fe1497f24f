#version 330 core
// Lab 08, view compare (阴影测试阶段, the lecture's picture): each point projected into the
// shadow map; kCompareGreen where its depth about equals the map's (your shadowTest() says lit:
// the light sees it), the scene unshadowed where it does not (something nearer: the shadow).
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"
#include "08_shadow_mapping/shadow_mapping.glsl"

in vec4 vLightClip;
uniform sampler2D uShadowMap;
uniform float uBias;
uniform float uSlopeBias;
uniform bool uSlopeScaled;
uniform vec3 uCompareGreen;
out vec4 fragColour;

void main() {
    vec3 n = surfaceNormal(), l = normalize(uLight.position - vWorldPosition);
    float bias = uSlopeScaled ? slopeScaledBias(n, l, uBias, uSlopeBias) : uBias;
    bool seenByLight = shadowTest(uShadowMap, shadowCoordinates(vLightClip), bias) > 0.5;
    vec3 shaded = blinnPhong(uMaterial, uLight, uAmbientIntensity, vWorldPosition, n, uEye);
    fragColour = vec4(seenByLight ? uCompareGreen : shaded, 1.0);
}
