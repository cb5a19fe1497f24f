#pragma once
// Lab 04's C++ task: vertex normals for a mesh that has none (着色频率 Shading frequencies,
// "怎么求每个顶点的法向量?"). Positions are in object space; normals come back in the same space.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

// The lecture's "simple scheme": N_v = sum_i N_i / || sum_i N_i || over the faces i around the
// vertex, N_i the unit normal of face i (counter-clockwise seen from outside).
//   positions: one per vertex; indices: three per triangle. A triangle with an index that is
//   not < positions.size() is not a face: it adds nothing (and must not be read).
// Returns one unit normal per vertex. A degenerate (zero-area) face has no normal and adds
// nothing; a vertex that no face uses, or whose face normals cancel out, gets (0, 0, 0).
// Never NaN. Degenerate means zero area within float rounding, whatever the face's size: the
// sine of the angle between its edges, ||(b - a) x (c - a)|| / (||b - a|| ||c - a||), is
// below 1e-6 (a thin face above it, a sliver, has an area and a normal).
std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices);

// The reference solution (labs/solutions/04_shading_frequency/vertex_normals.cpp, compiled
// under this name), for --solution and for the grader. Weak: a handout has no reference.
[[gnu::weak]] std::vector<glm::vec3> referenceComputeVertexNormals(const std::vector<glm::vec3>& positions,
                                                     const std::vector<std::uint32_t>& indices);
