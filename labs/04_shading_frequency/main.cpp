// Lab 04: 着色频率 Shading frequencies — flat, Gouraud and Phong shading of the lab-03
// Blinn-Phong model. The student writes flatShading/faceNormal, gouraudShading and
// phongShading/interpolatedNormal in shaders/04_shading_frequency/*_shading.glsl, and
// computeVertexNormals (N_v = sum N_i / |sum N_i|) in vertex_normals.cpp. The scenes are in
// scene.h, in world space; all lighting is in world space.
#include <iostream>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "app/lab_registry.h"
#include "gl/gl.h"
#include "scene.h"
#include "scene/mesh_draw.h"
#include "scene/optional_uniform.h"
#include "scene/shading_lab.h"
#include "vertex_normals.h"

// The lab program links the student's computeVertexNormals (lab_04_shading_frequency_student,
// cmake/Lab.cmake); the grader links this lab without it (it builds the student's C++ on its
// own). Weak, so that both link: where no definition is linked, the reference is used.
[[gnu::weak]] std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                                          const std::vector<std::uint32_t>& indices);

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

// The student's vertex normals, or the reference's with --solution (or where the student's
// are not linked, see above).
// A result of the wrong size is padded or cut to one normal per vertex (with a warning), so
// that the other views still run.
std::vector<glm::vec3> vertexNormals(const sandbox::App& app, const sandbox::MeshData& mesh) {
    if (app.options().solution || !computeVertexNormals) return referenceComputeVertexNormals(mesh.positions, mesh.indices);
    std::vector<glm::vec3> normals = computeVertexNormals(mesh.positions, mesh.indices);
    if (normals.size() != mesh.positions.size()) {
        std::cerr << "04_shading_frequency: warning: computeVertexNormals returned " << normals.size()
                  << " normals for " << mesh.positions.size() << " vertices (it must return one per vertex)\n";
        normals.resize(mesh.positions.size(), glm::vec3(0.0f));
    }
    return normals;
}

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
        spheres_.clear();
        std::vector<Tessellation> used(kGridTessellations.begin(), kGridTessellations.end());
        used.insert(used.end(), {kSingleTessellation, kNormalsTessellation});
        for (const Tessellation& t : used)
            if (!spheres_.count(key(t)))
                spheres_.emplace(key(t), sandbox::makeUVSphere(kSphere.radius, t.segments, t.rings));
        // face_vs_vertex: one mesh without normals, given the student's and the analytic ones.
        sandbox::MeshData averaged = faceVsVertexMesh();
        sandbox::MeshData analytic = averaged;
        averaged.normals = vertexNormals(app, averaged);
        for (const glm::vec3& p : analytic.positions) analytic.normals.push_back(analyticSphereNormal(p));
        averagedSphere_ = std::make_unique<sandbox::GpuMesh>(averaged);
        analyticSphere_ = std::make_unique<sandbox::GpuMesh>(analytic);
        triangle_ = std::make_unique<sandbox::GpuMesh>(highlightTriangle());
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
                const auto& mesh = sphere(kGridTessellations[size_t(i / kGridLayout.columns)]);
                const Frequency f = kGridColumns[size_t(i % kGridLayout.columns)];
                if (!count) return drawShaded(f, camera, panel, lighting, mesh);
                samples[size_t(i)] = countSamples([&] { drawShaded(f, camera, panel, lighting, mesh); });
            });
            if (count) printCounts(app, samples);
        } else if (const auto single = kSingleFrequencyViews.find(view.name); single != kSingleFrequencyViews.end()) {
            forEachPanel(kOnePanel, w, h, kClearColour, [&](int, const Panel& panel) {
                drawShaded(single->second, camera, panel, lighting, sphere(kSingleTessellation));
            });
        } else if (view.name == "normals") {
            forEachPanel(kNormalsLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                setIfUsed(*normals_, kNormalSourceUniform, static_cast<int>(kNormalsPanels[size_t(i)]));
                drawLitMesh(LitDraw{*normals_, meshes(), camera, panel.aspect(), lighting},
                            sphere(kNormalsTessellation), kSphere.model());
            });
        } else if (view.name == "face_vs_vertex") {
            forEachPanel(kFaceVsVertexLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                drawShaded(Frequency::Phong, camera, panel, lighting, i == 0 ? *averagedSphere_ : *analyticSphere_);
            });
        } else {
            Lighting own = lighting;
            own.light.position = kHighlightLightPosition;
            forEachPanel(kHighlightLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                drawShaded(kHighlightColumns[size_t(i)], camera, panel, own, *triangle_);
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
    static std::pair<int, int> key(const Tessellation& t) { return {t.segments, t.rings}; }
    const sandbox::GpuMesh& sphere(const Tessellation& t) const { return spheres_.at(key(t)); }
    void drawShaded(Frequency f, const sandbox::OrbitCamera& camera, const Panel& panel, const Lighting& lighting,
                    const sandbox::GpuMesh& mesh) const {
        drawLitMesh(LitDraw{program(f), meshes(), camera, panel.aspect(), lighting}, mesh, kSphere.model());
    }

    // The number of samples (= pixels: the screen has one sample per pixel) that `draw` lets
    // through the depth test: an occlusion query. With back faces culled, each covered pixel
    // of a sphere counts once.
    template <typename Draw>
    static unsigned countSamples(Draw&& draw) {
        GLuint query = 0;
        glGenQueries(1, &query);
        glBeginQuery(GL_SAMPLES_PASSED, query);
        draw();
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint samples = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
        glDeleteQueries(1, &query);
        return samples;
    }

    // The table of slides-notes/04_shading_frequency.md: per grid row, how many times each
    // frequency evaluates blinnPhong() per frame. Printed once per run.
    void printCounts(const sandbox::App& app, const std::vector<unsigned>& samples) {
        counted_ = true;
        const int columns = kGridLayout.columns;
        const auto column = [](Frequency f) { return static_cast<int>(f); };
        long total[4] = {0, 0, 0, 0};
        std::cout << "Blinn-Phong evaluations per frame, view grid at " << app.width() << "x" << app.height() << "\n"
                  << "| row | sphere (segments x rings) | flat: per triangle | Gouraud: per vertex"
                  << " | Phong: per covered pixel | flat in this lab: per covered pixel |\n"
                  << "|---|---|---|---|---|---|\n";
        for (int row = 0; row < kGridLayout.rows; ++row) {
            const Tessellation& t = kGridTessellations[size_t(row)];
            const long counts[4] = {t.triangleCount(), t.vertexCount(),
                                    long(samples[size_t(row * columns + column(Frequency::Phong))]),
                                    long(samples[size_t(row * columns + column(Frequency::Flat))])};
            std::cout << "| " << row << " | " << t.segments << " x " << t.rings;
            for (int k = 0; k < 4; ++k) {
                std::cout << " | " << counts[k];
                total[k] += counts[k];
            }
            std::cout << " |\n";
        }
        std::cout << "| all | ";
        for (long k : total) std::cout << " | " << k;
        std::cout << " |\n";
    }

    sandbox::Program* flat_ = nullptr;
    sandbox::Program* gouraud_ = nullptr;
    sandbox::Program* normals_ = nullptr;
    std::map<std::pair<int, int>, sandbox::GpuMesh> spheres_;  // makeUVSphere by (segments, rings)
    std::unique_ptr<sandbox::GpuMesh> averagedSphere_, analyticSphere_, triangle_;
    bool counted_ = false;
};

}  // namespace

SANDBOX_LAB(ShadingFrequencyLab)
