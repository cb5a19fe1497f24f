// Lab 01: 漫反射 Diffuse reflection. The student writes toLight, squaredDistance and
// lambertDiffuse in shaders/01_diffuse/diffuse.glsl; every view here shades with them:
// Ld = kd (I / r^2) max(0, n . l). The scenes are in scene.h, in world space.
#include "app/lab_registry.h"
#include "scene.h"
#include "scene/shading_lab.h"

namespace {

using namespace sandbox::scene;

constexpr PanelLayout kOnePanel{1, 1};

class DiffuseLab : public ShadingLab {
public:
    DiffuseLab() : ShadingLab(ShadingStage::Diffuse, "01_diffuse/diffuse.frag") {}

    std::string name() const override { return "01_diffuse"; }
    std::string summary() const override {
        return "diffuse reflection: Lambert's cosine law and the 1/r^2 light falloff";
    }
    std::vector<sandbox::View> views() const override {
        return {{"shaded", "a sphere lit by one point light: Ld = kd (I/r^2) max(0, n.l)"},
                {"falloff", "light falloff: a floor darkens away from its own light (the white dot)"},
                {"kd_rgb", "kd per RGB channel gives colour: red, green, blue, white kd"},
                {"two_views", "the same sphere from two cameras: diffuse does not depend on the viewer"},
                {"cosine", "Lambert's cosine law: panels tilted 0, 30, 60, 90 degrees under a far light of their own"}};
    }

protected:
    sandbox::OrbitCamera defaultCamera(const std::string& view) const override {
        if (view == "falloff") return {diffuse::kFalloffEye, diffuse::kFalloffTarget, kLens};
        if (view == "cosine") return {diffuse::kCosineEye, diffuse::kCosineTarget, kLens};
        return sphereCamera();
    }
    void setupLab(sandbox::App& app) override {
        unlit_ = &app.loadProgram(kWorldVertexShader, kUnlitFragmentShader);
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const int w = app.width(), h = app.height();
        if (view.name == "shaded") {
            forEachPanel(kOnePanel, w, h, kClearColour,
                         [&](int, const Panel& panel) { drawLit(lit(camera, panel, lighting), kSphere); });
        } else if (view.name == "falloff") {
            Lighting own = lighting;
            own.light.position = diffuse::kFalloffLightPosition;
            forEachPanel(kOnePanel, w, h, kClearColour, [&](int, const Panel& panel) {
                drawLit(lit(camera, panel, own), diffuse::kFalloffFloor);
                drawUnlit(*unlit_, meshes(), camera, panel.aspect(), diffuse::kLightMarkerColour,
                          diffuse::kFalloffLightMarker);
            });
        } else if (view.name == "kd_rgb") {
            forEachPanel(diffuse::kKdRgbLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                Lighting coloured = lighting;
                coloured.material.kd = diffuse::kKdRgb[i];
                drawLit(lit(camera, panel, coloured), kSphere);
            });
        } else if (view.name == "two_views") {
            const sandbox::OrbitCamera second(diffuse::kSecondEye, diffuse::kSecondTarget, kLens);
            forEachPanel(diffuse::kTwoViewsLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                drawLit(lit(i == 0 ? camera : second, panel, lighting), kSphere);
            });
        } else {
            Lighting own = lighting;
            own.light = {diffuse::kCosineLightPosition, diffuse::kCosineLightIntensity};
            forEachPanel(diffuse::kCosineLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                const Quad solarPanel{diffuse::kSolarPanelCentre, diffuse::kSolarPanelSize,
                                      diffuse::kCosineTiltDegrees[i]};
                drawLit(lit(camera, panel, own), solarPanel);
            });
        }
    }

private:
    sandbox::Program* unlit_ = nullptr;
};

}  // namespace

SANDBOX_LAB(DiffuseLab)
