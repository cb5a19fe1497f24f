#include "scene/culled_mesh.h"

#include <cmath>

namespace sandbox::scene {
namespace {

// Bits of the planes of the view volume a clip-space point is beyond: -w <= x, y, z <= w.
unsigned outsidePlanes(const glm::dvec4& c) {
    const double margin = kClipMarginFraction * (std::abs(c.x) + std::abs(c.y) + std::abs(c.z) + std::abs(c.w));
    unsigned planes = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (c[axis] + c.w < -margin) planes |= 1u << (2 * axis);
        if (c[axis] - c.w > margin) planes |= 2u << (2 * axis);
    }
    return planes;
}

// Whether the triangle of clip-space corners a, b, c (all in front of the eye, w > 0) faces away
// from it however its window positions (half of viewportPixels per unit of NDC) are snapped:
// twice its signed area is below minus the most that moving each corner can change it.
bool facesAway(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c, const glm::dvec2& halfViewport) {
    const glm::dvec2 pa = glm::dvec2(a) / a.w * halfViewport, pb = glm::dvec2(b) / b.w * halfViewport,
                     pc = glm::dvec2(c) / c.w * halfViewport;
    const glm::dvec2 ab = pb - pa, ac = pc - pa;
    const double twiceArea = ab.x * ac.y - ab.y * ac.x;  // > 0: counter-clockwise, a front face
    const double d = kSnapMarginPixels * std::sqrt(2.0);  // a corner's move
    const double change = 2.0 * d * (glm::length(ab) + glm::length(ac)) + 8.0 * d * d;
    return twiceArea < -change;
}

}  // namespace

std::vector<uint32_t> visibleTriangles(const MeshData& mesh, const glm::mat4& clipFromObject, glm::ivec2 viewportPixels) {
    const glm::dmat4 clip(clipFromObject);
    std::vector<glm::dvec4> corners;
    std::vector<unsigned> outside;
    corners.reserve(mesh.positions.size());
    outside.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) {
        corners.push_back(clip * glm::dvec4(p, 1.0));
        outside.push_back(outsidePlanes(corners.back()));
    }
    const glm::dvec2 halfViewport = 0.5 * glm::dvec2(viewportPixels);
    std::vector<uint32_t> kept;
    kept.reserve(mesh.indices.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
        if (outside[i] & outside[j] & outside[k]) continue;  // clipped away whole
        const glm::dvec4 &a = corners[i], &b = corners[j], &c = corners[k];
        if (mesh.closed && a.w > 0.0 && b.w > 0.0 && c.w > 0.0 && facesAway(a, b, c, halfViewport)) continue;
        kept.insert(kept.end(), {i, j, k});
    }
    return kept;
}

CulledMesh::CulledMesh(MeshData mesh) : data_(std::move(mesh)), gpu_(data_) {}

const GpuMesh& CulledMesh::whole() const {
    if (culledFor_) gpu_.setIndices(data_.indices);
    culledFor_.reset();
    return gpu_;
}

const GpuMesh& CulledMesh::visibleThrough(const glm::mat4& clipFromObject, glm::ivec2 viewportPixels) const {
    const View view{clipFromObject, viewportPixels};
    if (!(culledFor_ && *culledFor_ == view)) {
        gpu_.setIndices(visibleTriangles(data_, clipFromObject, viewportPixels));
        culledFor_ = view;
    }
    return gpu_;
}

}  // namespace sandbox::scene
