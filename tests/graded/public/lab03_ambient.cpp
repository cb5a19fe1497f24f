// Lab 03's public graded tests: 环境光 Ambient lighting and the whole Blinn-Phong reflection
// model (shaders/03_ambient/ambient.glsl). The lecture's claims, checked on the student's own
// results: the ambient term does not depend on any light (blinnPhong is your ambient() where
// Ld = Ls = 0), the side facing away from the light shows ka Ia (the reference's ambient view),
// and Ambient + Diffuse + Specular = Blinn-Phong Reflection, pixel by pixel; every view against
// the reference render. ambient() and blinnPhong() against the lecture's formulas are hidden
// tests; the hidden file also names the likely mistake behind a failure here (diagnosis.h).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "03_ambient/scene.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab03_inputs.h"
#include "public/lab03_views.h"
#include "public/views_agree.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab03_ambient {

namespace {

using namespace grading;
using namespace graded;
using namespace lab03;
namespace sc = sandbox::scene;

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

// Why a pixel c of the sum view on the side facing away from the light is not ka Ia (want, the
// reference's ambient view there): yourAmbient is your ambient view's pixel, withKd the
// reference's ambient view rendered with ka = kd.
std::string whyNotAmbient(const glm::ivec3& c, const glm::ivec3& want, const glm::ivec3& yourAmbient,
                          const glm::ivec3& withKd, int rounding) {
    if (within(c, glm::ivec3(0), rounding))
        return "black: blinnPhong leaves out the ambient term La (or multiplies it by max(0, n·l), which is 0 here)";
    if (within(c, yourAmbient, rounding))
        return "the colour of your ambient view, so blinnPhong is right there but your ambient() is not ka Ia: see "
               "Lab03.AmbientIsKaIa";
    if (within(c, withKd, rounding)) return "kd Ia: the ambient term must use m.ka, not m.kd";
    if (glm::any(glm::greaterThan(c, want + rounding)))
        return "brighter than ka Ia: some light of the point light reaches the side facing away from it, where "
               "Ld = Ls = 0";
    return "darker than ka Ia: the ambient term is scaled by something (I/r²? n·l?), but it does not depend on any "
           "light";
}

}  // namespace

// ---- 环境光着色 Ambient shading: La = ka Ia, whatever the light ----

GRADED_TEST(Lab03, AmbientIndependentOfLight, 15) {
    expectViewsAgree(lab03Views());  // the same functions in the views (view_probes.h)
    // Inputs where Ld = Ls = 0, so that L = La: half with the light and the half vector
    // behind the surface (n . l < 0, n . h < 0), half with kd = ks = 0 under any light.
    constexpr float kViewBehind = 0.9f;  // facing away: |n . v| < kViewBehind |n . l|, so n . h < 0
    AmbientRandom random(kSeed + 1);
    constexpr int kPaletteSize = 16;
    Palette palette;
    for (int i = 0; i < kPaletteSize; ++i) {
        const bool lightless = i >= kPaletteSize / 2;  // kd = ks = 0
        palette.push_back({random.colour(kZeroChannelChance / 2) + kLeastColour,
                           lightless ? glm::vec3(0.0f) : random.colour(0.0f) + kLeastColour,
                           lightless ? glm::vec3(0.0f) : random.colour(kZeroChannelChance),
                           random.colour(0.0f, kMaxAmbientLight) + kLeastColour});
    }
    // Each case as it was built: the unit vectors to the light and to the eye, the light's distance.
    struct Built {
        glm::vec3 n, l, v;
        float lightDistance;
    };
    std::vector<GpuCase> cases;
    std::vector<Built> built;
    for (int i = 0; i < kFunctionCases; ++i) {
        const bool facingAway = i % 2 == 0;
        const glm::vec3 p = random.point(random.chance(kFarChance) ? kFarCoordinate : kNearCoordinate),
                        n = random.unit();
        // Facing away: n . l <= -kFacingAway and -|n . l| < n . v <= 0, so that n . h < 0, and
        // it stays so for a v that is reversed or not normalised (other tests' mistakes).
        const float nl = facingAway ? random.uniform(-1.0f, -kFacingAway) : random.uniform(-1.0f, 1.0f);
        const glm::vec3 l = random.atAngle(n, nl);
        const glm::vec3 v = facingAway ? random.atAngle(n, random.uniform(kViewBehind * nl, 0.0f)) : random.unit();
        const float lightDistance = random.logUniform(kMinLightDistance, kMaxLightDistance);
        const float intensity = random.logUniform(kMinIntensity, kMaxIntensity);
        const int colours =
            facingAway ? random.index(kPaletteSize / 2) : kPaletteSize / 2 + random.index(kPaletteSize / 2);
        cases.push_back(encode(colours, p + l * lightDistance, intensity, random.uniform(kMinExponent, kMaxExponent),
                               p, n, p + v * random.logUniform(kMinEyeDistance, kMaxEyeDistance)));
        built.push_back({n, l, v, lightDistance});
    }
    const auto got = evaluateBlinnPhong(palette, cases);
    // What L must be there: your own La = ambient(m.ka, Ia) of each palette entry.
    std::vector<GpuCase> ambientCases;
    for (const Colours& k : palette) ambientCases.push_back({{glm::vec4(k.ka, 0.0f), glm::vec4(k.Ia, 0.0f)}});
    const auto yourLa = runStudent(kIncludes, "result = vec4(ambient(in0.xyz, in1.xyz), 0.0);", ambientCases);
    const std::string likely = diagnosis(BlinnPhongSeen{palette, cases, got});

    for (size_t k = 0; k < palette.size(); ++k)
        if (!finite(yourLa[k]) || glm::vec3(yourLa[k]) == glm::vec3(0.0f))
            FAIL() << "环境光 Ambient lighting: your ambient(m.ka, Ia) is " << str(glm::vec3(yourLa[k])) << " for ka = "
                   << str(palette[k].ka) << ", Ia = " << str(palette[k].Ia) << " (at least " << str(kLeastColour)
                   << " in every channel), so blinnPhong has no ambient term to show where Ld = Ls = 0: La = ka Ia "
                      "shows a little of the object's own colour (呈现一点物体原本的颜色，而不是黑色). See "
                      "Lab03.AmbientIsKaIa."
                   << (likely.empty() ? "" : "\nLikely mistake: " + likely);
    const auto describe = [&](const GpuCase& c) {  // c is one of `cases` (matchesOracle shows one)
        const Colours& k = palette[size_t(paletteEntry(c))];
        const Built& b = built[size_t(&c - cases.data())];
        return "Material(ka " + str(k.ka) + ", kd " + str(k.kd) + ", ks " + str(k.ks) + ", p " + str(c.in[0].w) +
               "), PointLight(position " + str(glm::vec3(c.in[2])) + ", intensity " + str(c.in[1].w) + "), Ia " +
               str(k.Ia) + ", shading point p " + str(glm::vec3(c.in[0])) + ", n " + str(glm::vec3(c.in[1])) +
               ", eye " + str(glm::vec3(c.in[3])) + " (so n·l = " + str(glm::dot(b.n, b.l)) + ", n·v = " +
               str(glm::dot(b.n, b.v)) + ", r² = " + str(b.lightDistance * b.lightDistance) + ")";
    };
    const auto yourLaOf = [&](const GpuCase& c) { return glm::vec3(yourLa[size_t(paletteEntry(c))]); };
    // L over your own La against n·l: 1 everywhere, whatever the light does.
    const PlotAxes constant{"n·l", "L / La",
                            "each channel, La your ambient(m.ka, Ia); 1 when right, whatever the light does",
                            sameInEveryChannel([&](const GpuCase& c) {
                                const Built& b = built[size_t(&c - cases.data())];
                                return glm::dot(b.n, b.l);
                            }),
                            channelOver(yourLaOf), kRgbChannels};
    const FunctionCheck check = withPlot({
        "blinnPhong (on inputs where Ld = Ls = 0)",
        [&](const GpuCase& c) { return yourLa[size_t(paletteEntry(c))]; }, describe,
        "环境光 Blinn-Phong 模型假定环境光着色不依赖于任何光线 (ambient shading does not depend on any light): where the "
        "diffuse and specular terms are 0 (the surface faces away from the light and from h, or kd = ks = 0), "
        "L = La = ka Ia exactly, whatever the light's position and intensity and the normal n." +
            kUsesAmbient}, constant);
    expectOk(matchesOracleNaming(check, likely, cases, got));
}

