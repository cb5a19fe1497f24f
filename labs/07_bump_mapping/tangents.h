#pragma once
// Lab 07's C++ task: a tangent frame at every vertex, so that a tangent-space normal (a bump
// map's, a normal map's) can be turned into a WORLD-space one. The frame's convention is
// geometry/mesh.h's:
//   T = tangent.xyz  unit, perpendicular to the vertex normal N, along +u of the texture
//   B = tangent.w * cross(N, T), along +v; w = +1, or -1 where the texture is mirrored
// All vectors are in the mesh's OBJECT space (the lab's model matrices turn them to world).
// This file includes only glm and the standard library, so the grader builds yours alone.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

// One tangent per vertex (positions.size() of them), from the triangles `indices` (three per
// triangle, counter-clockwise; every index < positions.size()), the unit vertex `normals` and
// the texture coordinates `uvs` (one each per vertex):
//  1. For each triangle (p0, p1, p2) with uvs (uv0, uv1, uv2):
//       E1 = p1 - p0, E2 = p2 - p0,  (du1, dv1) = uv1 - uv0,  (du2, dv2) = uv2 - uv0
//       det = du1 dv2 - du2 dv1. A triangle with det = 0 (no uv area: degenerate uvs) has no
//       direction to give and adds nothing. Else f = 1 / det and
//       T = f (dv2 E1 - dv1 E2)   (dP/du),    B = f (du1 E2 - du2 E1)   (dP/dv),
//     T and B (not normalised: a triangle counts by how far the texture stretches over it,
//     |dP/du|) are added to each of its three vertices' sums sumT and sumB.
//  2. For each vertex with unit normal N: Gram-Schmidt, t = sumT - (N . sumT) N, and
//       tangent.xyz = t / |t|,   tangent.w = -1 if cross(N, tangent.xyz) . sumB < 0, else +1.
//     Where t gives no direction (|t| <= kNoDirection |sumT|, so also sumT = 0: a vertex no
//     triangle with uv area uses), tangent.xyz is any unit vector perpendicular to N and w = +1.
//     Never NaN.
inline constexpr float kNoDirection = 1e-4f;
std::vector<glm::vec4> computeTangents(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                       const std::vector<glm::vec2>& uvs, const std::vector<std::uint32_t>& indices);

// The reference solution (labs/solutions/07_bump_mapping/tangents.cpp, compiled under this
// name), for --solution and for the grader. Weak: a handout has no reference.
[[gnu::weak]] std::vector<glm::vec4> referenceComputeTangents(const std::vector<glm::vec3>& positions,
                                                              const std::vector<glm::vec3>& normals,
                                                              const std::vector<glm::vec2>& uvs,
                                                              const std::vector<std::uint32_t>& indices);
