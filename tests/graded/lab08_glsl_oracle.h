#pragma once
// Lab 08's GLSL formulas in C++ (hidden: they state the answers), on the tests' depth maps as
// GL_NEAREST with GL_REPEAT reads them (public/lab08_inputs.h), and the knobs their typical
// wrong versions turn. Vectors n and l in WORLD space, unit; coords in SHADOW-MAP space;
// radii in texels; distances in LIGHT VIEW units.
#include <cmath>

#include <glm/glm.hpp>

#include "public/lab08_inputs.h"

namespace lab08_oracle {

using lab08::DepthMap;

// The perspective divide, then [-1, 1] -> [0, 1].
inline glm::vec3 shadowCoordinates(const glm::vec4& lightClip) { return glm::vec3(lightClip) / lightClip.w * 0.5f + 0.5f; }

// V = 0 where coords.z - bias is farther than the map's depth at coords.xy; 1 beyond the far plane.
inline float shadowTest(const DepthMap& map, const glm::vec3& coords, float bias) {
    if (coords.z > lab08::kFarPlaneDepth) return 1.0f;
    return coords.z - bias > map.depthAt(glm::vec2(coords)) ? 0.0f : 1.0f;
}

// constantBias + slopeBias tan(theta), cos(theta) = n . l clamped to [kMinCosine, 1].
inline float clampedTangent(const glm::vec3& n, const glm::vec3& l) {
    const float c = glm::clamp(glm::dot(n, l), lab08::kMinCosine, 1.0f);
    return std::sqrt(1.0f - c * c) / c;
}
inline float slopeScaledBias(const glm::vec3& n, const glm::vec3& l, float constantBias, float slopeBias) {
    return constantBias + slopeBias * clampedTangent(n, l);
}

// The average of the shadow tests over the kernel's grid (lab08::kernelGrid).
inline float pcf(const DepthMap& map, const glm::vec3& coords, float bias, float radiusTexels) {
    float lit = 0.0f;
    for (const glm::vec2& tap : lab08::kernelGrid(map, glm::vec2(coords), radiusTexels))
        lit += shadowTest(map, glm::vec3(tap, coords.z), bias);
    return lit / float(lab08::kGridTaps);
}

// The average depth of the grid's texels nearer than coords.z - bias; kNoBlocker where none is.
inline float blockerDepth(const DepthMap& map, const glm::vec3& coords, float bias, float radiusTexels) {
    float sum = 0.0f;
    int blockers = 0;
    for (const glm::vec2& tap : lab08::kernelGrid(map, glm::vec2(coords), radiusTexels)) {
        const float d = map.depthAt(tap);
        if (d < coords.z - bias) sum += d, ++blockers;
    }
    return blockers == 0 ? lab08::kNoBlocker : sum / float(blockers);
}

// Similar triangles: the whole penumbra's width at the receiver.
inline float penumbraWidth(float dReceiver, float dBlocker, float lightSize) {
    return (dReceiver - dBlocker) * lightSize / dBlocker;
}

// PCF's radius is half the penumbra (it blends over twice its radius).
constexpr float kPenumbraToRadius = 0.5f;
// PCSS's PCF radius (texels) at coords once the blocker's depth is known.
inline float pcssRadius(const glm::vec3& coords, float blocker, float lightSizeTexels, glm::vec2 nearFar) {
    const float dR = lab08::lightDistance(coords.z, nearFar), dB = lab08::lightDistance(blocker, nearFar);
    return kPenumbraToRadius * penumbraWidth(dR, dB, lightSizeTexels) * nearFar.x / dR;
}
inline float pcss(const DepthMap& map, const glm::vec3& coords, float bias, float searchTexels, float lightSizeTexels,
                  glm::vec2 nearFar) {
    const float blocker = blockerDepth(map, coords, bias, searchTexels);
    if (blocker < 0.0f) return 1.0f;
    return pcf(map, coords, bias, pcssRadius(coords, blocker, lightSizeTexels, nearFar));
}

}  // namespace lab08_oracle
