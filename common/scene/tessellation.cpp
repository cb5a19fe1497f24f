#include "scene/tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>

#include "gl/gl.h"

namespace sandbox::scene {

float onScreenRadius(const glm::vec3& centre, float radius, const glm::mat4& view, const glm::mat4& projection,
                     int viewportHeight) {
    const float distance = glm::length(glm::vec3(view * glm::vec4(centre, 1.0f)));
    if (distance <= radius) return std::numeric_limits<float>::infinity();
    // projection[1][1] = 1 / tan(fovY / 2); the sphere's half-angle has tan r / sqrt(d^2 - r^2).
    const float tanHalfAngle = radius / std::sqrt(distance * distance - radius * radius);
    return 0.5f * float(viewportHeight) * projection[1][1] * tanHalfAngle;
}

int viewportHeight() {
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    return viewport[3];
}

int sphereSegmentsFor(float radiusPixels, int maxSegments) {
    // 1 - cos(pi / n) <= e  <=>  n >= pi / acos(1 - e)
    const float sagitta = std::isnan(radiusPixels) ? kSurfaceErrorFraction
                                                    : std::min(kSurfaceErrorFraction, kOutlineErrorPixels / radiusPixels);
    const float needed = glm::pi<float>() / std::acos(1.0f - sagitta);
    if (!(needed < float(maxSegments))) return maxSegments;  // infinity too
    const int stepped = int(std::ceil(needed / kSphereSegmentStep)) * kSphereSegmentStep;
    return std::min(stepped, maxSegments);
}

const CulledMesh& MeshLevels::levelFor(float radiusPixels) const {
    return withSegments(sphereSegmentsFor(radiusPixels, maxSegments_));
}

const CulledMesh& MeshLevels::withSegments(int segments) const {
    auto found = bySegments_.find(segments);
    if (found == bySegments_.end()) found = bySegments_.emplace(segments, CulledMesh(make_(segments))).first;
    return found->second;
}

MeshLevels unitSphereLevels(int maxSegments) {
    return MeshLevels(maxSegments, [](int segments) { return makeUVSphere(1.0f, segments, segments / 2); });
}

}  // namespace sandbox::scene
