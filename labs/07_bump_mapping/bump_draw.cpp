#include "bump_draw.h"

#include "framebuffer/framebuffer.h"
#include "gl/gl.h"
#include "scene.h"
#include "scene/camera_uniforms.h"
#include "scene/mesh_draw.h"
#include "scene/optional_uniform.h"

namespace bump_mapping {
namespace {

using sandbox::scene::setIfUsed;

// Texture units of the surface shaders' samplers.
constexpr int kHeightUnit = 0, kNormalMapUnit = 1, kAlbedoUnit = 2;
constexpr const char* kSurfaceVertex = "07_bump_mapping/surface.vert";
constexpr int kPointsWidth = 512;  // texels a row of displaced.vert's picture holds, a vertex each

void bindTexture(const sandbox::Program& program, const char* sampler, const sandbox::Texture2D* texture, int unit) {
    if (!texture) return;
    texture->bind(unit);
    setIfUsed(program, sampler, unit);
}

}  // namespace

BumpDraw::BumpDraw(sandbox::App& app, const sandbox::Program& bumped, const sandbox::scene::ShapeMeshes& meshes)
    : app_(app),
      bumped_(bumped),
      flat_(app.loadProgram(kSurfaceVertex, "07_bump_mapping/flat.frag")),
      normalMapped_(app.loadProgram(kSurfaceVertex, "07_bump_mapping/normal_mapped.frag")),
      displaced_(app.loadProgram("07_bump_mapping/displaced.vert", "07_bump_mapping/displaced.frag")),
      frame_(app.loadProgram("07_bump_mapping/frame.vert", "07_bump_mapping/frame.frag")),
      bake_(app.loadProgram("common/panel.vert", "07_bump_mapping/normal_bake.frag")),
      meshes_(meshes),
      picture_(app) {}

sandbox::Texture2D BumpDraw::bakeNormalMap(const sandbox::Texture2D& height) const {
    const sandbox::Framebuffer target(height.width(), height.height(), sandbox::ColorFormat::RGBA8,
                                      sandbox::DepthAttachment::None);
    target.bind();
    glDisable(GL_DEPTH_TEST);
    bake_.use();
    bindTexture(bake_, "uHeight", &height, kHeightUnit);
    setIfUsed(bake_, "uKh", kKh);
    setIfUsed(bake_, "uKn", kKn);
    screen_.draw();
    glEnable(GL_DEPTH_TEST);
    const sandbox::Image map = target.readColor();
    app_.bindScreen();
    bakedWith_ = bake_.buildSerial();
    return sandbox::Texture2D(map);
}

void BumpDraw::refreshNormalMap(sandbox::Texture2D& map, const sandbox::Texture2D& height) const {
    if (bake_.buildSerial() != bakedWith_) map = bakeNormalMap(height);
}

void BumpDraw::surface(const sandbox::GpuMesh& mesh, const glm::mat4& model, const Look& look,
                       const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel,
                       const sandbox::scene::Lighting& lighting) const {
    const sandbox::Program& program = look.surface == Surface::Flat           ? flat_
                                      : look.surface == Surface::NormalMapped ? normalMapped_
                                                                              : bumped_;
    program.use();
    bindTexture(program, "uHeight", look.height, kHeightUnit);
    bindTexture(program, "uNormalMap", look.normalMap, kNormalMapUnit);
    bindTexture(program, "uAlbedo", look.albedo, kAlbedoUnit);
    setIfUsed(program, "uKh", kKh);
    setIfUsed(program, "uKn", kKn * look.knScale);
    setIfUsed(program, "uShowNormals", look.showNormals);
    sandbox::scene::drawLitMesh({program, meshes_, camera, panel.aspect(), lighting}, mesh, model);
}

const sandbox::scene::CulledMesh& BumpDraw::movedMesh(const sandbox::scene::CulledMesh& mesh,
                                                       const sandbox::Texture2D& height, float kn) const {
    if (moved_ && moved_->from == &mesh && moved_->height == &height && moved_->movedWith == displaced_.buildSerial() &&
        moved_->kn == kn)
        return moved_->mesh;
    // Drawn between a panel's draws: its viewport and scissor are put back afterwards.
    GLint viewport[4], scissor[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    const GLboolean scissored = glIsEnabled(GL_SCISSOR_TEST);
    const int count = int(mesh.data().vertexCount()), rows = (count + kPointsWidth - 1) / kPointsWidth;
    const sandbox::Framebuffer target(kPointsWidth, rows, sandbox::ColorFormat::RGBA32F, sandbox::DepthAttachment::None);
    target.bind();
    glDisable(GL_SCISSOR_TEST);
    displaced_.use();
    bindTexture(displaced_, "uHeight", &height, kHeightUnit);
    setIfUsed(displaced_, "uKn", kn);
    setIfUsed(displaced_, "uPointsSize", glm::vec2(kPointsWidth, rows));
    sandbox::scene::setModel(displaced_, glm::mat4(1.0f));
    mesh.vertices().drawPoints();
    const sandbox::ImageF positions = target.readColorFloat();
    app_.bindScreen();
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
    if (scissored) glEnable(GL_SCISSOR_TEST);
    sandbox::MeshData data = mesh.data();
    for (int k = 0; k < count; ++k) data.positions[size_t(k)] = glm::vec3(positions.at(k % kPointsWidth, k / kPointsWidth));
    moved_.emplace(Moved{&mesh, &height, displaced_.buildSerial(), kn, sandbox::scene::CulledMesh(std::move(data))});
    return moved_->mesh;
}

void BumpDraw::displaced(const sandbox::scene::CulledMesh& mesh, const Look& look, const sandbox::OrbitCamera& camera,
                         const sandbox::scene::Panel& panel, const sandbox::scene::Lighting& lighting) const {
    const sandbox::scene::CulledMesh& moved = movedMesh(mesh, *look.height, kKn * look.knScale);
    const glm::mat4 clipFromWorld = sandbox::scene::fittedProjection(camera.lens(), panel.aspect()) * camera.view();
    surface(moved.visibleThrough(clipFromWorld, {panel.width, panel.height}), glm::mat4(1.0f), look, camera, panel, lighting);
}

void BumpDraw::frames(const sandbox::GpuMesh& lines, const glm::mat4& model, const sandbox::OrbitCamera& camera,
                      const sandbox::scene::Panel& panel) const {
    frame_.use();
    sandbox::scene::setCamera(frame_, camera, panel.aspect());
    frame_.set("uModel", model);
    lines.drawLines();
}

void BumpDraw::picture(const sandbox::Texture2D& texture, const sandbox::scene::Panel& panel) const {
    picture_.draw(texture, panel);
}

}  // namespace bump_mapping
