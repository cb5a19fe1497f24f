#include "camera/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace sandbox {

glm::mat4 Perspective::matrix(float aspect) const {
    return glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

OrbitCamera::OrbitCamera(const glm::vec3& eye, const glm::vec3& target, Perspective lens)
    : target_(target), lens_(lens) {
    const glm::vec3 offset = eye - target;
    distance_ = std::max(glm::length(offset), kMinDistance);
    pitchDegrees_ = glm::degrees(std::asin(std::clamp(offset.y / distance_, -1.0f, 1.0f)));
    yawDegrees_ = glm::degrees(std::atan2(offset.x, offset.z));
}

glm::vec3 OrbitCamera::eye() const {
    const float yaw = glm::radians(yawDegrees_), pitch = glm::radians(pitchDegrees_);
    const glm::vec3 direction(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target_ + distance_ * direction;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target_, glm::vec3(0, 1, 0)); }

void OrbitCamera::orbit(float yawDegrees, float pitchDegrees) {
    yawDegrees_ += yawDegrees;
    pitchDegrees_ = std::clamp(pitchDegrees_ + pitchDegrees, -kMaxPitchDegrees, kMaxPitchDegrees);
}

void OrbitCamera::zoom(float factor) { distance_ = std::max(distance_ * factor, kMinDistance); }

}  // namespace sandbox
