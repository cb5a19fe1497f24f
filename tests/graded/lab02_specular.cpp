// Lab 02's hidden graded tests: 高光 Specular highlights (shaders/02_specular/specular.glsl).
// blinnPhongSpecular runs on the GPU against the oracle (blinn_phong_oracle.h):
//   h = (v + l) / |v + l|,   Ls = ks (I/r^2) max(0, n . h)^p   (no max(0, n . l) factor),
// on general inputs and where Phong's R . v differs a lot from n . h. The lecture's claims,
// checked on the student's own results, and every view against the reference render are
// public tests (public/lab02_specular.cpp); this file names the likely mistake behind their
// failures (their diagnoses, grading/diagnosis.h), with the same suspects as its own tests.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "blinn_phong_oracle.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab02_inputs.h"
#include "public/views_agree.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab02_specular {

namespace {

using namespace grading;
using namespace graded;
using namespace lab02;

constexpr float kGrazing = 1e-3f;  // n . l at grazing incidence
// pow amplifies the float error of n . h p times: a correct solution that computes n . h a
// little differently (normalize(n), normalize(v + l), inversesqrt) is a few ulps off, so at
// p = 500 Ls may be ~2e-4 off. The tolerance of Ls: that amplification, or function_check.h's.
constexpr float kNDotHError = 1e-6f;
constexpr float kSpecularTolerance = std::max(kRelativeTolerance, kMaxExponent * kNDotHError);

glm::vec3 expectedLs(const SpecularInput& s) { return oracle::blinnPhongSpecular(s.ks, s.I, s.r2, s.n, s.v, s.l, s.p); }
float nDotH(const SpecularInput& s) { return glm::dot(s.n, oracle::halfVector(s.v, s.l)); }
// The case with its half vector, for messages.
SpecularInput withHalfVector(SpecularInput s) {
    s.h = oracle::halfVector(s.v, s.l);
    return s;
}
SpecularInput decode(const GpuCase& c) {
    return withHalfVector({glm::vec3(c.in[0]), c.in[0].w, c.in[1].w, glm::vec3(c.in[1]), glm::vec3(c.in[2]),
                           glm::vec3(c.in[3]), c.in[2].w});
}

// ---- likely mistakes (likely_mistake.h) ----

glm::vec3 falloff(const SpecularInput& s) { return s.ks * (s.I / s.r2); }
float lobe(float cosine, float p) { return std::pow(std::max(0.0f, cosine), p); }
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

const char* const kLecture = "Blinn-Phong 高光着色: Ls = ks (I/r²) max(0, n·h)^p with the half vector (半程向量) "
                             "h = halfVector(v, l) = (v + l)/‖v + l‖.";

// The mistakes a student's blinnPhongSpecular makes most often, as formulas (on a tie the first
// that explains the results wins: all zeros reads as the starter).
const std::vector<Suspect<SpecularInput>>& specularSuspects() {
    static const std::vector<Suspect<SpecularInput>> suspects = {
        {"Ls is 0 for every input here: is blinnPhongSpecular still the starter's return vec3(0.0)?",
         [](const SpecularInput&) { return glm::vec3(0.0f); }},
        {kPhongMistake,
         [](const SpecularInput& s) { return oracle::phongSpecular(s.ks, s.I, s.r2, s.n, s.v, s.l, s.p); }},
        {kNDotLMistake, [](const SpecularInput& s) { return expectedLs(s) * std::max(0.0f, glm::dot(s.n, s.l)); }},
        {kLightBelowMistake,
         [](const SpecularInput& s) { return glm::dot(s.n, s.l) > 0.0f ? expectedLs(s) : glm::vec3(0.0f); }},
        {"h = v + l is not normalised (归一化): ‖v + l‖ is up to 2, so n·h exceeds 1 and the power p explodes; "
         "h = (v + l)/‖v + l‖.",
         [](const SpecularInput& s) { return falloff(s) * lobe(glm::dot(s.n, s.v + s.l), s.p); }},
        {"h = (v − l)/‖v − l‖: the half vector is the bisector (角平分线) of v and l, (v + l)/‖v + l‖.",
         [](const SpecularInput& s) { return falloff(s) * lobe(glm::dot(s.n, glm::normalize(s.v - s.l)), s.p); }},
        {kExponentMistake,
         [](const SpecularInput& s) { return perChannelPow(falloff(s) * std::max(0.0f, nDotH(s)), s.p); }},
        {kExponentMistake,
         [](const SpecularInput& s) { return perChannelPow(s.ks, s.p) * (s.I / s.r2) * lobe(nDotH(s), s.p); }},
        {kExponentMistake,
         [](const SpecularInput& s) { return s.ks * std::pow(s.I / s.r2, s.p) * lobe(nDotH(s), s.p); }},
        {"no exponent p (余弦指数): the plain cosine max(0, n·h) gives a far too large highlight (标准的余弦相似度会产生"
         "很大的高光区域); Ls = ks (I/r²) max(0, n·h)^p.",
         [](const SpecularInput& s) { return falloff(s) * std::max(0.0f, nDotH(s)); }},
        {"no I/r²: the specular term falls off with the distance to the light like the diffuse one (光线衰减 Light "
         "falloff), Ls = ks (I/r²) max(0, n·h)^p.",
         [](const SpecularInput& s) { return s.ks * lobe(nDotH(s), s.p); }},
        {kFalloffRMistake,
         [](const SpecularInput& s) { return s.ks * (s.I / std::sqrt(s.r2)) * lobe(nDotH(s), s.p); }},
        {"no clamp: pow(n·h, p) of a negative n·h is NaN (pow() of a negative number is undefined in GLSL); "
         "clamp first, max(0, n·h)^p.",
         [](const SpecularInput& s) { return nDotH(s) < 0.0f ? glm::vec3(kNaN) : expectedLs(s); }},
        {"abs(n·h) instead of max(0, n·h): h below the surface (n·h < 0) gives no highlight.",
         [](const SpecularInput& s) { return falloff(s) * std::pow(std::abs(nDotH(s)), s.p); }},
        {"one channel of ks (ks.r) for all three: ks is a colour, Ls = ks (I/r²) max(0, n·h)^p channel by channel.",
         [](const SpecularInput& s) { return glm::vec3(s.ks.x) * (s.I / s.r2) * lobe(nDotH(s), s.p); }},
    };
    return suspects;
}

// Of the suspects that explain at least kExplainedShare of the student's results the oracle
// rejects, the one that explains the most of all the results; "" when none does.
std::string likelySpecularMistake(const std::vector<SpecularInput>& inputs, const std::vector<glm::vec4>& got) {
    return likelyMistake(
        specularSuspects(), inputs, got, [](const SpecularInput& s) { return glm::vec4(expectedLs(s), 0.0f); },
        kSpecularTolerance, MostOf::AllResults);
}

// ---- the plot: the cosine under the power, against n . h ----

// Ls / (ks I/r^2) = max(0, n . h)^p: its p-th root is the cosine itself, the same line for every p.
float pthRoot(float v, float p) { return std::copysign(std::pow(std::abs(v), 1.0f / p), v); }
float cosineUnderThePower(const GpuCase& c, const glm::vec4& result, int channel) {
    const SpecularInput s = decode(c);
    return pthRoot(result[channel] / falloff(s)[channel], s.p);
}
// Where max(0, n . h)^p is tiny, Ls is 0 or a denormal (which the GPU may flush to 0), and its
// root says nothing of n . h; above this the root is n . h.
constexpr float kLeastPlottedLobe = 1e-20f;
bool lobeIsShown(const GpuCase& c) {
    const SpecularInput s = decode(c);
    return nDotH(s) <= 0.0f || lobe(nDotH(s), s.p) >= kLeastPlottedLobe;
}
const PlotAxes kSpecularPlot{"n·h", "(Ls / (ks I/r²))^(1/p)",
                             "each channel: the cosine under the exponent p, max(0, n·h) when right",
                             sameInEveryChannel([](const GpuCase& c) { return nDotH(decode(c)); }), cosineUnderThePower,
                             kRgbChannels, AxisScale::Linear, AxisScale::Linear, lobeIsShown};

// blinnPhongSpecular on `inputs` against the oracle, with the likely mistake named first.
::testing::AssertionResult specularMatchesOracle(const std::vector<SpecularInput>& inputs, const std::string& hint) {
    const std::vector<glm::vec4> got = evaluateSpecular(inputs);
    const FunctionCheck check =
        withPlot({"blinnPhongSpecular", [](const GpuCase& c) { return glm::vec4(expectedLs(decode(c)), 0.0f); },
                  [](const GpuCase& c) { return describe(decode(c)); }, hint, kSpecularTolerance},
                 kSpecularPlot);
    return matchesOracleNaming(check, likelySpecularMistake(inputs, got), encodeAll(inputs), got);
}

}  // namespace

