#include "shadow_draw.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/gl.h"
#include "geometry/mesh.h"
#include "ray_cast.h"
#include "scene.h"
#include "scene/camera_uniforms.h"
#include "scene/optional_uniform.h"
#include "scene/shape_meshes.h"

namespace shadow_mapping {
namespace {

using sandbox::scene::setIfUsed;

constexpr int kShadowUnit = 0, kTracedUnit = 1;
constexpr const char* kSceneVertex = "08_shadow_mapping/scene.vert";
const glm::vec4 kNoPoint{0.0f, 0.0f, 0.0f, float(kNoObject)};

void setEye(const sandbox::Program& program, const Eye& eye) {
    program.set("uView", eye.view);
    program.set("uProjection", eye.projection);
    setIfUsed(program, "uEye", eye.position);
}

void setLightCamera(const sandbox::Program& program, const LightCamera& light) {
    setIfUsed(program, "uLightView", light.view);
    setIfUsed(program, "uLightProjection", light.projection);
}

// The spot light camera's near and far planes, from its projection (glm::perspective).
glm::vec2 nearFar(const glm::mat4& projection) {
    const float a = projection[2][2], b = projection[3][2];
    return {b / (a - 1.0f), b / (a + 1.0f)};
}

// The light's side in texels of the map at the light camera's near plane (PCSS).
float lightSizeTexels(const LightCamera& light, float size, int mapSize) {
    const float nearWidth = 2.0f * nearFar(light.projection).x / light.projection[0][0];
    return size / nearWidth * float(mapSize);
}

bool isPerspective(const glm::mat4& projection) { return projection[2][3] != 0.0f; }

// What every draw that looks points up in the map sets: `program` in use, the eye, the light
// camera, the map and the bias (the slope part scaled to the map's texels, scene.h).
void setShadowLookup(const sandbox::Program& program, const Eye& eye, const ShadowFrame& frame, BiasMode mode,
                     float bias) {
    program.use();
    setEye(program, eye);
    setLightCamera(program, frame.light);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, frame.map ? frame.map->texture() : 0);
    setIfUsed(program, "uShadowMap", kShadowUnit);
    setIfUsed(program, "uBias", mode == BiasMode::None ? 0.0f : bias);
    setIfUsed(program, "uSlopeScaled", mode == BiasMode::SlopeScaled);
    const int mapSize = frame.map ? frame.map->width() : kBiasMapSize;
    setIfUsed(program, "uSlopeBias", frame.settings.slopeBias * float(kBiasMapSize) / float(mapSize));
}

}  // namespace

Eye eyeOf(const sandbox::OrbitCamera& camera, float aspect) {
    return {camera.view(), sandbox::scene::fittedProjection(camera.lens(), aspect), camera.eye()};
}

Eye eyeOf(const LightCamera& light, const glm::vec3& lightPosition) { return {light.view, light.projection, lightPosition}; }

ShadowDraw::ShadowDraw(sandbox::App& app)
    : app_(app),
      compare_(app.loadProgram(kSceneVertex, "08_shadow_mapping/compare.frag")),
      depth_(app.loadProgram("08_shadow_mapping/depth.vert", "08_shadow_mapping/depth.frag")),
      depthView_(app.loadProgram("common/panel.vert", "08_shadow_mapping/depth_view.frag")),
      position_(app.loadProgram(kSceneVertex, "08_shadow_mapping/position.frag")),
      floor_(sandbox::makePlane(2 * kFloorHalfSize, 2 * kFloorHalfSize, 1, 1)),
      cube_(sandbox::makeCube(1.0f)),
      ball_(sandbox::makeUVSphere(1.0f, kBallSegments, kBallRings)) {
    const std::pair<Shadows, const char*> variants[] = {
        {Shadows::None, "none"},     {Shadows::Hard, "hard"},     {Shadows::Pcf, "pcf"},
        {Shadows::Pcss, "pcss"},     {Shadows::Traced, "traced"}, {Shadows::Difference, "difference"}};
    for (const auto& [mode, name] : variants)
        lit_[mode] = &app.loadProgram(kSceneVertex, std::string("08_shadow_mapping/lit_") + name + ".frag");
    objects_.push_back({&floor_, glm::mat4(1.0f), kFloorKd});
    for (const Box& box : kBoxes)
        objects_.push_back({&cube_, glm::scale(glm::translate(glm::mat4(1.0f), box.centre), 2.0f * box.halfSize), box.kd});
    objects_.push_back({&ball_, glm::scale(glm::translate(glm::mat4(1.0f), kBall.centre), glm::vec3(kBall.radius)), kBall.kd});
}

