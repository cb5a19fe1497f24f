#include "scene/lit_draw.h"

#include "scene/camera_uniforms.h"
#include "scene/uniform_names.h"
#include "shader/program.h"

namespace sandbox::scene {
namespace {
void useLit(const LitDraw& draw) {
    draw.program.use();
    setCamera(draw.program, draw.camera, draw.aspect);
    setLighting(draw.program, draw.lighting);
}
void drawSphere(const Program& program, const ShapeMeshes& meshes, const OrbitCamera& camera, float aspect,
                const Sphere& sphere) {
    meshes.draw(program, sphere, camera.view(), fittedProjection(camera.lens(), aspect));
}
}  // namespace

void drawLit(const LitDraw& draw, const Sphere& sphere) {
    useLit(draw);
    drawSphere(draw.program, draw.meshes, draw.camera, draw.aspect, sphere);
}
void drawLit(const LitDraw& draw, const Quad& quad) {
    useLit(draw);
    draw.meshes.draw(draw.program, quad);
}

void drawUnlit(const Program& program, const ShapeMeshes& meshes, const OrbitCamera& camera, float aspect,
               const glm::vec3& colour, const Sphere& sphere) {
    program.use();
    setCamera(program, camera, aspect);
    program.set(uniform::kColour, colour);
    drawSphere(program, meshes, camera, aspect, sphere);
}

}  // namespace sandbox::scene
