// Lab 03's hidden graded tests: 环境光 Ambient lighting and the whole Blinn-Phong reflection model
// (shaders/03_ambient/ambient.glsl). ambient() and blinnPhong() run on the GPU against the
// oracle (blinn_phong_oracle.h); the lecture's claims are checked on the student's functions
// and renders: the ambient term does not depend on any light (不依赖于任何光线), and the side
// facing away from the light shows ka Ia. Ambient + Diffuse + Specular = Blinn-Phong
// Reflection and every view against the reference solution are public tests
// (public/lab03_ambient.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "03_ambient/scene.h"
#include "blinn_phong_oracle.h"
#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab03_views.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/sphere_scene.h"

namespace {

using namespace grading;
using namespace graded;
using namespace lab03;
namespace sc = sandbox::scene;

const std::vector<std::string> kIncludes = {"03_ambient/ambient.glsl"};

// ---- generated inputs ----

constexpr unsigned kSeed = 303;
constexpr int kFunctionCases = 1216;                                   // 19 rows of the harness's 64
constexpr float kZeroChannelChance = 0.25f;                            // kd, ks per channel (ka, Ia: half of it)
constexpr float kMaxAmbientLight = 1.5f;                               // Ia per channel
constexpr float kNearCoordinate = 5.0f;                                // shading points around the sphere scene ...
constexpr float kFarCoordinate = 500.0f;                               // ... and far from the origin
constexpr float kMinLightDistance = 0.3f, kMaxLightDistance = 100.0f;  // r^2 up to 1e4
constexpr float kMinEyeDistance = 0.5f, kMaxEyeDistance = 50.0f;
constexpr float kMinIntensity = 0.1f, kMaxIntensity = 1000.0f;
constexpr float kMinExponent = 1.0f, kMaxExponent = 500.0f;
constexpr float kGrazing = 1e-3f;          // n . l at grazing incidence
constexpr float kFacingAway = 0.05f;       // the least |n . l| of "the light is behind the surface"
constexpr float kViewBehind = 0.9f;        // ... and there |n . v| < kViewBehind |n . l|, so n . h < 0
constexpr float kFarChance = 0.25f;        // shading points far from the origin
constexpr float kLeastColour = 0.05f;      // added to colours that must not be 0 (La must show)
constexpr float kHighlightSpread = 0.05f;  // how far v strays from the mirror direction

// Lab 03's inputs: graded::Random, and unit vectors at a given cosine from a normal.
class AmbientRandom : public graded::Random {
public:
    using graded::Random::Random;
    // A unit vector w with n . w = cosine (n a unit vector).
    glm::vec3 atAngle(const glm::vec3& n, float cosine) {
        return glm::normalize(cosine * n + std::sqrt(1.0f - cosine * cosine) * perpendicular(n));
    }
};

float dotNL(const glm::vec3& p, const glm::vec3& n, const glm::vec3& light) {
    return glm::dot(n, oracle::toLight(p, light));
}

// ---- blinnPhong on the GPU ----
// blinnPhong has 26 scalar inputs, a case holds 16: the colours (ka, kd, ks, Ia) come from a
// palette written into the test shader as constant arrays, and each case names its entry.
struct Colours {
    glm::vec3 ka, kd, ks, Ia;
};
using Palette = std::vector<Colours>;

struct BlinnPhongInput {
    oracle::Material m;
    oracle::PointLight light;
    glm::vec3 Ia, p, n, eye;
};

// in0 = (p, m.p), in1 = (n, I), in2 = (light position, -), in3 = (eye, palette entry)
GpuCase encode(int colours, const oracle::PointLight& light, float exponent, const glm::vec3& p, const glm::vec3& n,
               const glm::vec3& eye) {
    GpuCase c;
    c.in = {glm::vec4(p, exponent), glm::vec4(n, light.intensity), glm::vec4(light.position, 0.0f),
            glm::vec4(eye, float(colours))};
    return c;
}
BlinnPhongInput decode(const Palette& palette, const GpuCase& c) {
    const Colours& k = palette[size_t(c.in[3].w)];
    return {{k.ka, k.kd, k.ks, c.in[0].w},
            {glm::vec3(c.in[2]), c.in[1].w},
            k.Ia,
            glm::vec3(c.in[0]),
            glm::vec3(c.in[1]),
            glm::vec3(c.in[3])};
}

std::string glslArray(const char* name, const Palette& palette, glm::vec3 Colours::*member) {
    std::ostringstream s;
    s << "const vec3 " << name << "[" << palette.size() << "] = vec3[" << palette.size() << "](";
    char number[32];
    for (size_t i = 0; i < palette.size(); ++i) {
        const glm::vec3& v = palette[i].*member;
        s << (i ? ", " : "") << "vec3(";
        for (int c = 0; c < 3; ++c) {
            std::snprintf(number, sizeof number, "%.9g", double(v[c]));
            s << (c ? ", " : "") << number;
        }
        s << ")";
    }
    s << ");\n    ";
    return s.str();
}

// blinnPhong is built on ambient(), so a wrong ambient() shows in its tests too.
const std::string kUsesAmbient = " (blinnPhong calls your ambient(): if Lab03.AmbientIsKaIa fails, fix that first.)";

std::vector<glm::vec4> evaluateBlinnPhong(const Palette& palette, const std::vector<GpuCase>& cases) {
    const std::string body = glslArray("kKa", palette, &Colours::ka) + glslArray("kKd", palette, &Colours::kd) +
                             glslArray("kKs", palette, &Colours::ks) + glslArray("kIa", palette, &Colours::Ia) +
                             "int k = int(in3.w);\n"
                             "    Material m = Material(kKa[k], kKd[k], kKs[k], in0.w);\n"
                             "    PointLight light = PointLight(in2.xyz, in1.w);\n"
                             "    result = vec4(blinnPhong(m, light, kIa[k], in0.xyz, in1.xyz, in3.xyz), 0.0);";
    return runStudent(kIncludes, body, cases);
}

std::string describe(const BlinnPhongInput& in) {
    const glm::vec3 l = oracle::toLight(in.p, in.light.position), v = oracle::toLight(in.p, in.eye);
    return "Material(ka " + str(in.m.ka) + ", kd " + str(in.m.kd) + ", ks " + str(in.m.ks) + ", p " + str(in.m.p) +
           "), PointLight(position " + str(in.light.position) + ", intensity " + str(in.light.intensity) + "), Ia " +
           str(in.Ia) + ", shading point p " + str(in.p) + ", n " + str(in.n) + ", eye " + str(in.eye) +
           " (so n·l = " + str(glm::dot(in.n, l)) + ", n·h = " + str(glm::dot(in.n, oracle::halfVector(v, l))) +
           ", r² = " + str(oracle::squaredDistance(in.p, in.light.position)) + ")";
}

// The three terms as the lecture writes them, with the view vector v given (a suspect may
// pass a wrong one).
struct Terms {
    glm::vec3 La, Ld, Ls;
};
Terms termsSeenFrom(const BlinnPhongInput& in, const glm::vec3& v) {
    const glm::vec3 l = oracle::toLight(in.p, in.light.position);
    const float r2 = oracle::squaredDistance(in.p, in.light.position);
    return {oracle::ambient(in.m.ka, in.Ia), oracle::lambertDiffuse(in.m.kd, in.light.intensity, r2, in.n, l),
            oracle::blinnPhongSpecular(in.m.ks, in.light.intensity, r2, in.n, v, l, in.m.p)};
}
Terms terms(const BlinnPhongInput& in) { return termsSeenFrom(in, oracle::toLight(in.p, in.eye)); }

// blinnPhong against `expected` (a formula of the decoded inputs).
FunctionCheck blinnPhongCheck(const Palette& palette, const std::string& function,
                              const std::function<glm::vec3(const BlinnPhongInput&)>& expected,
                              const std::string& hint) {
    return {function, [&palette, expected](const GpuCase& c) { return glm::vec4(expected(decode(palette, c)), 0.0f); },
            [&palette](const GpuCase& c) { return describe(decode(palette, c)); }, hint + kUsesAmbient};
}

// ---- likely mistakes (likely_mistake.h) ----
// Suspects of the cases themselves; the one named explains the most of the results the oracle
// rejects (at least kExplainedShare of them).
using CaseSuspect = Suspect<GpuCase>;
constexpr MostOf kMostOf = MostOf::WrongResults;

// ---- renders ----
// The property renders, the sphere's pixels and within(): public/lab03_views.h.
glm::ivec3 level(const glm::vec3& L) { return glm::ivec3(glm::round(glm::clamp(L, 0.0f, 1.0f) * float(kMaxLevel))); }

// Why a pixel c of the sum view on the side facing away from the light is not ka Ia (want).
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

// ---- 环境光着色 Ambient shading: La = ka Ia ----

GRADED_TEST(Lab03, AmbientIsKaIa, 15) {
    AmbientRandom random(kSeed);
    std::vector<GpuCase> cases;
    const glm::vec3 kEdges[] = {glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(0.0f, 0.5f, 1.0f),
                                glm::vec3(1.0f, 0.0f, 0.25f)};
    for (const glm::vec3& ka : kEdges)
        for (const glm::vec3& Ia : kEdges) cases.push_back({{glm::vec4(ka, 0.0f), glm::vec4(Ia, 0.0f)}});
    while (int(cases.size()) < kFunctionCases)
        cases.push_back({{glm::vec4(random.colour(kZeroChannelChance / 2), 0.0f),
                          glm::vec4(random.colour(kZeroChannelChance / 2, kMaxAmbientLight), 0.0f)}});
    const auto got = runStudent(kIncludes, "result = vec4(ambient(in0.xyz, in1.xyz), 0.0);", cases);

    const auto ka = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const auto Ia = [](const GpuCase& c) { return glm::vec3(c.in[1]); };
    FunctionCheck check{
        "ambient", [&](const GpuCase& c) { return glm::vec4(oracle::ambient(ka(c), Ia(c)), 0.0f); },
        [&](const GpuCase& c) { return "ka = " + str(ka(c)) + ", Ia = " + str(Ia(c)); },
        "环境光着色 Ambient shading: La = ka Ia, channel by channel (ka.r Ia.r, ka.g Ia.g, ka.b Ia.b)."};
    const std::vector<CaseSuspect> suspects = {
        {"ambient returns vec3(0.0), the starter's TODO: return ka * Ia.",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"ka + Ia: the ambient term is a product, La = ka Ia.", [&](const GpuCase& c) { return ka(c) + Ia(c); }},
        {"ka alone: multiply by the ambient light Ia.", ka},
        {"Ia alone: multiply by the ambient coefficient ka.", Ia},
    };
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got, kMostOf));
}

