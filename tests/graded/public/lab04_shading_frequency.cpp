// Lab 04 — 着色频率 Shading frequencies, the GLSL part's public graded tests (46 of its 60 points):
// faceNormal and interpolatedNormal on inputs built from the normal they must give (a plane's
// unit normal chosen first, then its derivatives; a unit direction scaled), and the renders
// checked against the lecture's claims pixel by pixel: every triangle of the scene is ray-cast
// (public/lab04_scenes.h), so each probe pixel knows its triangle, and the reference render has
// its colour. Flat shading is one colour per triangle; Gouraud shading the barycentric blend of
// the vertices' colours; Phong shading blinnPhong at every pixel with the interpolated,
// re-normalised normal; on one large triangle Gouraud misses the highlight that Phong shows.
// Every view against the reference render. flatShading, gouraudShading and phongShading against
// the lecture's formulas are hidden tests, and so is naming the likely mistake behind a failure
// here (diagnosis.h). The in-process lab uses the reference computeVertexNormals, so none of
// these tests depends on the student's C++.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "04_shading_frequency/scene.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab04_inputs.h"
#include "public/lab04_scenes.h"
#include "public/lab04_views.h"
#include "registry.h"
#include "scene/panels.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab04_shading_frequency {

namespace {

using namespace grading;
using namespace lab04;
using graded::expectOk;

// ---------------------------------------------------------------- the renders against the reference

const std::string kSpherePixels = "pixels inside the sphere's triangles (away from their edges)";
const std::string kHighlightWhere = "pixels of the highlight";
constexpr int kGouraudPanel = 0, kPhongPanel = 1;  // sf::kHighlightColumns

// A render (or one panel of it, at `origin`) against the reference render at the probe pixels;
// a failure names how many differ, one of them, and (the hidden diagnosis) the likely mistake.
::testing::AssertionResult matchesReference(const Scene& scene, const Image& image, const Image& reference,
                                            const glm::ivec2& origin, const std::vector<Hit>& probes,
                                            const std::string& where, const std::string& what) {
    std::vector<const Hit*> wrong;
    for (const Hit& h : probes)
        if (!within(rgb(image, origin, h), rgb(reference, origin, h), kRounding)) wrong.push_back(&h);
    if (wrong.empty()) return ::testing::AssertionSuccess();
    // The example: the pixel that differs the most.
    const auto off = [&](const Hit* h) {
        const glm::ivec3 d = glm::abs(rgb(image, origin, *h) - rgb(reference, origin, *h));
        return std::max({d.x, d.y, d.z});
    };
    const Hit& e =
        **std::max_element(wrong.begin(), wrong.end(), [&](const Hit* a, const Hit* b) { return off(a) < off(b); });
    auto failure = ::testing::AssertionFailure();
    failure << wrong.size() << " of the " << probes.size() << " " << where << " differ from " << what
            << " by more than " << kRounding << "/255. The most at the pixel " << origin.x + e.x << " from the left, "
            << image.height - 1 - (origin.y + e.y) << " from the top (triangle " << e.triangle
            << ", barycentric weights " << str(e.phi) << ", world position " << str(e.point) << "): expected "
            << levels(rgb(reference, origin, e)) << ", yours " << levels(rgb(image, origin, e)) << ".";
    const std::string likely = diagnosis(RenderSeen{scene, image, origin, wrong});
    if (!likely.empty()) failure << "\nLikely mistake: " << likely;
    return failure;
}

// What a render must show at its probe pixels, and the lecture's words for it.
struct RenderCheck {
    std::string claim;  // first in the message
    std::string what;   // what each probe pixel must be (what the reference render shows there)
};
void expectShows(const RenderCheck& check, const Scene& scene, const Image& image, const Image& reference,
                 const glm::ivec2& origin, const std::vector<Hit>& probes, const std::string& where) {
    const auto result = matchesReference(scene, image, reference, origin, probes, where, check.what);
    if (!result) ADD_FAILURE() << check.claim << result.message();
}
// The gouraud or phong view, at the pixels inside the sphere's triangles.
void expectSphereViewShows(const std::string& view, const RenderCheck& check) {
    const Scene scene = sphereScene();
    const std::vector<Hit> probes = interiorPixels(scene, kViewSize, kViewSize);
    ASSERT_GE(probes.size(), kLeastProbes) << "grader: too few pixels inside the sphere's triangles";
    const Image image = studentView(view, kSphereView);
    expectShows(check, scene, image, renderView(kLab, view, Shaders::Reference, kSphereView), {0, 0}, probes,
                kSpherePixels);
}
// The pixels of the highlight view's triangle where the reference's Phong shading shows the
// highlight and its Gouraud shading does not, in panel coordinates: the same in both panels.
std::vector<Hit> highlightPixels(const Scene& scene, const Image& reference) {
    const int contrast = int(std::lround(kHighlightContrast * kMaxLevel));
    std::vector<Hit> highlight;
    for (const Hit& h : interiorPixels(scene, kViewSize, kViewSize)) {
        const glm::ivec3 gain = rgb(reference, panelOrigin(kPhongPanel, kHighlightView), h) -
                                rgb(reference, panelOrigin(kGouraudPanel, kHighlightView), h);
        if (std::min({gain.x, gain.y, gain.z}) >= contrast) highlight.push_back(h);
    }
    return highlight;
}
// One panel of the highlight view, where Phong shading shows the highlight.
void expectHighlightPanelShows(int panel, const RenderCheck& check) {
    const Scene scene = highlightScene();
    const Image reference = renderView(kLab, "highlight", Shaders::Reference, kHighlightView);
    const std::vector<Hit> highlight = highlightPixels(scene, reference);
    ASSERT_GE(highlight.size(), kLeastHighlightPixels) << "grader: the highlight view's reference shows no highlight";
    const Image image = studentView("highlight", kHighlightView);
    expectShows(check, scene, image, reference, panelOrigin(panel, kHighlightView), highlight, kHighlightWhere);
}

// The plot of a built function test: yours along the unit vector a case was built to give
// (its length and sign: 1 when right, 0 where the case must give (0, 0, 0)) against `x`.
struct AlongTheBuilt {
    std::string x, y, note;
    std::function<float(size_t)> xOf;  // of a case's index
};

// A GLSL function of the student's `file`, `call` on each case, against the value each case was
// built to give (`expected`, by the case's index), with the hidden diagnosis's likely mistake
// first in the hint.
void expectBuilt(const char* file, const std::string& function, const std::string& call,
                 const std::vector<GpuCase>& cases, const std::vector<glm::vec3>& expected,
                 const std::function<std::string(size_t)>& describe, const std::string& hint, const AlongTheBuilt& plot) {
    useShaders(Shaders::Student);
    const auto got = evaluateGlsl(asInTheLab(file), "result = vec4(" + call + ", 0.0);", cases);
    // matchesOracle shows one of `cases` itself: its index is its place in the vector.
    const auto index = [&cases](const GpuCase& c) { return size_t(&c - cases.data()); };
    const FunctionCheck check = withPlot(
        {function, [&](const GpuCase& c) { return glm::vec4(expected[index(c)], 0.0f); },
         [&](const GpuCase& c) { return describe(index(c)); }, hint},
        {plot.x, plot.y, plot.note, sameInEveryChannel([&](const GpuCase& c) { return plot.xOf(index(c)); }),
         [&](const GpuCase& c, const glm::vec4& result, int) { return glm::dot(glm::vec3(result), expected[index(c)]); },
         {kWholeResult}});
    expectOk(graded::matchesOracleNaming(check, diagnosis(FunctionSeen{cases, got}), cases, got));
}

}  // namespace

