#pragma once
// Lab 08's draws: the objects of scene.h from any eye (the camera's or the light's), shadow maps
// (pass 1, cached per size and light camera), the lit scene with its visibility (lit.glsl's
// modes), the compare picture, the map itself, and the ray-traced visibility of a panel.
#include <map>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "app/app.h"
#include "camera/camera.h"
#include "framebuffer/framebuffer.h"
#include "geometry/gpu_mesh.h"
#include "light_settings.h"
#include "scene/lighting.h"
#include "scene/panels.h"
#include "scene/picture.h"
#include "texture/texture.h"

namespace shadow_mapping {

enum class Shadows { None, Hard, Pcf, Pcss, Traced, Difference };

// Where a picture is seen from (WORLD space position; matrices world -> view -> clip).
struct Eye {
    glm::mat4 view, projection;
    glm::vec3 position;
};
Eye eyeOf(const sandbox::OrbitCamera& camera, float aspect);
Eye eyeOf(const LightCamera& light, const glm::vec3& lightPosition);

// What one frame's draws share: the light, placed; its camera; its map.
struct ShadowFrame {
    LightSettings settings;
    sandbox::scene::Lighting lighting;  // the light placed (placeLight)
    LightCamera light;
    const sandbox::DepthMap* map = nullptr;
};

// One lit draw's choices besides the frame's.
struct LitOptions {
    Shadows shadows = Shadows::Hard;
    BiasMode biasMode = BiasMode::SlopeScaled;
    float bias = 0.0f;        // constant part, shadow-map depth
    float pcfRadius = 0.0f;   // texels
    float lightSize = 0.0f;   // PCSS, world units
    bool markPenumbra = false;
};

class ShadowDraw {
public:
    explicit ShadowDraw(sandbox::App& app);

    // The depth of the scene from `light` in a size x size map (pass 1): rendered when the
    // size or the light camera changed since the last time, else the same map. The screen is
    // bound again afterwards. Call it before the panels are drawn.
    const sandbox::DepthMap& map(const LightCamera& light, int size);
    // The ray-traced visibility of `panel` seen from `eye` (ray_cast.h), as a texture for
    // Shadows::Traced and Difference: computed when the eye, the panel's size or the light
    // changed. Call it before the panels are drawn.
    void trace(const Eye& eye, const sandbox::scene::Panel& panel, const AreaLight& light);

    void lit(const Eye& eye, const sandbox::scene::Panel& panel, const ShadowFrame& frame, const LitOptions& options) const;
    void compare(const Eye& eye, const ShadowFrame& frame) const;
    void lightDepth(const sandbox::scene::Panel& panel, const ShadowFrame& frame) const;

private:
    struct Object {
        const sandbox::GpuMesh* mesh;
        glm::mat4 model;
        glm::vec3 kd;
    };
    void drawObjects(const sandbox::Program& program, const sandbox::scene::Lighting* lighting) const;

    sandbox::App& app_;
    std::map<Shadows, const sandbox::Program*> lit_;
    const sandbox::Program &compare_, &depth_, &depthView_, &position_;
    sandbox::GpuMesh floor_, cube_, ball_;
    std::vector<Object> objects_;
    std::map<int, sandbox::DepthMap> maps_;
    std::map<int, glm::mat4> mapLights_;  // the light camera (projection * view) each map holds
    sandbox::Texture2D traced_;
    std::vector<float> tracedKey_;
    sandbox::ScreenTriangle screen_;
};

}  // namespace shadow_mapping
