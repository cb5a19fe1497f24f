#pragma once
// Cameras in world space: look-at, perspective projection, and an orbit around a target.
#include <glm/glm.hpp>

namespace sandbox {

struct Perspective {
    float fovYDegrees = 45.0f;
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    glm::mat4 matrix(float aspect) const;
};

// Orbits a world-space target at a distance; yaw about world +y, pitch towards +y.
class OrbitCamera {
public:
    static constexpr float kMaxPitchDegrees = 89.0f;
    static constexpr float kMinDistance = 0.05f;

    OrbitCamera() = default;
    // Places the camera at world-space `eye`, looking at `target`.
    OrbitCamera(const glm::vec3& eye, const glm::vec3& target, Perspective lens = {});

    glm::vec3 eye() const;                  // world space
    const glm::vec3& target() const { return target_; }
    glm::mat4 view() const;                 // world -> view
    glm::mat4 projection(float aspect) const { return lens_.matrix(aspect); }
    const Perspective& lens() const { return lens_; }

    void orbit(float yawDegrees, float pitchDegrees);
    void zoom(float factor);                // distance *= factor

private:
    glm::vec3 target_{0.0f};
    float distance_ = 3.0f;
    float yawDegrees_ = 0.0f;    // 0: camera on +z looking towards -z
    float pitchDegrees_ = 0.0f;
    Perspective lens_;
};

}  // namespace sandbox
