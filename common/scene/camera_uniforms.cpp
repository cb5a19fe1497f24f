#include "scene/camera_uniforms.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/optional_uniform.h"
#include "scene/uniform_names.h"

namespace sandbox::scene {

float fittedFovYDegrees(float fovYDegrees, float aspect) {
    if (aspect >= 1.0f) return fovYDegrees;
    const float halfTan = std::tan(glm::radians(fovYDegrees) * 0.5f) / aspect;
    return glm::degrees(2.0f * std::atan(halfTan));
}

glm::mat4 fittedProjection(const Perspective& lens, float aspect) {
    return glm::perspective(glm::radians(fittedFovYDegrees(lens.fovYDegrees, aspect)), aspect, lens.nearPlane,
                            lens.farPlane);
}

void setCamera(const Program& program, const OrbitCamera& camera, float aspect) {
    program.set(uniform::kView, camera.view());
    program.set(uniform::kProjection, fittedProjection(camera.lens(), aspect));
    setIfUsed(program, uniform::kEye, camera.eye());
}

}  // namespace sandbox::scene
