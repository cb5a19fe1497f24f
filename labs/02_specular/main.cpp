// Lab 02: 高光 Specular highlights. The student writes halfVector and blinnPhongSpecular in
// shaders/02_specular/specular.glsl (which includes their lab-01 file); every view shows
// Ld + Ls = kd (I/r^2) max(0, n.l) + ks (I/r^2) max(0, n.h)^p. The scenes are in scene.h,
// in world space.
#include "app/lab_registry.h"
#include "scene.h"
#include "scene/optional_uniform.h"
#include "scene/shading_lab.h"

namespace {

using namespace sandbox::scene;

constexpr PanelLayout kOnePanel{1, 1};
constexpr const char* kPhongPScaleParam = "phong_p_scale";
// specular.frag: true draws Phong's reflection-vector highlight instead of Blinn-Phong's.
// A starter that returns constants lets the compiler drop it, hence setIfUsed.
constexpr const char* kPhongUniform = "uPhong";

class SpecularLab : public ShadingLab {
public:
    SpecularLab() : ShadingLab(ShadingStage::Specular, "02_specular/specular.frag") {}

    std::string name() const override { return "02_specular"; }
    std::string summary() const override {
        return "specular highlights: the half vector and the Blinn-Phong exponent p";
    }
    std::vector<sandbox::View> views() const override {
        return {{"shaded", "a sphere with diffuse + specular: Ld + ks (I/r^2) max(0, n.h)^p"},
                {"ks_p_grid", "ks grows down the rows (0.15, 0.4, 0.8), p along the columns (10, 50, 150, 400)"},
                {"phong_vs_blinn", "left: Phong, reflection vector R.v; right: Blinn-Phong, half vector n.h"},
                {"cosine_power", "the exponent narrows the highlight: p = 1, 10, 50, 150, 500"}};
    }

protected:
    void declareLabParams(sandbox::Params& params) override {
        params.declare(kPhongPScaleParam, specular::kDefaultPhongPScale,
                       "phong_vs_blinn: Phong's exponent is p times this (0.25 matches Blinn-Phong's highlight size)");
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        // Every view is the sphere; a view only changes the material (or the model) per panel.
        auto spheres = [&](const PanelLayout& layout, auto&& panelLighting) {
            forEachPanel(layout, app.width(), app.height(), kClearColour, [&](int i, const Panel& panel) {
                drawLit(lit(camera, panel, panelLighting(i)), kSphere);
            });
        };
        Lighting l = lighting;
        if (view.name == "shaded") {
            spheres(kOnePanel, [&](int) { return l; });
        } else if (view.name == "ks_p_grid") {
            spheres(specular::kGridLayout, [&](int i) {
                l.material.ks = glm::vec3(specular::kGridKs[i / specular::kGridLayout.columns]);
                l.material.p = specular::kGridP[i % specular::kGridLayout.columns];
                return l;
            });
        } else if (view.name == "phong_vs_blinn") {
            const float phongP = lighting.material.p * app.params().getFloat(kPhongPScaleParam);
            spheres(specular::kPhongVsBlinnLayout, [&](int i) {
                const bool phong = i == 0;
                setIfUsed(litProgram(), kPhongUniform, phong);
                l.material.p = phong ? phongP : lighting.material.p;
                return l;
            });
            setIfUsed(litProgram(), kPhongUniform, false);
        } else {
            l.material.kd = specular::kCosinePowerKd;
            spheres(specular::kCosinePowerLayout, [&](int i) {
                l.material.p = specular::kCosinePowers[i];
                return l;
            });
        }
    }
};

}  // namespace

SANDBOX_LAB(SpecularLab)