void ShadowDraw::drawObjects(const sandbox::Program& program, const sandbox::scene::Lighting* lighting) const {
    // The floor last: the depth test then skips its shading (the shadow lookups) under the objects.
    for (size_t i = objects_.size(); i-- > 0;) {
        if (lighting) {
            sandbox::scene::Lighting own = *lighting;
            if (objects_[i].kd != kParameterKd) own.material.kd = own.material.ka = objects_[i].kd;
            sandbox::scene::setLighting(program, own);
        }
        setIfUsed(program, "uObject", float(i));
        sandbox::scene::setModel(program, objects_[i].model);
        objects_[i].mesh->draw();
    }
}

const sandbox::DepthMap& ShadowDraw::map(const LightCamera& light, int size) {
    const glm::mat4 camera = light.projection * light.view;
    auto found = maps_.find(size);
    if (found != maps_.end() && mapLights_[size] == camera) return found->second;
    // 32-bit float depth: llvmpipe reads it as it is, while each of PCF's and PCSS's many
    // lookups of a 24-bit map unpacks it (the same shadows: a step of 2^-24 either way near 1).
    if (found == maps_.end())
        found = maps_.emplace(size, sandbox::DepthMap(size, size, sandbox::DepthPrecision::Depth32F)).first;
    found->second.bind();
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    depth_.use();
    setLightCamera(depth_, light);
    drawObjects(depth_, nullptr);
    mapLights_[size] = camera;
    app_.bindScreen();
    return found->second;
}

void ShadowDraw::trace(const Eye& eye, const sandbox::scene::Panel& panel, const AreaLight& light) {
    std::vector<float> key(glm::value_ptr(eye.view), glm::value_ptr(eye.view) + 16);
    key.insert(key.end(), glm::value_ptr(eye.projection), glm::value_ptr(eye.projection) + 16);
    key.insert(key.end(), {float(panel.width), float(panel.height), light.centre.x, light.centre.y, light.centre.z, light.size});
    if (key == tracedKey_) return;
    const sandbox::Framebuffer points(panel.width, panel.height, sandbox::ColorFormat::RGBA32F);
    points.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(kNoPoint.x, kNoPoint.y, kNoPoint.z, kNoPoint.w);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    position_.use();
    setEye(position_, eye);
    drawObjects(position_, nullptr);
    traced_ = sandbox::Texture2D(tracedVisibilityImage(points.readColorFloat(), light),
                                 {sandbox::TextureWrap::ClampToEdge, sandbox::TextureFilter::Nearest});
    tracedKey_ = key;
    app_.bindScreen();
}

void ShadowDraw::lit(const Eye& eye, const sandbox::scene::Panel& panel, const ShadowFrame& frame,
                     const LitOptions& options) const {
    const sandbox::Program& program = *lit_.at(options.shadows);
    setShadowLookup(program, eye, frame, options.biasMode, options.bias);
    traced_.bind(kTracedUnit);
    setIfUsed(program, "uTracedVisibility", kTracedUnit);
    setIfUsed(program, "uPanelOrigin", glm::vec2(panel.x, panel.y));
    const int mapSize = frame.map ? frame.map->width() : kBiasMapSize;
    setIfUsed(program, "uPcfRadius", options.pcfRadius);
    setIfUsed(program, "uLightSizeTexels", isPerspective(frame.light.projection)
                                               ? lightSizeTexels(frame.light, options.lightSize, mapSize) : 0.0f);
    setIfUsed(program, "uLightNearFar", nearFar(frame.light.projection));
    setIfUsed(program, "uMarkPenumbra", options.markPenumbra);
    setIfUsed(program, "uUmbraColour", kUmbraColour);
    setIfUsed(program, "uPenumbraColour", kPenumbraColour);
    drawObjects(program, &frame.lighting);
}

void ShadowDraw::compare(const Eye& eye, const ShadowFrame& frame) const {
    setShadowLookup(compare_, eye, frame, frame.settings.biasMode, frame.settings.bias);
    setIfUsed(compare_, "uCompareGreen", kCompareGreen);
    drawObjects(compare_, &frame.lighting);
}

void ShadowDraw::lightDepth(const sandbox::scene::Panel& panel, const ShadowFrame& frame) const {
    sandbox::scene::setFittedViewport(panel, 1.0f);
    depthView_.use();
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, frame.map->texture());
    setIfUsed(depthView_, "uShadowMap", kShadowUnit);
    setIfUsed(depthView_, "uPerspective", isPerspective(frame.light.projection));
    setIfUsed(depthView_, "uLightNearFar", nearFar(frame.light.projection));
    screen_.draw();
}

}  // namespace shadow_mapping
