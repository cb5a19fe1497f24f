#pragma once
// The camera of a lit draw: uView, uProjection and uEye (the world-space camera position
// that the specular term needs), with a projection that fits any aspect ratio.
#include <glm/glm.hpp>

#include "camera/camera.h"

namespace sandbox {
class Program;
}

namespace sandbox::scene {

// The vertical field of view for a viewport of `aspect` (width / height): fovYDegrees when
// the viewport is landscape or square; on a portrait viewport, wider, so that the horizontal
// field of view is fovYDegrees. What fits a square viewport then fits every viewport, and
// circles stay round (the projection keeps the true aspect).
float fittedFovYDegrees(float fovYDegrees, float aspect);
// glm::perspective(radians(fittedFovYDegrees(lens.fovYDegrees, aspect)), aspect, near, far).
glm::mat4 fittedProjection(const Perspective& lens, float aspect);

// Sets uView and uProjection (fitted to `aspect`), and uEye where the program reads it.
void setCamera(const Program& program, const OrbitCamera& camera, float aspect);

}  // namespace sandbox::scene
