// Lab 03's hidden graded tests: 环境光 Ambient lighting and the whole Blinn-Phong reflection model
// (shaders/03_ambient/ambient.glsl). ambient() and blinnPhong() run on the GPU against the
// oracle (blinn_phong_oracle.h). The lecture's claims, checked on the student's own results and
// renders, and every view against the reference render are public tests
// (public/lab03_ambient.cpp); this file names the likely mistake behind a failure of
// AmbientIndependentOfLight (its diagnosis, grading/diagnosis.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "blinn_phong_oracle.h"
#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "diagnosis.h"
#include "likely_mistake.h"
#include "public/lab03_inputs.h"
#include "public/views_agree.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab03_ambient {

namespace {

using namespace grading;
using namespace graded;
using namespace lab03;

constexpr float kGrazing = 1e-3f;          // n . l at grazing incidence
constexpr float kHighlightSpread = 0.05f;  // how far v strays from the mirror direction

struct BlinnPhongInput {
    oracle::Material m;
    oracle::PointLight light;
    glm::vec3 Ia, p, n, eye;
};

BlinnPhongInput decode(const Palette& palette, const GpuCase& c) {
    const Colours& k = palette[size_t(c.in[3].w)];
    return {{k.ka, k.kd, k.ks, c.in[0].w},
            {glm::vec3(c.in[2]), c.in[1].w},
            k.Ia,
            glm::vec3(c.in[0]),
            glm::vec3(c.in[1]),
            glm::vec3(c.in[3])};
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

}  // namespace

// ---- 环境光着色 Ambient shading: La = ka Ia ----

GRADED_TEST(Lab03, AmbientIsKaIa, 15) {
    expectViewsAgree(lab03Views());  // the same functions in the views (view_probes.h)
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
    // La / ka against Ia, channel by channel: the line La / ka = Ia.
    const FunctionCheck check = withPlot(
        {"ambient", [&](const GpuCase& c) { return glm::vec4(oracle::ambient(ka(c), Ia(c)), 0.0f); },
         [&](const GpuCase& c) { return "ka = " + str(ka(c)) + ", Ia = " + str(Ia(c)); },
         "环境光着色 Ambient shading: La = ka Ia, channel by channel (ka.r Ia.r, ka.g Ia.g, ka.b Ia.b)."},
        {"Ia", "La / ka", "each channel; Ia when right", [&](const GpuCase& c, int channel) { return Ia(c)[channel]; }, channelOver(ka),
         kRgbChannels});
    const std::vector<CaseSuspect> suspects = {
        {"ambient returns vec3(0.0), the starter's TODO: return ka * Ia.",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"ka + Ia: the ambient term is a product, La = ka Ia.", [&](const GpuCase& c) { return ka(c) + Ia(c); }},
        {"ka alone: multiply by the ambient light Ia.", ka},
        {"Ia alone: multiply by the ambient coefficient ka.", Ia},
    };
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got, kMostOf));
}

// ---- the public tests' likely mistakes ----

// AmbientIndependentOfLight: blinnPhong where Ld = Ls = 0 against La = ka Ia.
GRADED_DIAGNOSIS(Lab03, AmbientIndependentOfLight, lab03::BlinnPhongSeen, seen) {
    const auto in = [&](const GpuCase& c) { return decode(seen.palette, c); };
    const auto La = [&](const GpuCase& c) { return oracle::ambient(in(c).m.ka, in(c).Ia); };
    const auto falloff = [&](const GpuCase& c) {
        const BlinnPhongInput i = in(c);
        return i.light.intensity / oracle::squaredDistance(i.p, i.light.position);
    };
    const auto nl = [&](const GpuCase& c) { return glm::dot(in(c).n, oracle::toLight(in(c).p, in(c).light.position)); };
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
    return likelyMistake(
        suspects, seen.cases, seen.got,
        [&](const GpuCase& c) { return glm::vec4(oracle::ambient(in(c).m.ka, in(c).Ia), 0.0f); }, kRelativeTolerance,
        kMostOf);
}

// ---- Blinn-Phong 反射模型: L = La + Ld + Ls ----

GRADED_TEST(Lab03, BlinnPhongMatchesFormula, 25) {
    expectViewsAgree(lab03Views());  // the same functions in the views (view_probes.h)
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
        cases.push_back(encode(random.index(kPaletteSize), light.position, light.intensity, random.uniform(kMinExponent, kMaxExponent), p, n,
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

}  // namespace hidden_lab03_ambient
