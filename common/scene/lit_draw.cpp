#include "scene/lit_draw.h"

#include "scene/camera_uniforms.h"
#include "scene/uniform_names.h"
#include "shader/program.h"

namespace sandbox::scene {
namespace {
template <typename Shape>
void drawShape(const LitDraw& draw, const Shape& shape) {
    draw.program.use();
    setCamera(draw.program, draw.camera, draw.aspect);
    setLighting(draw.program, draw.lighting);
    draw.meshes.draw(draw.program, shape);
}
}  // namespace

void drawLit(const LitDraw& draw, const Sphere& sphere) { drawShape(draw, sphere); }
void drawLit(const LitDraw& draw, const Quad& quad) { drawShape(draw, quad); }

void drawUnlit(const Program& program, const ShapeMeshes& meshes, const OrbitCamera& camera, float aspect,
               const glm::vec3& colour, const Sphere& sphere) {
    program.use();
    setCamera(program, camera, aspect);
    program.set(uniform::kColour, colour);
    meshes.draw(program, sphere);
}

}  // namespace sandbox::scene
