#pragma once
// Lab 06's GLSL formulas in C++ (hidden: they state the answers), and the typical wrong ones.
// Every direction in WORLD space; none needs unit length unless said.
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

namespace lab06_oracle {

// r = 2 (n . v) n - v for unit n and v (v towards the camera).
inline glm::vec3 reflectDirection(const glm::vec3& n, const glm::vec3& v) { return 2.0f * glm::dot(n, v) * n - v; }

// texture.h's lat-long convention: u = atan(x, -z) / (2 pi) + 0.5, v = asin(y) / pi + 0.5, d normalised.
inline glm::vec2 latLongUv(const glm::vec3& d) {
    const glm::vec3 u = glm::normalize(d);
    return {std::atan2(u.x, -u.z) / glm::two_pi<float>() + 0.5f,
            std::asin(glm::clamp(u.y, -1.0f, 1.0f)) / glm::pi<float>() + 0.5f};
}

// scene.h's probe: n half-way between r and +Z; r = -Z is the rim, (0.5, 1).
inline glm::vec2 mirrorBallUv(const glm::vec3& r, bool plusOne = true) {
    const glm::vec3 u = glm::normalize(r);
    const float zz = plusOne ? u.z + 1.0f : u.z;
    const float m = 2.0f * std::sqrt(u.x * u.x + u.y * u.y + zz * zz);
    if (m == 0.0f) return {0.5f, 1.0f};
    return {u.x / m + 0.5f, u.y / m + 0.5f};
}

// The face (GL order 0 +X, 1 -X, ... 5 -Z): of the largest |component|, a tie to the first of
// `order` (GL on Mesa: Z, then Y, then X); the sign + when the component is >= 0.
inline int cubeFace(const glm::vec3& d, const glm::ivec3& order = {2, 1, 0}) {
    const glm::vec3 a = glm::abs(d);
    for (int k = 0; k < 3; ++k) {
        const int axis = order[k];
        bool largest = true;
        for (int other = 0; other < 3; ++other)
            if (other != axis && a[axis] < a[other]) largest = false;
        if (largest) return 2 * axis + (d[axis] >= 0.0f ? 0 : 1);
    }
    return 4;  // unreachable: some axis is largest
}

// GL's table (sc, tc, ma) for a face, then s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.
inline glm::vec3 scTcMa(const glm::vec3& d, int face) {
    switch (face) {
        case 0: return {-d.z, -d.y, d.x};
        case 1: return {d.z, -d.y, d.x};
        case 2: return {d.x, d.z, d.y};
        case 3: return {d.x, -d.z, d.y};
        case 4: return {d.x, -d.y, d.z};
        default: return {-d.x, -d.y, d.z};
    }
}
inline glm::vec2 cubeFaceUv(const glm::vec3& d, int face) {
    const glm::vec3 c = scTcMa(d, face);
    return (glm::vec2(c) / std::abs(c.z) + 1.0f) / 2.0f;
}

// The texel of an N x N face (texture.h: row 0 at the bottom, t = 1 - (y + 0.5) / N) that
// GL_NEAREST with GL_CLAMP_TO_EDGE reads at (s, t).
inline glm::ivec2 nearestTexel(glm::vec2 st, int size) {
    const glm::ivec2 i = glm::clamp(glm::ivec2(glm::floor(st * float(size))), glm::ivec2(0), glm::ivec2(size - 1));
    return {i.x, size - 1 - i.y};
}

}  // namespace lab06_oracle
