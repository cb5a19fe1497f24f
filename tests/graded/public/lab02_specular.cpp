// Lab 02's public graded tests: 高光 Specular highlights (shaders/02_specular/specular.glsl).
// Every view is compared with the reference solution. halfVector and blinnPhongSpecular against
// the lecture's formulas, and the lecture's claims checked on the student's functions and
// renders, are hidden tests.
#include <string>

#include "graded_support.h"
#include "public/lab02_views.h"
#include "registry.h"

namespace {

using namespace lab02;

void expectView(const std::string& view, const std::string& whatItShows) {
    graded::expectViewMatchesReference(kLab, view, viewSettings(view), whatItShows);
}

}  // namespace

// ---- every view against the reference solution ----

GRADED_TEST(Lab02, ImageShaded, 5) {
    expectView("shaded", "Ld + Ls: the lab-01 sphere with a small white highlight on the upper left");
}
GRADED_TEST(Lab02, ImageKsPGrid, 5) {
    expectView("ks_p_grid", "the lecture's grid: ks = 0.15, 0.4, 0.8 down the rows (brighter "
                            "highlights), p = 10, 50, 150, 400 along the columns (smaller highlights)");
}
GRADED_TEST(Lab02, ImagePhongVsBlinn, 5) {
    expectView("phong_vs_blinn", "Phong's max(0, R·v)^p on the left (not yours) and your Blinn-Phong "
                                 "max(0, n·h)^p on the right, with the same p");
}
GRADED_TEST(Lab02, ImageCosinePower, 5) {
    expectView("cosine_power", "余弦指数: the highlight alone (and a faint diffuse outline) for p = 1, 10, "
                               "50, 150, 500, narrower from left to right");
}
