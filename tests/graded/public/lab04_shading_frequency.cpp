// Lab 04 — 着色频率 Shading frequencies, the GLSL part's public graded tests: every view against
// the reference solution (9 of the GLSL part's 60 points). flat_shading.glsl, gouraud_shading.glsl
// and phong_shading.glsl against the lecture's formulas and claims, pixel by pixel, are hidden
// tests, and so is the C++ part, computeVertexNormals. The in-process lab uses the reference
// computeVertexNormals, so none of these tests depends on the student's C++.
#include <string>

#include "04_shading_frequency/scene.h"
#include "harness.h"
#include "public/lab04_views.h"
#include "registry.h"
#include "scene/panels.h"

namespace {

using namespace grading;
using namespace lab04;
namespace sf = shading_frequency;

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

// ---------------------------------------------------------------- every view against the reference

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