GRADED_TEST(Lab03, AmbientIndependentOfLight, 15) {
    // Inputs where Ld = Ls = 0, so that L = La: half with the light and the half vector
    // behind the surface (n . l < 0, n . h < 0), half with kd = ks = 0 under any light.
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
    std::vector<GpuCase> cases;
    for (int i = 0; i < kFunctionCases; ++i) {
        const bool facingAway = i % 2 == 0;
        const glm::vec3 p = random.point(random.chance(kFarChance) ? kFarCoordinate : kNearCoordinate),
                        n = random.unit();
        // Facing away: n . l <= -kFacingAway and -|n . l| < n . v <= 0, so that n . h < 0, and
        // it stays so for a v that is reversed or not normalised (other tests' mistakes).
        const float nl = facingAway ? random.uniform(-1.0f, -kFacingAway) : random.uniform(-1.0f, 1.0f);
        const glm::vec3 l = random.atAngle(n, nl);
        const glm::vec3 v = facingAway ? random.atAngle(n, random.uniform(kViewBehind * nl, 0.0f)) : random.unit();
        const oracle::PointLight light{p + l * random.logUniform(kMinLightDistance, kMaxLightDistance),
                                       random.logUniform(kMinIntensity, kMaxIntensity)};
        const int colours =
            facingAway ? random.index(kPaletteSize / 2) : kPaletteSize / 2 + random.index(kPaletteSize / 2);
        cases.push_back(encode(colours, light, random.uniform(kMinExponent, kMaxExponent), p, n,
                               p + v * random.logUniform(kMinEyeDistance, kMaxEyeDistance)));
    }
    const auto got = evaluateBlinnPhong(palette, cases);

    const auto in = [&](const GpuCase& c) { return decode(palette, c); };
    const auto La = [&](const GpuCase& c) { return oracle::ambient(in(c).m.ka, in(c).Ia); };
    const auto falloff = [&](const GpuCase& c) {
        const BlinnPhongInput i = in(c);
        return i.light.intensity / oracle::squaredDistance(i.p, i.light.position);
    };
    const auto nl = [&](const GpuCase& c) { return dotNL(in(c).p, in(c).n, in(c).light.position); };
    const FunctionCheck check = blinnPhongCheck(
        palette, "blinnPhong (on inputs where Ld = Ls = 0)",
        [](const BlinnPhongInput& i) { return oracle::ambient(i.m.ka, i.Ia); },
        "环境光 Blinn-Phong 模型假定环境光着色不依赖于任何光线 (ambient shading does not depend on any light): where the "
        "diffuse and specular terms are 0 (the surface faces away from the light and from h, or kd = ks = 0), "
        "L = La = ka Ia exactly, whatever the light's position and intensity and the normal n.");
    const std::vector<CaseSuspect> suspects = {
        {"black: the ambient term La is missing from blinnPhong (L = La + Ld + Ls; 呈现一点物体原本的颜色，而不是黑色).",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"ka Ia I/r²: the ambient term is multiplied by the light's falloff I/r²; La = ka Ia has no light in it.",
         [&](const GpuCase& c) { return La(c) * falloff(c); }},
        {"ka Ia I: the ambient term is multiplied by the light's intensity I; La = ka Ia has no light in it.",
         [&](const GpuCase& c) { return La(c) * in(c).light.intensity; }},
        {"ka Ia max(0, n·l): the ambient term is multiplied by n·l; La = ka Ia does not depend on the normal.",
         [&](const GpuCase& c) { return La(c) * std::max(0.0f, nl(c)); }},
        {"ka Ia (n·l): the ambient term is multiplied by n·l; La = ka Ia does not depend on the normal.",
         [&](const GpuCase& c) { return La(c) * nl(c); }},
        {"kd Ia: the ambient term must use the ambient coefficient m.ka, not m.kd.",
         [&](const GpuCase& c) { return oracle::ambient(in(c).m.kd, in(c).Ia); }},
    };
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got, kMostOf));
}

