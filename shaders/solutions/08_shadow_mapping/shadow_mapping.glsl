// Lab 08 — the reference solution of shadow_mapping.glsl.
#include "08_shadow_mapping/light_depth.glsl"

vec3 shadowCoordinates(vec4 lightClip) {
    return lightClip.xyz / lightClip.w * 0.5 + 0.5;
}

float shadowTest(sampler2D shadowMap, vec3 coords, float bias) {
    if (coords.z > 1.0) return 1.0;
    return coords.z - bias > texture(shadowMap, coords.xy).r ? 0.0 : 1.0;
}

const float kMinCosine = 0.05;
float slopeScaledBias(vec3 n, vec3 l, float constantBias, float slopeBias) {
    float c = clamp(dot(n, l), kMinCosine, 1.0);
    return constantBias + slopeBias * sqrt(1.0 - c * c) / c;
}

const int kTaps = 3;
float pcf(sampler2D shadowMap, vec3 coords, float bias, float radiusTexels) {
    vec2 step = radiusTexels / float(kTaps) / vec2(textureSize(shadowMap, 0));
    float lit = 0.0;
    for (int i = -kTaps; i <= kTaps; ++i)
        for (int j = -kTaps; j <= kTaps; ++j)
            lit += shadowTest(shadowMap, vec3(coords.xy + vec2(i, j) * step, coords.z), bias);
    return lit / float((2 * kTaps + 1) * (2 * kTaps + 1));
}

float blockerDepth(sampler2D shadowMap, vec3 coords, float bias, float radiusTexels) {
    vec2 step = radiusTexels / float(kTaps) / vec2(textureSize(shadowMap, 0));
    float sum = 0.0;
    int blockers = 0;
    for (int i = -kTaps; i <= kTaps; ++i)
        for (int j = -kTaps; j <= kTaps; ++j) {
            float d = texture(shadowMap, coords.xy + vec2(i, j) * step).r;
            if (d < coords.z - bias) {
                sum += d;
                ++blockers;
            }
        }
    return blockers == 0 ? -1.0 : sum / float(blockers);
}

float penumbraWidth(float dReceiver, float dBlocker, float lightSize) {
    return (dReceiver - dBlocker) * lightSize / dBlocker;
}

const float kPenumbraToRadius = 0.5;
float pcss(sampler2D shadowMap, vec3 coords, float bias, float searchTexels, float lightSizeTexels, vec2 nearFar) {
    float blocker = blockerDepth(shadowMap, coords, bias, searchTexels);
    if (blocker < 0.0) return 1.0;
    float dR = lightDistance(coords.z, nearFar), dB = lightDistance(blocker, nearFar);
    return pcf(shadowMap, coords, bias, kPenumbraToRadius * penumbraWidth(dR, dB, lightSizeTexels) * nearFar.x / dR);
}