// ---- the public tests' likely mistakes ----

GRADED_DIAGNOSIS(Lab02, NoNDotLFactor, SpecularSeen, seen) { return likelySpecularMistake(seen.inputs, seen.got); }
GRADED_DIAGNOSIS(Lab02, HighlightNarrowsWithP, SpecularSeen, seen) {
    return likelySpecularMistake(seen.inputs, seen.got);
}
GRADED_DIAGNOSIS(Lab02, KsScalesHighlight, SpecularSeen, seen) { return likelySpecularMistake(seen.inputs, seen.got); }
GRADED_DIAGNOSIS(Lab02, SpecularFalloff, SpecularSeen, seen) { return likelySpecularMistake(seen.inputs, seen.got); }
GRADED_DIAGNOSIS(Lab02, NoHighlightBelowHorizon, SpecularSeen, seen) {
    return likelySpecularMistake(seen.inputs, seen.got);
}

// ---- Blinn-Phong 高光着色: Ls = ks (I/r^2) max(0, n . h)^p ----

GRADED_TEST(Lab02, SpecularMatchesFormula, 20) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
    SpecularRandom random(kSeed + 1);
    enum Kind { General, Highlight, ViewAtLight, GrazingLight, GrazingView, KindCount };
    std::vector<SpecularInput> inputs;
    for (int i = 0; i < kFunctionCases; ++i) {
        const Kind kind = Kind(i % KindCount);
        SpecularInput s;
        s.ks = random.ks();
        s.I = random.intensity();
        s.r2 = random.r2();
        s.p = i % 16 == 0 ? kMaxExponent : i % 16 == 1 ? std::round(random.exponent()) : random.exponent();
        s.v = random.unit();
        s.l = kind == ViewAtLight ? s.v : random.lightFor(s.v);
        const glm::vec3 h = oracle::halfVector(s.v, s.l);
        // Near the centre of the highlight (n close to h) unless General: there Ls is not ~0.
        s.n = kind == General ? random.unit() : random.around(h, random.uniform(0.0f, 3.0f * halfWidth(s.p)));
        if (kind == GrazingLight || kind == GrazingView) {
            // n . l (or n . v) = +-kGrazing, the other direction near its mirror image about n.
            glm::vec3& grazing = kind == GrazingLight ? s.l : s.v;
            glm::vec3& other = kind == GrazingLight ? s.v : s.l;
            grazing = random.around(s.n, std::acos(random.chance(0.5f) ? kGrazing : -kGrazing));
            other = random.around(glm::reflect(-grazing, s.n), random.uniform(0.0f, halfWidth(s.p)));
            if (glm::length(s.v + s.l) < kMinBisector) other = s.n;
        }
        inputs.push_back(s);
    }
    expectOk(specularMatchesOracle(inputs, kLecture));
}

