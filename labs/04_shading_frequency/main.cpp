// Lab 04: 着色频率 Shading frequencies — flat, Gouraud and Phong shading of the lab-03
// Blinn-Phong model. The student writes flatShading/faceNormal, gouraudShading and
// phongShading/interpolatedNormal in shaders/04_shading_frequency/*_shading.glsl, and
// computeVertexNormals (N_v = sum N_i / |sum N_i|) in vertex_normals.cpp. The scenes are in
// scene.h, in world space; all lighting is in world space.
#include <map>
#include <memory>
#include <vector>

#include "app/lab_registry.h"
#include "evaluation_counts.h"
#include "frequency_meshes.h"
#include "gl/gl.h"
#include "scene.h"
#include "scene/mesh_draw.h"
#include "scene/optional_uniform.h"
#include "scene/shading_lab.h"

namespace {

using namespace sandbox::scene;
using namespace shading_frequency;

constexpr PanelLayout kOnePanel{1, 1};
constexpr const char* kCountParam = "count";
constexpr const char* kNormalSourceUniform = "uNormalSource";  // normals.frag

// Flat and Gouraud have programs of their own; Phong is the ShadingLab's lit program
// (common/world.vert + phong.frag).
constexpr const char* kFlatVertexShader = "04_shading_frequency/flat.vert";
constexpr const char* kFlatFragmentShader = "04_shading_frequency/flat.frag";
constexpr const char* kGouraudVertexShader = "04_shading_frequency/gouraud.vert";
constexpr const char* kGouraudFragmentShader = "04_shading_frequency/gouraud.frag";
constexpr const char* kPhongFragmentShader = "04_shading_frequency/phong.frag";
constexpr const char* kNormalsFragmentShader = "04_shading_frequency/normals.frag";

const std::map<std::string, Frequency> kSingleFrequencyViews = {
    {"flat", Frequency::Flat}, {"gouraud", Frequency::Gouraud}, {"phong", Frequency::Phong}};

class ShadingFrequencyLab : public ShadingLab {
public:
    ShadingFrequencyLab() : ShadingLab(ShadingStage::Ambient, kPhongFragmentShader) {}

    std::string name() const override { return "04_shading_frequency"; }
    std::string summary() const override {
        return "shading frequencies: flat (per triangle), Gouraud (per vertex), Phong shading (per pixel)";
    }
    std::vector<sandbox::View> views() const override {
        return {{"grid", "rows: coarse to fine spheres; columns: flat, Gouraud, Phong shading"},
                {"flat", "flat shading: one face normal and one colour per triangle"},
                {"gouraud", "Gouraud shading: Blinn-Phong per vertex, colours interpolated"},
                {"phong", "Phong shading: normals interpolated and re-normalised, Blinn-Phong per pixel"},
                {"normals", "the normal each one shades with, n*0.5+0.5: face, interpolated, re-normalised"},
                {"face_vs_vertex", "a mesh without normals: averaged face normals (yours, left) vs the sphere's own"},
                {"highlight", "one large triangle: Gouraud (left) misses the highlight in its middle, Phong shows it"}};
    }

protected:
    sandbox::OrbitCamera defaultCamera(const std::string& view) const override {
        if (view == "highlight") return {kHighlightEye, kHighlightTarget, kLens};
        return sphereCamera();
    }
    void declareLabParams(sandbox::Params& params) override {
        params.declare(kCountParam, false,
                       "grid: print how many Blinn-Phong evaluations each frequency costs per frame (stdout)");
    }
    void setupLab(sandbox::App& app) override {
        flat_ = &app.loadProgram(kFlatVertexShader, kFlatFragmentShader);
        gouraud_ = &app.loadProgram(kGouraudVertexShader, kGouraudFragmentShader);
        normals_ = &app.loadProgram(kFlatVertexShader, kNormalsFragmentShader);
        shapes_ = std::make_unique<FrequencyMeshes>(app.options().solution);
        counted_ = false;
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const int w = app.width(), h = app.height();
        glEnable(GL_CULL_FACE);  // every mesh is closed or faces the camera (scene.h)
        if (view.name == "grid") {
            const bool count = app.params().getBool(kCountParam) && !counted_;
            std::vector<unsigned> samples(size_t(kGridLayout.count()), 0);
            forEachPanel(kGridLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                const auto& mesh = shapes_->sphere(kGridTessellations[size_t(i / kGridLayout.columns)]);
                const Frequency f = kGridColumns[size_t(i % kGridLayout.columns)];
                if (!count) return drawShaded(f, camera, panel, lighting, mesh);
                samples[size_t(i)] = countSamples([&] { drawShaded(f, camera, panel, lighting, mesh); });
            });
            if (count) printEvaluationCounts(w, h, samples);
            counted_ |= count;  // printed once per run
        } else if (const auto single = kSingleFrequencyViews.find(view.name); single != kSingleFrequencyViews.end()) {
            forEachPanel(kOnePanel, w, h, kClearColour, [&](int, const Panel& panel) {
                drawShaded(single->second, camera, panel, lighting, shapes_->sphere(kSingleTessellation));
            });
        } else if (view.name == "normals") {
            forEachPanel(kNormalsLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                setIfUsed(*normals_, kNormalSourceUniform, static_cast<int>(kNormalsPanels[size_t(i)]));
                drawLitMesh(LitDraw{*normals_, meshes(), camera, panel.aspect(), lighting},
                            shapes_->sphere(kNormalsTessellation), kSphere.model());
            });
        } else if (view.name == "face_vs_vertex") {
            forEachPanel(kFaceVsVertexLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                drawShaded(Frequency::Phong, camera, panel, lighting, i == 0 ? shapes_->averagedSphere : shapes_->analyticSphere);
            });
        } else {
            Lighting own = lighting;
            own.light.position = kHighlightLightPosition;
            forEachPanel(kHighlightLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                drawShaded(kHighlightColumns[size_t(i)], camera, panel, own, shapes_->triangle);
            });
        }
        glDisable(GL_CULL_FACE);
    }

private:
    const sandbox::Program& program(Frequency f) const {
        if (f == Frequency::Flat) return *flat_;
        if (f == Frequency::Gouraud) return *gouraud_;
        return litProgram();
    }
    void drawShaded(Frequency f, const sandbox::OrbitCamera& camera, const Panel& panel, const Lighting& lighting,
                    const sandbox::GpuMesh& mesh) const {
        drawLitMesh(LitDraw{program(f), meshes(), camera, panel.aspect(), lighting}, mesh, kSphere.model());
    }

    sandbox::Program *flat_ = nullptr, *gouraud_ = nullptr, *normals_ = nullptr;
    std::unique_ptr<FrequencyMeshes> shapes_;
    bool counted_ = false;  // --set count: the table is printed
};

}  // namespace

SANDBOX_LAB(ShadingFrequencyLab)
