#include "env_draw.h"

#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "environments.h"
#include "gl/gl.h"
#include "geometry/mesh.h"
#include "scene.h"
#include "scene/camera_uniforms.h"
#include "scene/lighting.h"
#include "scene/lit_draw.h"
#include "scene/shape_meshes.h"
#include "scene/optional_uniform.h"
#include "scene/sphere_scene.h"

namespace environment_mapping {
namespace {

using sandbox::scene::setIfUsed;

// Texture units of env_lookup.glsl's samplers.
constexpr int kFacesUnit = 0, kLatLongUnit = 1, kProbeUnit = 2, kCubeUnit = 3;
constexpr float kCrossAspect = 4.0f / 3.0f;
constexpr int kCrossHairWidth = 1;  // pixels

sandbox::Texture2D latLongTexture(const sandbox::Image& latLong) {
    sandbox::Texture2D texture(latLong, {sandbox::TextureWrap::Repeat, sandbox::TextureFilter::LinearMipmap});
    // Around the vertical axis the map repeats; over the poles it does not.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

}  // namespace

GpuEnvironment::GpuEnvironment(const sandbox::Image& map, FacesFromLatLong faces, int faceSize)
    : latLong(latLongTexture(map)),
      probe(makeMirrorBallProbe(map), {sandbox::TextureWrap::ClampToEdge, sandbox::TextureFilter::LinearMipmap}) {
    const auto cubeFaces = faces(map, faceSize);
    cube = sandbox::CubeMap(cubeFaces);
    faceLayers = sandbox::CubeFaceArray(cubeFaces);
}

GpuEnvironment::GpuEnvironment(const std::array<sandbox::Image, sandbox::CubeMap::kFaces>& faces)
    : cube(faces), faceLayers(faces) {}

EnvDraw::EnvDraw(sandbox::App& app, const sandbox::Program& mirrorCubeByHand)
    : picture_(app),
      cross_(app.loadProgram("common/panel.vert", "06_environment_mapping/cross.frag")),
      sphere_(sandbox::scene::unitSphereLevels(kMaxObjectSegments)),
      torus_(kMaxObjectSegments,
             [](int segments) { return sandbox::makeTorus(kTorusMajor, kTorusMinor, segments, segments / 2); }),
      sphereModel_(glm::scale(glm::translate(glm::mat4(1.0f), kMirrorSphereCentre), glm::vec3(kMirrorSphereRadius))),
      torusModel_(glm::rotate(glm::translate(glm::mat4(1.0f), kTorusCentre), glm::radians(kTorusTiltDegrees),
                              glm::vec3(1.0f, 0.0f, 0.0f))) {
    // The stage files of each use and lookup the views draw with (scene.h).
    struct Variant {
        Use use;
        Lookup lookup;
        const char* vertexShader;
        const char* fragmentShader;
    };
    constexpr const char* kSky = "06_environment_mapping/sky.vert";
    const char* kWorld = sandbox::scene::kWorldVertexShader;
    const Variant variants[] = {
        {Use::Sky, Lookup::CubeByHand, kSky, "06_environment_mapping/sky_cube_by_hand.frag"},
        {Use::Sky, Lookup::LatLong, kSky, "06_environment_mapping/sky_latlong.frag"},
        {Use::Sky, Lookup::Cube, kSky, "06_environment_mapping/sky_cube.frag"},
        {Use::Mirror, Lookup::LatLong, kWorld, "06_environment_mapping/mirror_latlong.frag"},
        {Use::Mirror, Lookup::Probe, kWorld, "06_environment_mapping/mirror_probe.frag"},
        {Use::Metal, Lookup::Cube, kWorld, "06_environment_mapping/metal_cube.frag"},
        {Use::Metal, Lookup::CubeAtLod, kWorld, "06_environment_mapping/metal_cube_lod.frag"},
    };
    programs_[{Use::Mirror, Lookup::CubeByHand}] = &mirrorCubeByHand;
    for (const Variant& v : variants) programs_[{v.use, v.lookup}] = &app.loadProgram(v.vertexShader, v.fragmentShader);
}

const sandbox::Program& EnvDraw::program(Use use, Lookup lookup) const { return *programs_.at({use, lookup}); }

void EnvDraw::bindEnvironment(const sandbox::Program& program, const GpuEnvironment& env) const {
    env.faceLayers.bind(kFacesUnit);
    env.latLong.bind(kLatLongUnit);
    env.probe.bind(kProbeUnit);
    env.cube.bind(kCubeUnit);
    setIfUsed(program, "uEnvFaces", kFacesUnit);
    setIfUsed(program, "uEnvLatLong", kLatLongUnit);
    setIfUsed(program, "uEnvProbe", kProbeUnit);
    setIfUsed(program, "uEnvCube", kCubeUnit);
    setIfUsed(program, "uEnvLod", kRoughLod);
}

void EnvDraw::sky(const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
                  const sandbox::scene::Panel& panel) const {
    const sandbox::Program& sky = program(Use::Sky, lookup);
    sky.use();
    const glm::mat4 rotation(glm::mat3(camera.view()));  // the sky is infinitely far: no translation
    sky.set("uInverseViewRotationProjection",
            glm::inverse(sandbox::scene::fittedProjection(camera.lens(), panel.aspect()) * rotation));
    bindEnvironment(sky, env);
    glDepthFunc(GL_LEQUAL);  // depth 1 passes over the cleared depth 1
    screen_.draw();
    glDepthFunc(GL_LESS);
}

void EnvDraw::drawObjects(Use use, const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
                          const sandbox::scene::Panel& panel, const sandbox::scene::Lighting& lighting) const {
    // The sky behind comes from the cube map where the objects' lookup would spoil it: a probe
    // is singular straight ahead (its whole rim), and only the rough metal is blurred, not the
    // world around it.
    const bool ownSky = lookup != Lookup::Probe && lookup != Lookup::CubeAtLod;
    const sandbox::Program& program = this->program(use, lookup);
    program.use();
    bindEnvironment(program, env);
    sandbox::scene::setCamera(program, camera, panel.aspect());
    sandbox::scene::setLighting(program, lighting);
    const glm::mat4 projection = sandbox::scene::fittedProjection(camera.lens(), panel.aspect());
    const struct {
        const sandbox::scene::MeshLevels& levels;
        const glm::mat4& model;
        glm::vec3 centre;
        float radius;  // of the bounding sphere
    } objects[] = {{sphere_, sphereModel_, kMirrorSphereCentre, kMirrorSphereRadius},
                   {torus_, torusModel_, kTorusCentre, kTorusMajor + kTorusMinor}};
    for (const auto& object : objects) {
        sandbox::scene::setModel(program, object.model);
        const float pixels = sandbox::scene::onScreenRadius(object.centre, object.radius, camera.view(), projection,
                                                            sandbox::scene::viewportHeight());
        object.levels.forRadius(pixels).draw();
    }
    // After the objects: the depth test then skips the sky's lookups behind them.
    sky(env, ownSky ? lookup : Lookup::Cube, camera, panel);
}

void EnvDraw::mirrors(const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
                      const sandbox::scene::Panel& panel) const {
    drawObjects(Use::Mirror, env, lookup, camera, panel, sandbox::scene::kDefaultLighting);
}

void EnvDraw::metal(const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
                    const sandbox::scene::Panel& panel, const sandbox::scene::Lighting& lighting) const {
    drawObjects(Use::Metal, env, lookup, camera, panel, lighting);
}

void EnvDraw::picture(const sandbox::Texture2D& texture, const sandbox::scene::Panel& panel) const {
    picture_.draw(texture, panel);
}

void EnvDraw::cross(const GpuEnvironment& env, const sandbox::scene::Panel& panel) const {
    sandbox::scene::setFittedViewport(panel, kCrossAspect);
    cross_.use();
    env.cube.bind(kCubeUnit);
    cross_.set("uEnvCube", kCubeUnit);
    setIfUsed(cross_, "uClearColour", sandbox::scene::kClearColour);
    screen_.draw();
}

void EnvDraw::crossHair(const sandbox::scene::Panel& panel) const {
    const int cx = panel.x + panel.width / 2, cy = panel.y + panel.height / 2;
    // Drawn by clearing two thin scissor boxes; the clear colour and scissor state are restored.
    GLfloat clear[4];
    GLint box[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    glGetIntegerv(GL_SCISSOR_BOX, box);
    const GLboolean scissored = glIsEnabled(GL_SCISSOR_TEST);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(kCrossHairColour.r, kCrossHairColour.g, kCrossHairColour.b, 1.0f);
    for (const glm::ivec4& bar : {glm::ivec4(cx - kCrossHairHalfLength, cy, 2 * kCrossHairHalfLength + 1, kCrossHairWidth),
                                  glm::ivec4(cx, cy - kCrossHairHalfLength, kCrossHairWidth, 2 * kCrossHairHalfLength + 1)}) {
        glScissor(bar.x, bar.y, bar.z, bar.w);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glScissor(box[0], box[1], box[2], box[3]);
    if (!scissored) glDisable(GL_SCISSOR_TEST);
}

}  // namespace environment_mapping