GRADED_TEST(Lab02, HalfVectorNotReflection, 8) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
    // Where Blinn-Phong's n . h and Phong's R . v differ a lot: h tilted from n, v and l mirrored
    // about h (so R . v is far below n . h: the angle between R and v is about twice that
    // between n and h).
    constexpr int kCases = 256;
    constexpr float kMinTilt = 8.0f, kMaxTilt = 25.0f;      // degrees between n and h
    constexpr float kMinSpread = 15.0f, kMaxSpread = 60.0f;  // degrees between h and v (and l)
    constexpr float kMinAbove = 0.1f;                        // n . v and n . l
    constexpr float kDifferent = 0.25f;  // Phong and Blinn-Phong differ by this share at least
    constexpr float kMaxCaseExponent = 40.0f;
    SpecularRandom random(kSeed + 2);
    std::vector<SpecularInput> inputs;
    while (int(inputs.size()) < kCases) {
        SpecularInput s = clearlyLit(random);
        s.p = random.uniform(5.0f, kMaxCaseExponent);
        const glm::vec3 h = random.around(s.n, radians(random.uniform(kMinTilt, kMaxTilt)));
        const ViewAndLight vl = mirroredAbout(h, random.around(h, radians(random.uniform(kMinSpread, kMaxSpread))));
        s.v = vl.v, s.l = vl.l;
        const float blinn = largest(expectedLs(s)), phong = largest(oracle::phongSpecular(s.ks, s.I, s.r2, s.n, s.v, s.l, s.p));
        if (glm::dot(s.n, s.v) < kMinAbove || glm::dot(s.n, s.l) < kMinAbove ||
            std::abs(blinn - phong) < kDifferent * std::max(blinn, phong))
            continue;
        inputs.push_back(s);
    }
    expectOk(specularMatchesOracle(
        inputs, std::string(kLecture) + " On these inputs n·h and Phong's R·v (R = reflect(−l, n)) differ a lot: "
                                        "h is tilted from n, and R is about twice as far from v."));
}

}  // namespace hidden_lab02_specular