GRADED_TEST(Lab03, UnlitSideIsAmbient, 10) {
    // Pixels whose point faces away from the light (n . l < 0) and has no highlight: there
    // Ld = Ls = 0, so the sum view must show La = ka Ia.
    constexpr float kNoLight = 1e-4f;     // Ld + Ls below this counts as none
    constexpr int kRounding = 1;          // 8-bit levels
    constexpr size_t kLeastPixels = 100;  // the test itself must see enough of the unlit side
    const Image sum = propertyView("sum"), yourAmbient = propertyView("ambient");
    const oracle::Material material{kPropertyKa, sc::kDefaultKd, sc::kDefaultKs, sc::kDefaultP};
    const oracle::PointLight light{sc::kDefaultLightPosition, sc::kDefaultLightIntensity};
    const glm::ivec3 want = level(oracle::ambient(kPropertyKa, kPropertyIa));
    const glm::ivec3 withKd = level(oracle::ambient(sc::kDefaultKd, kPropertyIa));
    size_t checked = 0, wrong = 0;
    std::string example;
    for (const SpherePixel& s : sphereInterior(sum)) {
        const glm::vec3 lit = oracle::blinnPhong(material, light, kPropertyIa, s.p, s.n, sc::kSphereEye) -
                              oracle::ambient(kPropertyKa, kPropertyIa);
        if (dotNL(s.p, s.n, light.position) > -kFacingAway || glm::max(lit.x, glm::max(lit.y, lit.z)) > kNoLight)
            continue;
        ++checked;
        const glm::ivec3 c = rgb(sum, s.x, s.y);
        if (within(c, want, kRounding)) continue;
        if (wrong++) continue;  // the first wrong pixel is the example
        example = pixelName(s.x, s.y, sum.height) + " is " + str(c) + ", " +
                  whyNotAmbient(c, want, rgb(yourAmbient, s.x, s.y), withKd, kRounding);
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

GRADED_TEST(Lab03, BlinnPhongMatchesFormula, 25) {
    AmbientRandom random(kSeed + 2);
    constexpr int kPaletteSize = 32;
    Palette palette;
    for (int i = 0; i < kPaletteSize; ++i)
        palette.push_back({random.colour(kZeroChannelChance / 2), random.colour(kZeroChannelChance),
                           random.colour(kZeroChannelChance), random.colour(kZeroChannelChance / 2, kMaxAmbientLight)});
    enum Kind { General, Grazing, EyeAtLight, Highlight, KindCount };
    std::vector<GpuCase> cases;
    for (int i = 0; i < kFunctionCases; ++i) {
        const Kind kind = Kind(i % KindCount);
        const glm::vec3 p = random.point(random.chance(kFarChance) ? kFarCoordinate : kNearCoordinate),
                        n = random.unit();
        const glm::vec3 l =
            kind == Grazing ? random.atAngle(n, random.chance(0.5f) ? kGrazing : -kGrazing) : random.unit();
        const glm::vec3 reflected = glm::reflect(-l, n);  // there h = n: the centre of the highlight
        const glm::vec3 v = kind == EyeAtLight  ? l
                            : kind == Highlight ? glm::normalize(reflected + kHighlightSpread * random.unit())
                                                : random.unit();
        const oracle::PointLight light{p + l * random.logUniform(kMinLightDistance, kMaxLightDistance),
                                       random.logUniform(kMinIntensity, kMaxIntensity)};
        cases.push_back(encode(random.index(kPaletteSize), light, random.uniform(kMinExponent, kMaxExponent), p, n,
                               p + v * random.logUniform(kMinEyeDistance, kMaxEyeDistance)));
    }
    const auto got = evaluateBlinnPhong(palette, cases);

    const auto in = [&](const GpuCase& c) { return decode(palette, c); };
    const auto termsSum = [&](const GpuCase& c, bool a, bool d, bool s) {
        const Terms t = terms(in(c));
        return (a ? t.La : glm::vec3(0.0f)) + (d ? t.Ld : glm::vec3(0.0f)) + (s ? t.Ls : glm::vec3(0.0f));
    };
    const auto seenFrom = [&](const GpuCase& c, const glm::vec3& v) {
        const Terms t = termsSeenFrom(in(c), v);
        return t.La + t.Ld + t.Ls;
    };
    const FunctionCheck check = blinnPhongCheck(
        palette, "blinnPhong",
        [](const BlinnPhongInput& i) { return oracle::blinnPhong(i.m, i.light, i.Ia, i.p, i.n, i.eye); },
        "Blinn-Phong 反射模型: L = La + Ld + Ls = ka Ia + kd (I/r²) max(0, n·l) + ks (I/r²) max(0, n·h)^p, built "
        "from l = toLight(p, light.position), v = toLight(p, eye), r² = squaredDistance(p, light.position); the "
        "exponent is m.p, the shading point p.");
    const std::vector<CaseSuspect> suspects = {
        {"black: your ambient() returns vec3(0.0) and blinnPhong adds nothing else (the starter): L = La + Ld + Ls.",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"only La, the starter's return ambient(m.ka, Ia): add Ld and Ls.",
         [&](const GpuCase& c) { return termsSum(c, true, false, false); }},
        {"L without La: the ambient term ambient(m.ka, Ia) is missing.",
         [&](const GpuCase& c) { return termsSum(c, false, true, true); }},
        {"L without Ld: the diffuse term lambertDiffuse(m.kd, ...) is missing.",
         [&](const GpuCase& c) { return termsSum(c, true, false, true); }},
        {"L without Ls: the specular term blinnPhongSpecular(m.ks, ...) is missing.",
         [&](const GpuCase& c) { return termsSum(c, true, true, false); }},
        {"the ambient term uses m.kd: La = ka Ia, with m.ka.",
         [&](const GpuCase& c) { return termsSum(c, false, true, true) + oracle::ambient(in(c).m.kd, in(c).Ia); }},
        {"v = normalize(p − eye) points from the eye to the shading point; v = toLight(p, eye) points to the eye.",
         [&](const GpuCase& c) { return seenFrom(c, -oracle::toLight(in(c).p, in(c).eye)); }},
        {"v = eye − p is not a unit vector: normalise it (toLight(p, eye)).",
         [&](const GpuCase& c) { return seenFrom(c, in(c).eye - in(c).p); }},
        {"v is the direction to the light: the eye is the camera's position, eye, not light.position.",
         [&](const GpuCase& c) { return seenFrom(c, oracle::toLight(in(c).p, in(c).light.position)); }},
    };
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got, kMostOf));
}
