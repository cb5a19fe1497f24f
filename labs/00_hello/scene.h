#pragma once
// Lab 00's scene, shared with its tests: three flat-coloured cards at different depths.
// Every position is in world space; the camera looks down world -z.
#include <array>

#include <glm/glm.hpp>

namespace hello {

struct Card {
    glm::vec3 centre;    // world space
    glm::vec2 halfSize;  // half width (x) and half height (y)
    glm::vec3 colour;    // linear RGB, written unlit
};

// Drawn in this order, nearest first: without the depth test the card drawn last wins
// wherever cards overlap, so the farthest (blue) wrongly covers the others.
inline const std::array<Card, 3> kCards = {{
    {{-0.35f, 0.25f, 0.6f}, {0.55f, 0.45f}, {0.90f, 0.20f, 0.15f}},  // red, nearest
    {{0.00f, 0.00f, 0.0f}, {0.55f, 0.45f}, {0.20f, 0.75f, 0.25f}},   // green
    {{0.35f, -0.25f, -0.6f}, {0.55f, 0.45f}, {0.15f, 0.35f, 0.90f}}, // blue, farthest
}};

inline const glm::vec3 kEye{0.0f, 0.0f, 3.5f};  // world space
inline const glm::vec3 kTarget{0.0f, 0.0f, 0.0f};
constexpr float kFovYDegrees = 45.0f;
// A tight near/far pair so the depth view spreads the cards over the grey range.
constexpr float kNear = 2.0f;
constexpr float kFar = 5.0f;

inline const glm::vec3 kClearColour{0.08f, 0.08f, 0.10f};
// The depth view clears to white: the depth buffer's far value (1.0).
inline const glm::vec3 kDepthClearColour{1.0f, 1.0f, 1.0f};

}  // namespace hello
