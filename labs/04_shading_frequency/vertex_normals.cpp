// Lab 04 — 着色频率 Shading frequencies: "怎么求每个顶点的法向量?" — vertex normals for a mesh
// that has none. YOUR FILE: fill in the TODO (the interface and its rules: vertex_normals.h).
//
// Gouraud and Phong shading need a normal at every vertex. The best way is to take it from
// the underlying geometry (for a sphere: the direction from its centre). Otherwise it must be
// inferred from the triangles; the lecture's simple scheme averages the normals of the faces
// around the vertex:
//
//     N_v = sum_i N_i / || sum_i N_i ||
//
// Positions are in object space; the normals you return are in the same space.
//
// Run:   ./sandbox run 04_shading_frequency --view face_vs_vertex   (left: yours, right: the sphere's own)
// Check: ./sandbox check 4
#include "vertex_normals.h"

#include <cstddef>

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices) {
    // TODO: for every triangle (a, b, c) = (positions[indices[3t]], positions[indices[3t+1]],
    //       positions[indices[3t+2]]), counter-clockwise seen from outside:
    //         - its unit face normal N_i = (b - a) x (c - a) / ||(b - a) x (c - a)||
    //           (glm::cross, glm::length); a degenerate (zero-area) face has a zero cross
    //           product and no normal: skip it (dividing by 0 gives NaN); "zero" is the
    //           sine rule of vertex_normals.h (below 1e-6), the same at every size;
    //         - skip a triangle with an index outside positions (vertex_normals.h);
    //         - add N_i to the sums of ALL THREE of its vertices.
    //       Then for every vertex: N_v = sum / ||sum||, or (0, 0, 0) when the sum is zero
    //       (no face uses the vertex, or its face normals cancel out). Never NaN.
    //
    // The starter gives EVERY vertex the same normal, the first triangle's, so a sphere is
    // lit as if it were that one flat face (or (0, 0, 0) when there is no such face).
    glm::vec3 first(0.0f);
    if (indices.size() >= 3 && indices[0] < positions.size() && indices[1] < positions.size() &&
        indices[2] < positions.size()) {
        const glm::vec3 a = positions[indices[0]], b = positions[indices[1]], c = positions[indices[2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) > 0.0f) first = glm::normalize(n);
    }
    return std::vector<glm::vec3>(positions.size(), first);
}
