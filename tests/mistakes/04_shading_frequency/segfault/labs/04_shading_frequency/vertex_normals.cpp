// MISTAKE: the faces of a vertex are kept in a list made when the vertex is first seen; a vertex in no (non-degenerate) face has none, and reading it dereferences a null pointer.
#include "vertex_normals.h"

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices) {
    std::vector<std::vector<glm::vec3>*> facesOf(positions.size(), nullptr);
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::vec3 a = positions[indices[t]], b = positions[indices[t + 1]], c = positions[indices[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) == 0.0f) continue;
        for (std::size_t k = 0; k < 3; ++k) {
            std::vector<glm::vec3>*& faces = facesOf[indices[t + k]];
            if (!faces) faces = new std::vector<glm::vec3>;
            faces->push_back(glm::normalize(n));
        }
    }
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (std::size_t v = 0; v < positions.size(); ++v)
        for (const glm::vec3& n : *facesOf[v]) normals[v] += n;
    for (glm::vec3& n : normals)
        if (glm::length(n) > 0.0f) n = glm::normalize(n);
    return normals;
}
