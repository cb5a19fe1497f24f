// Lab 03's public graded tests: 环境光 Ambient lighting and the whole Blinn-Phong reflection
// model (shaders/03_ambient/ambient.glsl). Ambient + Diffuse + Specular = Blinn-Phong
// Reflection, checked on the student's own renders pixel by pixel; every view is compared with
// the reference solution. ambient() and blinnPhong() against the lecture's formulas, the
// ambient term's independence of any light and the side facing away from the light are hidden
// tests.
#include <algorithm>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "03_ambient/scene.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab03_views.h"
#include "registry.h"
#include "render_pixels.h"

namespace {

using namespace grading;
using namespace graded;
using namespace lab03;

// ---- renders ----
constexpr int kStripHeight = 64;  // blinn_phong: its panels side by side
constexpr int kStripWidth = kStripHeight * ambient::kStripLayout.columns;

sandbox::RenderSettings viewSettings(const std::string& view) {
    if (view == "blinn_phong") return {kStripWidth, kStripHeight};
    return {kViewSize, kViewSize};
}

// One term of L as its own view, for "Ambient + Diffuse + Specular = Blinn-Phong Reflection".
struct ShadedTerm {
    const char* name;
    const char* call;  // how blinnPhong adds it
    Image image;
};
constexpr int kAllTerms = 0b111;  // subsets of the three terms, as bit masks
glm::ivec3 sumOf(const std::vector<ShadedTerm>& terms, int subset, const SpherePixel& s) {
    glm::ivec3 total(0);
    for (size_t t = 0; t < terms.size(); ++t)
        if (subset & (1 << t)) total += rgb(terms[t].image, s.x, s.y);
    return total;
}
// What a sum view that equals the sum of `subset` leaves out.
std::string missingTerms(const std::vector<ShadedTerm>& terms, int subset) {
    std::string has, missing, add;
    for (size_t t = 0; t < terms.size(); ++t) {
        const bool in = subset & (1 << t);
        std::string& list = in ? has : missing;
        list += (list.empty() ? "" : " + ") + std::string(terms[t].name);
        if (!in) add += (add.empty() ? "" : "; ") + std::string(terms[t].call);
    }
    return "Your sum view equals " + (has.empty() ? std::string("nothing (black)") : has) +
           " at every pixel: blinnPhong leaves out " + missing + ", or it comes out 0 everywhere. L needs + " + add +
           ".";
}

void expectView(const std::string& view, const std::string& whatItShows) {
    expectViewMatchesReference(kLab, view, viewSettings(view), whatItShows);
}

}  // namespace

// ---- Blinn-Phong 反射模型: L = La + Ld + Ls ----

GRADED_TEST(Lab03, SumOfThreeTerms, 15) {
    // "Ambient + Diffuse + Specular = Blinn-Phong Reflection", pixel by pixel: each view is
    // rounded to 8 bits on its own, so the sum may differ by 3 x 0.5 + 0.5 levels.
    constexpr int kRounding = 2;
    constexpr int kSaturated = kMaxLevel - kRounding;  // pixels at the clamp are skipped
    const std::vector<ShadedTerm> terms = {
        {"La (环境光 ambient)", "ambient(m.ka, Ia)", propertyView("ambient")},
        {"Ld (漫反射 diffuse)", "lambertDiffuse(m.kd, light.intensity, r2, n, l)", propertyView("diffuse")},
        {"Ls (高光 specular)",
         "blinnPhongSpecular(m.ks, light.intensity, r2, n, v, l, m.p) with v = toLight(p, eye) (a v that points away "
         "from the eye leaves no highlight)",
         propertyView("specular")}};
    const Image sum = propertyView("sum");
    std::vector<int> matches(kAllTerms + 1, 0);  // pixels where the sum view equals each subset's sum
    int checked = 0, worst = kRounding;
    std::string example;  // the pixel that differs the most
    for (const SpherePixel& s : sphereInterior(sum)) {
        const glm::ivec3 yours = rgb(sum, s.x, s.y), all = sumOf(terms, kAllTerms, s);
        if (glm::any(glm::greaterThan(glm::max(yours, all), glm::ivec3(kSaturated)))) continue;
        ++checked;
        for (int subset = 0; subset <= kAllTerms; ++subset)
            matches[subset] += within(yours, sumOf(terms, subset, s), kRounding);
        const glm::ivec3 off = glm::abs(yours - all);
        if (std::max({off.x, off.y, off.z}) <= worst) continue;
        worst = std::max({off.x, off.y, off.z});
        example = pixelName(s.x, s.y, sum.height) + ": ambient " + str(rgb(terms[0].image, s.x, s.y)) + " + diffuse " +
                  str(rgb(terms[1].image, s.x, s.y)) + " + specular " + str(rgb(terms[2].image, s.x, s.y)) + " = " +
                  str(all) + ", your sum view " + str(yours);
    }
    if (matches[kAllTerms] == checked) return;
    std::string likely;
    for (int subset = kAllTerms - 1; subset >= 0 && likely.empty(); --subset)
        if (matches[subset] == checked) likely = "\n" + missingTerms(terms, subset);
    ADD_FAILURE() << "Ambient + Diffuse + Specular = Blinn-Phong Reflection: the sum view (your blinnPhong) must equal "
                     "the ambient + diffuse + specular views pixel by pixel (L = La + Ld + Ls), but "
                  << checked - matches[kAllTerms] << " of " << checked << " pixels differ; the most at " << example
                  << "." << likely;
}

// ---- every view against the reference solution ----

GRADED_TEST(Lab03, ImageAmbient, 5) {
    expectView("ambient", "La = ka Ia alone: one flat colour, the same everywhere");
}
GRADED_TEST(Lab03, ImageDiffuse, 2) {
    expectView("diffuse", "Ld alone, with the lab-01 functions (the reference ones when lab 03 is graded)");
}
GRADED_TEST(Lab03, ImageSpecular, 2) {
    expectView("specular", "Ls alone, with the lab-02 functions (the reference ones when lab 03 is graded)");
}
GRADED_TEST(Lab03, ImageBlinnPhong, 6) {
    expectView("blinn_phong", "ambient, diffuse, specular and their sum blinnPhong(), left to right");
}
GRADED_TEST(Lab03, ImageSum, 5) { expectView("sum", "L = La + Ld + Ls: your blinnPhong"); }