GRADED_TEST(Lab03, UnlitSideIsAmbient, 10) {
    // Pixels whose point faces away from the light (n . l < 0) and where the reference shows no
    // highlight: there Ld = Ls = 0, so the sum view must show La = ka Ia, the reference's ambient view.
    constexpr int kRounding = 1;          // 8-bit levels
    constexpr size_t kLeastPixels = 100;  // the test itself must see enough of the unlit side
    const Image sum = propertyView("sum"), yourAmbient = propertyView("ambient");
    const Image ambient = renderView(kLab, "ambient", Shaders::Reference, propertySettings());
    const Image specular = renderView(kLab, "specular", Shaders::Reference, propertySettings());
    const Image ambientWithKd = renderView(
        kLab, "ambient", Shaders::Reference,
        {kViewSize, kViewSize, {assignment("ka", sc::kDefaultKd), assignment("Ia", kPropertyIa)}});
    size_t checked = 0, wrong = 0;
    glm::ivec3 want(0);
    std::string example;
    for (const SpherePixel& s : sphereInterior(sum)) {
        const glm::vec3 toTheLight = sc::kDefaultLightPosition - s.p;
        if (glm::dot(s.n, toTheLight) > -kFacingAway * glm::length(toTheLight) ||
            rgb(specular, s.x, s.y) != glm::ivec3(0))
            continue;
        if (checked++ == 0) want = rgb(ambient, s.x, s.y);
        const glm::ivec3 c = rgb(sum, s.x, s.y);
        if (within(c, rgb(ambient, s.x, s.y), kRounding)) continue;
        if (wrong++) continue;  // the first wrong pixel is the example
        example = pixelName(s.x, s.y, sum.height) + " is " + str(c) + ", " +
                  whyNotAmbient(c, rgb(ambient, s.x, s.y), rgb(yourAmbient, s.x, s.y), rgb(ambientWithKd, s.x, s.y),
                                kRounding);
    }
    ASSERT_GE(checked, kLeastPixels) << "grader: too few unlit pixels in the sum view";
    if (wrong)
        ADD_FAILURE() << "环境光 Ambient lighting: on the side of the sphere facing away from the light (n·l < 0, no "
                         "highlight) Ld = Ls = 0 and L = La = ka Ia — not black (呈现一点物体原本的颜色，而不是黑色), "
                         "not more. Rendered with ka = "
                      << str(kPropertyKa) << " and Ia = " << str(kPropertyIa) << ", that is " << str(want)
                      << " in 8 bits; " << wrong << " of those " << checked
                      << " pixels of your sum view differ. For example " << example << ".";
}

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

}  // namespace public_lab03_ambient
