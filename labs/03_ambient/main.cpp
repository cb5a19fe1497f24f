// Lab 03: 环境光 Ambient lighting, and the whole Blinn-Phong reflection model. The student
// writes ambient and blinnPhong in shaders/03_ambient/ambient.glsl (which includes their
// lab-01 and lab-02 files): L = La + Ld + Ls. The scenes are in scene.h, in world space.
#include <map>

#include "app/lab_registry.h"
#include "scene.h"
#include "scene/optional_uniform.h"
#include "scene/shading_lab.h"

namespace {

using namespace sandbox::scene;
using ambient::Term;

constexpr PanelLayout kOnePanel{1, 1};
// blinn_phong.frag's term selector. A starter that returns constants lets the compiler drop
// it, hence setIfUsed.
constexpr const char* kTermUniform = "uTerm";

// The views that show one term on one sphere; blinn_phong shows the strip.
const std::map<std::string, Term> kSingleTermViews = {
    {"ambient", Term::Ambient}, {"diffuse", Term::Diffuse}, {"specular", Term::Specular}, {"sum", Term::BlinnPhong}};

class AmbientLab : public ShadingLab {
public:
    AmbientLab() : ShadingLab(ShadingStage::Ambient, "03_ambient/blinn_phong.frag") {}

    std::string name() const override { return "03_ambient"; }
    std::string summary() const override {
        return "ambient lighting and the whole model: Ambient + Diffuse + Specular = Blinn-Phong";
    }
    std::vector<sandbox::View> views() const override {
        return {{"ambient", "the ambient term alone: La = ka Ia, the same everywhere"},
                {"diffuse", "the diffuse term alone: Ld = kd (I/r^2) max(0, n.l)"},
                {"specular", "the specular term alone: Ls = ks (I/r^2) max(0, n.h)^p"},
                {"blinn_phong", "Ambient + Diffuse + Specular = Blinn-Phong Reflection, side by side"},
                {"sum", "the Blinn-Phong reflection L = La + Ld + Ls"}};
    }

protected:
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const auto single = kSingleTermViews.find(view.name);
        const bool strip = single == kSingleTermViews.end();
        forEachPanel(strip ? ambient::kStripLayout : kOnePanel, app.width(), app.height(), kClearColour,
                     [&](int i, const Panel& panel) {
                         const Term term = strip ? ambient::kStripTerms[i] : single->second;
                         setIfUsed(litProgram(), kTermUniform, static_cast<int>(term));
                         drawLit(lit(camera, panel, lighting), kSphere);
                     });
    }
};

}  // namespace

SANDBOX_LAB(AmbientLab)
