// Lab 07 — the reference solution of tangents.cpp.
#include <cmath>

#include "tangents.h"

namespace {

// Where |N.x| exceeds this, the fallback tangent starts from +z instead of +x.
constexpr float kMostlyX = 0.9f;

// A unit vector perpendicular to the unit vector n.
glm::vec3 anyPerpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < kMostlyX ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    return glm::normalize(axis - n * glm::dot(n, axis));
}

}  // namespace

std::vector<glm::vec4> computeTangents(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                       const std::vector<glm::vec2>& uvs, const std::vector<std::uint32_t>& indices) {
    const std::size_t n = positions.size();
    std::vector<glm::vec3> sumT(n, glm::vec3(0.0f)), sumB(n, glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const std::uint32_t v[3] = {indices[i], indices[i + 1], indices[i + 2]};
        const glm::vec3 e1 = positions[v[1]] - positions[v[0]], e2 = positions[v[2]] - positions[v[0]];
        const glm::vec2 d1 = uvs[v[1]] - uvs[v[0]], d2 = uvs[v[2]] - uvs[v[0]];
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (det == 0.0f) continue;
        const float f = 1.0f / det;
        const glm::vec3 t = f * (d2.y * e1 - d1.y * e2), b = f * (d1.x * e2 - d2.x * e1);
        for (const std::uint32_t k : v) sumT[k] += t, sumB[k] += b;
    }
    std::vector<glm::vec4> tangents(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& normal = normals[i];
        const glm::vec3 t = sumT[i] - glm::dot(normal, sumT[i]) * normal;
        const float length = glm::length(t);
        // Written so that a zero sum (0 > 0) and NaN both take the fallback.
        if (!(length > kNoDirection * glm::length(sumT[i]))) {
            tangents[i] = glm::vec4(anyPerpendicular(normal), 1.0f);
            continue;
        }
        const glm::vec3 unit = t / length;
        tangents[i] = glm::vec4(unit, glm::dot(glm::cross(normal, unit), sumB[i]) < 0.0f ? -1.0f : 1.0f);
    }
    return tangents;
}
