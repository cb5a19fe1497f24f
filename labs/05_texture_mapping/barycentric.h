#pragma once
// Lab 05's C++ task: 重心坐标 barycentric coordinates, and interpolation with them
// (纹理映射 Texture mapping: "三角形内部的属性由顶点的属性插值得到").
// The points and the triangle are 2D: in this lab, texel positions in texture space
// (the bake view rasterises every triangle there, bake.h).
#include <glm/glm.hpp>

// The weights (phi_i, phi_j, phi_k) of the point p in the triangle (a, b, c):
//     p = phi_i a + phi_j b + phi_k c,   phi_i + phi_j + phi_k = 1.
// p is inside the triangle (or on an edge) when all three are >= 0; outside, one or two are
// negative. Either winding (counter-clockwise or clockwise) gives the same weights.
// A degenerate triangle, one whose doubled area cross(b - a, c - a) is exactly 0 (two corners
// in one place, or all three on a line), has no weights: it returns kNoWeights, which lies
// outside every triangle, so a rasteriser draws nothing for it (as GL does). Never NaN.
// The weights must be as accurate as float allows, at texel coordinates up to 4096 and in thin
// triangles too: take differences first (b - p, c - p, b - a, c - a), then cross them.
inline const glm::vec3 kNoWeights{-1.0f, -1.0f, -1.0f};
glm::vec3 barycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c);

// An attribute at the point with those weights, from its values at the corners:
//     f(x) = phi_i f_i + phi_j f_j + phi_k f_k
// (the lecture's color(x) = sum color(x_i) phi_i), for any vec3: a position, a normal, a colour,
// and for any weights (they need not sum to 1: it is linear in them).
glm::vec3 interpolate(glm::vec3 weights, glm::vec3 fi, glm::vec3 fj, glm::vec3 fk);

// The reference solution (labs/solutions/05_texture_mapping/barycentric.cpp, compiled under
// these names), for --solution and for the grader. Weak: a handout has no reference.
[[gnu::weak]] glm::vec3 referenceBarycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c);
[[gnu::weak]] glm::vec3 referenceInterpolate(glm::vec3 weights, glm::vec3 fi, glm::vec3 fj, glm::vec3 fk);
