#include "scene/mesh_draw.h"

#include "scene/camera_uniforms.h"
#include "scene/shape_meshes.h"
#include "shader/program.h"

namespace sandbox::scene {

void drawLitMesh(const LitDraw& draw, const GpuMesh& mesh, const glm::mat4& model) {
    draw.program.use();
    setCamera(draw.program, draw.camera, draw.aspect);
    setLighting(draw.program, draw.lighting);
    setModel(draw.program, model);
    mesh.draw();
}

}  // namespace sandbox::scene
