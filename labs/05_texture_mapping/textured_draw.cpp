#include "textured_draw.h"

#include "gl/gl.h"
#include "scene/camera_uniforms.h"
#include "scene/optional_uniform.h"
#include "scene/shape_meshes.h"
#include "scene.h"

namespace texture_mapping {
namespace {

// glPolygonOffset for outlines: a line in front of its own triangle by a few depth steps.
constexpr float kOutlineOffsetFactor = -1.0f;
constexpr float kOutlineOffsetUnits = -4.0f;
// How much of the highlight colour covers what is under a highlighted triangle.
constexpr float kHighlightOpacity = 0.45f;

}  // namespace

void setAlbedo(const sandbox::Program& program) { sandbox::scene::setIfUsed(program, "uAlbedo", kAlbedoUnit); }

void placeCamera(const sandbox::Program& program, const sandbox::OrbitCamera& camera,
                 const sandbox::scene::Panel& panel, const glm::mat4& model) {
    program.use();
    sandbox::scene::setCamera(program, camera, panel.aspect());
    sandbox::scene::setModel(program, model);
}

void drawTextured(const sandbox::Program& program, const sandbox::OrbitCamera& camera,
                  const sandbox::scene::Panel& panel, const sandbox::GpuMesh& mesh, const glm::mat4& model) {
    placeCamera(program, camera, panel, model);
    sandbox::scene::setIfUsed(program, "uBilinearByHand", false);
    setAlbedo(program);
    mesh.draw();
}

void drawOutline(const sandbox::Program& program, const sandbox::GpuMesh& mesh, const glm::vec3& colour) {
    program.use();
    program.set("uColour", colour);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(kOutlineOffsetFactor, kOutlineOffsetUnits);
    mesh.draw();
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void drawHighlight(const sandbox::Program& program, const sandbox::GpuMesh& mesh, const glm::vec3& colour) {
    program.use();
    program.set("uColour", colour);
    glEnable(GL_BLEND);
    glBlendColor(0.0f, 0.0f, 0.0f, kHighlightOpacity);
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kOutlineOffsetFactor, kOutlineOffsetUnits);
    mesh.draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_BLEND);
    drawOutline(program, mesh, colour);
}

void drawFlat(const sandbox::Program& program, const sandbox::GpuMesh& mesh, bool byHand) {
    program.use();
    sandbox::scene::setIfUsed(program, "uBilinearByHand", byHand);
    setAlbedo(program);
    mesh.draw();
}

void drawTextureSpace(const sandbox::Program& flat, const sandbox::Program& outline, const sandbox::Texture2D& texture,
                      const sandbox::GpuMesh& square, const sandbox::GpuMesh& mesh, const sandbox::GpuMesh& outlined,
                      const sandbox::scene::Panel& panel) {
    texture.bind(kAlbedoUnit);
    sandbox::scene::setFittedViewport(panel, float(texture.width()) / float(texture.height()));
    glDisable(GL_DEPTH_TEST);
    drawFlat(flat, square, false);
    drawOutline(outline, mesh, kLayoutColour);
    drawHighlight(outline, outlined, kOutlineColour);
    glEnable(GL_DEPTH_TEST);
}

void drawFloor(const sandbox::Program& program, const sandbox::GpuMesh& floor, const sandbox::OrbitCamera& camera,
               const sandbox::scene::Panel& panel, UvSource source, bool showUv) {
    program.use();
    sandbox::scene::setCamera(program, camera, panel.aspect());
    sandbox::scene::setIfUsed(program, "uUvSource", int(source));
    sandbox::scene::setIfUsed(program, "uShowUv", showUv);
    sandbox::scene::setIfUsed(program, "uTiles", kFloorTiles);
    setAlbedo(program);
    floor.draw();
}

}  // namespace texture_mapping
