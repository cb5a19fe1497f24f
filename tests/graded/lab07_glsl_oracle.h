#pragma once
// Lab 07's GLSL formulas in C++, in double (hidden: they state the answers), and the height
// lookups they read: GL_NEAREST and GL_LINEAR (GL 3.3 core, 3.8.11) with GL_REPEAT. TANGENT
// space: x along T (+u), y along B (+v), z along N; everything else in WORLD space.
#include <cmath>
#include <functional>
#include <glm/glm.hpp>

#include "image/image.h"

namespace lab07_oracle {

constexpr double kMaxLevel = 255.0;

// A height map's h(u, v) as a lookup reads it, in [0, 1].
using Lookup = std::function<double(glm::dvec2 uv)>;

// Texel i of a row or column of n, GL_REPEAT: i mod n, negative i too.
inline int repeat(int i, int n) { return ((i % n) + n) % n; }
inline double texel(const sandbox::Image& map, int x, int y) {
    return double(map.at(repeat(x, map.width), repeat(y, map.height)).r) / kMaxLevel;
}
// GL_NEAREST: the texel uv is in.
inline double nearestHeight(const sandbox::Image& map, glm::dvec2 uv) {
    const glm::dvec2 st = uv * glm::dvec2(map.width, map.height);
    return texel(map, int(std::floor(st.x)), int(std::floor(st.y)));
}
// GL_LINEAR: measured from the texel centres, the four around st = uv size - 0.5, weighted.
inline double linearHeight(const sandbox::Image& map, glm::dvec2 uv) {
    const glm::dvec2 st = uv * glm::dvec2(map.width, map.height) - 0.5;
    const glm::dvec2 i0 = glm::floor(st), f = st - i0;
    const int x = int(i0.x), y = int(i0.y);
    const double bottom = glm::mix(texel(map, x, y), texel(map, x + 1, y), f.x);
    const double top = glm::mix(texel(map, x, y + 1), texel(map, x + 1, y + 1), f.x);
    return glm::mix(bottom, top, f.y);
}

// dU = kh kn (h(u + step.x, v) - h(u, v)), dV = kh kn (h(u, v + step.y) - h(u, v)); the
// lecture's step is one texel, (1/w, 1/h).
inline glm::dvec2 heightDifferences(const Lookup& h, glm::dvec2 uv, glm::dvec2 step, double khkn) {
    const double here = h(uv);
    return khkn * glm::dvec2(h(uv + glm::dvec2(step.x, 0.0)) - here, h(uv + glm::dvec2(0.0, step.y)) - here);
}

// n_t = normalize(-dU, -dV, 1), TANGENT space.
inline glm::dvec3 tangentSpaceNormal(glm::dvec2 d) { return glm::normalize(glm::dvec3(-d, 1.0)); }

// The columns T, B, N: N = normalize(normal), T = the tangent made perpendicular to N
// (Gram-Schmidt) and normalised, B = w cross(N, T).
inline glm::dmat3 tangentFrame(const glm::dvec3& normal, const glm::dvec4& tangent) {
    const glm::dvec3 n = glm::normalize(normal), along(tangent);
    const glm::dvec3 t = glm::normalize(along - glm::dot(along, n) * n);
    return {t, tangent.w * glm::cross(n, t), n};
}

// normalize(TBN n_t): a tangent-space normal in WORLD space.
inline glm::dvec3 toWorld(const glm::dmat3& tbn, const glm::dvec3& tangentNormal) {
    return glm::normalize(tbn * tangentNormal);
}

// n_t from a normal map's colour c = n_t * 0.5 + 0.5.
inline glm::dvec3 decodeNormal(const glm::dvec3& colour) { return glm::normalize(2.0 * colour - 1.0); }

// p' = p + kn h n, n the unit normal.
inline glm::dvec3 displacedPosition(const glm::dvec3& p, const glm::dvec3& normal, double h, double kn) {
    return p + kn * h * glm::normalize(normal);
}

}  // namespace lab07_oracle
