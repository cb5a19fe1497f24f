// Lab 04 — vertex normals: the reference solution of labs/04_shading_frequency/vertex_normals.cpp
// (the build compiles it as referenceComputeVertexNormals, for --solution and the grader).
// The lecture's simple scheme: N_v = sum_i N_i / || sum_i N_i || over the unit normals N_i of
// the faces around v. Positions and normals in object space.
#include "vertex_normals.h"

#include <cstddef>

namespace {

// A face is degenerate (zero area, no normal) when its cross product vanishes: exactly, or
// within float rounding of its edges, i.e. when the sine of the angle between its edges
// b - a and c - a is below this.
constexpr float kDegenerateSine = 1e-6f;
// A sum of unit normals shorter than this has cancelled out: it has no direction.
constexpr float kCancelledLength = 1e-6f;

}  // namespace

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices) {
    std::vector<glm::vec3> sums(positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t i = indices[t], j = indices[t + 1], k = indices[t + 2];
        if (i >= positions.size() || j >= positions.size() || k >= positions.size()) continue;  // not a face
        const glm::vec3 e1 = positions[j] - positions[i], e2 = positions[k] - positions[i];
        const glm::vec3 cross = glm::cross(e1, e2);  // counter-clockwise: points outwards
        const float length = glm::length(cross);
        // Written so that NaN positions count as degenerate too.
        if (!(length > kDegenerateSine * glm::length(e1) * glm::length(e2))) continue;
        const glm::vec3 faceNormal = cross / length;  // N_i, unit: every face counts the same
        sums[i] += faceNormal;
        sums[j] += faceNormal;
        sums[k] += faceNormal;
    }
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (std::size_t v = 0; v < sums.size(); ++v) {
        const float length = glm::length(sums[v]);
        if (length > kCancelledLength) normals[v] = sums[v] / length;
    }
    return normals;
}
