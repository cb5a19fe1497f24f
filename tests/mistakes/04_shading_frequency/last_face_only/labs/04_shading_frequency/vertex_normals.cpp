// MISTAKE: each face overwrites the vertex normal (=) instead of adding to it (+=).
#include "vertex_normals.h"

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices) {
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::vec3 a = positions[indices[t]], b = positions[indices[t + 1]], c = positions[indices[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) == 0.0f) continue;  // a degenerate face adds nothing
        for (std::size_t k = 0; k < 3; ++k) normals[indices[t + k]] = glm::normalize(n);
    }
    for (glm::vec3& n : normals)
        if (glm::length(n) > 0.0f) n = glm::normalize(n);
    return normals;
}