// ---------------------------------------------------------------- 平面着色 Flat shading

GRADED_TEST(Lab04, FaceNormal, 6) {
    // Derivatives built in a plane whose unit normal n is chosen first (dPdx × dPdy points
    // along +n), or parallel (no plane: (0, 0, 0)).
    Random random(kSeed);
    std::vector<GpuCase> cases;
    std::vector<glm::vec3> normals;  // what faceNormal must give
    const auto add = [&](const Derivatives& d, const glm::vec3& n) {
        cases.push_back({{glm::vec4(d.dPdx, 0.0f), glm::vec4(d.dPdy, 0.0f)}});
        normals.push_back(n);
    };
    const glm::vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, none{0.0f};
    add({x, y}, z);
    add({y, x}, -z);
    add({x, x}, none);
    for (int i = 0; i < kDegenerateCases; ++i) add(parallel(random, i), none);
    while (int(cases.size()) < kFunctionCases) {
        const glm::vec3 n = random.unit();
        add(inPlane(random, n), n);
    }
    expectBuilt(
        sf::kFlatShadingFile, "faceNormal", "faceNormal(in0.xyz, in1.xyz)", cases, normals,
        [&](size_t i) {
            return "dPdx = " + str(glm::vec3(cases[i].in[0])) + ", dPdy = " + str(glm::vec3(cases[i].in[1])) +
                   (normals[i] == none ? " (parallel, no plane)"
                                       : " (in the plane with the unit normal " + str(normals[i]) + ", x then y)");
        },
        "平面着色 Flat shading: 三角形是一个平面 (有一个法向量). The face normal "
        "N = (dPdx × dPdy) / ‖dPdx × dPdy‖ is a unit vector, perpendicular to both derivatives, and in THIS "
        "order (x then y) it points out of a triangle that is counter-clockwise seen from the camera: outward. "
        "Where dPdx × dPdy = (0, 0, 0) (parallel derivatives: no plane) return vec3(0.0): normalize(vec3(0.0)) "
        "is 0/0 = NaN.",
        {"the angle between dPdx and dPdy (°)", "yours · N",
         "N: the plane's unit normal, (0, 0, 0) where dPdx and dPdy span none; the angle 0 where one is (0, 0, 0); 1 "
         "when right",
         [&](size_t i) {
             const glm::vec3 a{cases[i].in[0]}, b{cases[i].in[1]};
             if (a == none || b == none) return 0.0f;
             return glm::degrees(std::acos(glm::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
         }});
}

GRADED_TEST(Lab04, FlatIsConstantPerTriangle, 6) {
    const Scene scene = sphereScene();
    const Image image = studentView("flat", kSphereView);
    const std::vector<Hit> probes = interiorPixels(scene, kViewSize, kViewSize);
    ASSERT_GE(probes.size(), kLeastProbes) << "grader: too few pixels inside the sphere's triangles";
    // 1. one colour per triangle
    std::map<int, std::pair<glm::ivec3, glm::ivec3>> range;  // per triangle, the least and the most of each channel
    for (const Hit& h : probes) {
        const glm::ivec3 c = rgb(image, h.x, h.y);
        const auto it = range.try_emplace(h.triangle, c, c).first;
        it->second = {glm::min(it->second.first, c), glm::max(it->second.second, c)};
    }
    int varying = 0, worst = kFlatSpread, worstTriangle = -1;
    for (const auto& [t, r] : range) {
        const glm::ivec3 spread = r.second - r.first;
        const int most = std::max({spread.x, spread.y, spread.z});
        if (most <= kFlatSpread) continue;
        ++varying;
        if (most > worst) worst = most, worstTriangle = t;
    }
    if (varying)
        ADD_FAILURE()
            << "平面着色 Flat shading: 三角形是一个平面 (有一个法向量) — one normal and one colour per triangle "
               "(flatShading gets the same facePoint, dPdx and dPdy directions everywhere in a triangle). But "
            << varying << " of the " << range.size() << " triangles of your flat view vary by more than ±1/255 "
            << "inside; triangle " << worstTriangle << " from " << levels(range[worstTriangle].first) << " to "
            << levels(range[worstTriangle].second)
            << ". Shade with facePoint and the face normal only, nothing that changes from pixel to pixel (such as the "
               "pixel's own position vWorldPosition).";
    // 2. the colour of blinnPhong at the triangle's last vertex, with its face normal
    expectShows({"",
                 "flat shading: blinnPhong at each triangle's last vertex with its face normal (dPdx × dPdy "
                 "normalised, outward)"},
                scene, image, renderView(kLab, "flat", Shaders::Reference, kSphereView), {0, 0}, probes,
                kSpherePixels);
}

// ---------------------------------------------------------------- 高德洛着色 Gouraud shading

GRADED_TEST(Lab04, GouraudIsBarycentricBlend, 6) {
    expectSphereViewShows(
        "gouraud", {"高德洛着色 Gouraud shading: 需要计算三角形每个顶点的值, 基于重心坐标对三角形内部的点进行着色 — "
                    "color(x) = color(x_i)φ_i + color(x_j)φ_j + color(x_k)φ_k, with color(x_i) = blinnPhong at "
                    "vertex i with its normal. ",
                    "Gouraud shading: blinnPhong at the triangle's three vertices with their normals, blended with "
                    "the pixel's barycentric weights"});
}

// ---------------------------------------------------------------- Phong 着色法 Phong shading

GRADED_TEST(Lab04, InterpolatedNormalIsRenormalised, 5) {
    // A unit direction d chosen first, then n = d scaled: shorter than 1 as an interpolated
    // normal is inside a triangle, and longer or shorter still on a scaled model; and (0, 0, 0).
    constexpr float kMinLength = 0.2f;  // of an interpolated normal (a weighted average of unit vectors)
    Random random(kSeed + 3);
    std::vector<GpuCase> cases(kZeroNormalCases);  // (0, 0, 0): no direction
    std::vector<glm::vec3> directions(kZeroNormalCases, glm::vec3(0.0f));
    cases.push_back({{glm::vec4(1.0f, 0.0f, 0.0f, 0.0f)}});
    directions.push_back({1.0f, 0.0f, 0.0f});
    while (int(cases.size()) < kFunctionCases) {
        const glm::vec3 d = random.unit();
        float length = random.uniform(kMinLength, 1.0f);
        if (random.chance(kScaledChance)) length *= random.logUniform(kMinScale, kMaxScale);
        cases.push_back({{glm::vec4(d * length, 0.0f)}});
        directions.push_back(d);
    }
    expectBuilt(
        sf::kPhongShadingFile, "interpolatedNormal", "interpolatedNormal(in0.xyz)", cases, directions,
        [&](size_t i) {
            const glm::vec3 n{cases[i].in[0]};
            return "n = " + str(n) + " (length " + str(glm::length(n)) + ")";
        },
        "Phong 着色法: 利用重心坐标插值三角形顶点的法向量, 需要对插值后的法向量进行归一化 — "
        "interpolatedNormal(n) = n / ‖n‖, a unit vector in the direction of n; for n = (0, 0, 0) (no direction) "
        "vec3(0.0), never NaN (normalize(vec3(0.0)) is 0/0).",
        {"‖n‖", "yours · n / ‖n‖", "n: the interpolated normal; 1 when right, 0 for n = (0, 0, 0)",
         [&](size_t i) { return glm::length(glm::vec3(cases[i].in[0])); }});
}

GRADED_TEST(Lab04, PhongShadingPerPixel, 7) {
    expectSphereViewShows(
        "phong", {"Phong 着色法 Phong shading: 计算每个像素位置的法向量, 计算每个像素的着色值 — normal(x) = "
                  "normal(x_i)φ_i + normal(x_j)φ_j + normal(x_k)φ_k, re-normalised, and blinnPhong at every pixel. ",
                  "Phong shading: blinnPhong at the pixel's world position with the vertex normals interpolated and "
                  "re-normalised"});
}

// ---------------------------------------------------------------- highlight: Gouraud vs Phong

GRADED_TEST(Lab04, GouraudMissesTheHighlight, 3) {
    expectHighlightPanelShows(
        kGouraudPanel,
        {"高德洛着色 Gouraud shading misses a highlight in the middle of a triangle: it evaluates Blinn-Phong only at "
         "the three vertices (需要计算三角形每个顶点的值), where max(0, n·h)^p ≈ 0, and blends those colours inside. "
         "In the left panel of the highlight view, where Phong shading shows the highlight, Gouraud must show that "
         "blend. ",
         "the blend of the three corners' colours"});
}

GRADED_TEST(Lab04, PhongShowsTheHighlight, 4) {
    expectHighlightPanelShows(
        kPhongPanel,
        {"Phong 着色法 Phong shading shows the highlight that Gouraud misses: it computes the normal at every pixel "
         "(计算每个像素位置的法向量), so in the middle of the triangle, far from every vertex, n·h reaches 1. The "
         "right panel of the highlight view must show it there. ",
         "the highlight of Phong shading (at least " + std::to_string(int(kHighlightContrast * kMaxLevel)) +
             "/255 brighter than Gouraud's blend in every channel)"});
}

// ---------------------------------------------------------------- every view against the reference

namespace {

constexpr int kPanelSize = 64;          // a panel of the other multi-panel views
constexpr int kFaceVsVertexPanel = 96;  // (a low-poly sphere's facets want a little more)
sandbox::RenderSettings panels(const sandbox::scene::PanelLayout& layout, int size) {
    return {layout.columns * size, layout.rows * size};
}

void expectViewMatchesReference(const std::string& view, const sandbox::RenderSettings& settings,
                                const std::string& whatItShows) {
    const sandbox::Image expected = renderView(kLab, view, Shaders::Reference, settings);
    const auto result = imagesMatch(view, expected, studentView(view, settings));
    if (!result) ADD_FAILURE() << result.message() << "\nThe " << view << " view shows " << whatItShows << ".";
}

}  // namespace

GRADED_TEST(Lab04, ImageGrid, 2) {
    expectViewMatchesReference("grid", panels(sf::kGridLayout, kPanelSize),
                               "rows of coarse to fine spheres, columns flat, Gouraud and Phong shading");
}
GRADED_TEST(Lab04, ImageFlat, 1) {
    expectViewMatchesReference("flat", kSphereView, "flat shading: one colour per triangle (flatShading)");
}
GRADED_TEST(Lab04, ImageGouraud, 1) {
    expectViewMatchesReference("gouraud", kSphereView,
                               "Gouraud shading: the vertices' colours blended (gouraudShading)");
}
GRADED_TEST(Lab04, ImagePhong, 1) {
    expectViewMatchesReference("phong", kSphereView, "Phong shading: blinnPhong at every pixel (phongShading)");
}
GRADED_TEST(Lab04, ImageNormals, 2) {
    expectViewMatchesReference(
        "normals", panels(sf::kNormalsLayout, kPanelSize),
        "the face normals (your faceNormal), the interpolated normals and the re-normalised ones "
        "(your interpolatedNormal) as colours n·0.5 + 0.5");
}
GRADED_TEST(Lab04, ImageFaceVsVertex, 1) {
    expectViewMatchesReference("face_vs_vertex", panels(sf::kFaceVsVertexLayout, kFaceVsVertexPanel),
                               "a mesh without normals Phong shaded (your phongShading), with averaged face normals "
                               "(the reference computeVertexNormals here) and with the sphere's own");
}
GRADED_TEST(Lab04, ImageHighlight, 1) {
    expectViewMatchesReference(
        "highlight", kHighlightView,
        "one large triangle: Gouraud (left) misses the highlight, Phong shading (right) shows it");
}

}  // namespace public_lab04_shading_frequency
