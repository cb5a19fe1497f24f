#pragma once
// A lit draw of any mesh, not only the sphere and the quad of scene/shapes.h: a lab's own
// tessellations (e.g. the coarse spheres of the shading-frequency lab), meshes from OBJ
// files, a torus. Same uniforms as drawLit (scene/lit_draw.h).
#include <glm/glm.hpp>

#include "geometry/gpu_mesh.h"
#include "scene/lit_draw.h"

namespace sandbox::scene {

// Sets the camera (uView, uProjection, uEye), the lighting (uMaterial, uLight,
// uAmbientIntensity), uModel = model and uNormalMatrix = normalMatrix(model) on
// draw.program, then draws `mesh` (draw.meshes is not used). `model` takes the mesh's
// object space to world space.
void drawLitMesh(const LitDraw& draw, const GpuMesh& mesh, const glm::mat4& model);

}  // namespace sandbox::scene
