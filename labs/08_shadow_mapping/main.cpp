// Lab 08: 阴影贴图 Shadow mapping — a point not in shadow is seen by both the light and the
// camera. Pass 1 renders the depth from the light (the shadow map); pass 2 projects each
// point the camera sees into it and compares depths. The student writes shadowCoordinates,
// shadowTest, slopeScaledBias, pcf, blockerDepth, penumbraWidth and pcss in
// shaders/08_shadow_mapping/shadow_mapping.glsl, and the light's camera in light_camera.cpp.
// The scene is in scene.h (world space; light view, light clip and shadow-map spaces).
#include <memory>

#include "app/lab_registry.h"
#include "light_camera.h"
#include "scene.h"
#include "scene/shading_lab.h"
#include "shadow_draw.h"

namespace {

using namespace sandbox::scene;
using namespace shadow_mapping;

const Lighting kSceneLighting{kDefaultLighting.material, {kSpotPosition, kSpotIntensity}, kDefaultAmbientIntensity};

class ShadowMappingLab : public ShadingLab {
public:
    ShadowMappingLab() : ShadingLab(ShadingStage::Ambient, "08_shadow_mapping/lit_hard.frag", "08_shadow_mapping/scene.vert",
                                    kSceneLighting) {}

    std::string name() const override { return "08_shadow_mapping"; }
    std::string summary() const override {
        return "shadow mapping: the two passes, acne and bias, resolution, hard and soft shadows against ray tracing";
    }
    std::vector<sandbox::View> views() const override {
        return {{"without_shadows", "the scene lit, no shadows"},
                {"with_shadows", "one shadow test per pixel: hard shadows"},
                {"light_view", "the scene as the light sees it (what pass 1 renders)"},
                {"light_depth", "the shadow map: depth from the light, black near, white far"},
                {"compare", "green where the point's depth equals the map's (lit), the scene where not (shadow)"},
                {"result", "the shadows filtered by PCF (--set pcf)"},
                {"acne", "bias 0 (acne) | constant | slope-scaled | too large (peter panning)"},
                {"resolution", "the shadow with 64, 256, 1024 and 4096 texel maps"},
                {"soft", "spot light: hard | PCF | wider PCF / PCSS | ray traced | umbra and penumbra"},
                {"ray_traced", "spot light: ray-traced shadows | the shadow map's (PCSS) | the difference"}};
    }

protected:
    sandbox::OrbitCamera defaultCamera(const std::string& view) const override {
        if (view == "acne") return {kAcneEye, kAcneTarget, kLens};
        return {kEye, kTarget, kLens};
    }
    void declareLabParams(sandbox::Params& params) override { declareLightParams(params); }
    void setupLab(sandbox::App& app) override {
        draw_ = std::make_unique<ShadowDraw>(app);
        cameras_ = lightCameraFunctions(app.options().solution);
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const int w = app.width(), h = app.height();
        ShadowFrame frame{lightSettings(app.params()), {}, {}, nullptr};
        const bool spot = view.name == "soft" || view.name == "ray_traced";
        if (spot) frame.settings.type = LightType::Spot;
        if (view.name == "acne") frame.settings.mapSize = kAcneMapSize;
        frame.lighting = placeLight(lighting, frame.settings);
        frame.light = lightCamera(cameras_, frame.settings, frame.lighting);
        frame.map = &draw_->map(frame.light, frame.settings.mapSize);
        const LitOptions base{Shadows::Hard, frame.settings.biasMode, frame.settings.bias, frame.settings.pcfRadius,
                              frame.settings.lightSize};
        const PanelLayout layout = viewLayout(view.name);
        const auto eye = [&](const Panel& p) { return eyeOf(camera, p.aspect()); };
        std::vector<const sandbox::DepthMap*> maps;
        if (view.name == "resolution")
            for (const int size : kResolutions) maps.push_back(&draw_->map(frame.light, size));
        if (spot) {
            const Panel traced = panelAt(layout, w, h, view.name == "soft" ? 4 : 0);
            draw_->trace(eye(traced), traced, areaLight(frame.lighting, frame.settings.lightSize));
        }
        forEachPanel(layout, w, h, kClearColour, [&](int i, const Panel& p) {
            LitOptions options = base;
            ShadowFrame panelFrame = frame;
            if (view.name == "without_shadows") options.shadows = Shadows::None;
            else if (view.name == "light_view") {
                setFittedViewport(p, 1.0f);  // the light camera's square
                return draw_->lit(eyeOf(frame.light, frame.lighting.light.position), p, frame, {Shadows::None});
            }
            else if (view.name == "light_depth") return draw_->lightDepth(p, frame);
            else if (view.name == "compare") return draw_->compare(eye(p), frame);
            else if (view.name == "result") options.shadows = Shadows::Pcf;
            else if (view.name == "acne") acnePanel(i, options);
            else if (view.name == "resolution") panelFrame.map = maps[size_t(i)];
            else if (view.name == "soft") softPanel(i, options);
            else if (view.name == "ray_traced") options.shadows = i == 0 ? Shadows::Traced : i == 1 ? Shadows::Pcss : Shadows::Difference;
            draw_->lit(eye(p), p, panelFrame, options);
        });
    }

private:
    static void acnePanel(int i, LitOptions& options) {
        const BiasMode modes[] = {BiasMode::None, BiasMode::Constant, BiasMode::SlopeScaled, BiasMode::Constant};
        options.biasMode = modes[i];
        if (i == 3) options.bias = kPeterPanningBias;
    }
    static void softPanel(int i, LitOptions& options) {
        const Shadows modes[] = {Shadows::Hard, Shadows::Pcf, Shadows::Pcf, Shadows::Pcss, Shadows::Traced, Shadows::Pcss};
        options.shadows = modes[i];
        if (i == 1 || i == 2) options.pcfRadius = kSoftPcfRadii[size_t(i - 1)];
        options.markPenumbra = i == 5;
    }

    std::unique_ptr<ShadowDraw> draw_;
    LightCameraFunctions cameras_{};
};

}  // namespace

SANDBOX_LAB(ShadowMappingLab)
