// Lab 02's hidden graded tests: 高光 Specular highlights (shaders/02_specular/specular.glsl).
// halfVector and blinnPhongSpecular run on the GPU against the oracle (blinn_phong_oracle.h):
//   h = (v + l) / |v + l|,   Ls = ks (I/r^2) max(0, n . h)^p   (no max(0, n . l) factor);
// the lecture's claims are checked on the student's functions and renders: h bisects v and l,
// it is the half vector and not Phong's reflection vector, the exponent p narrows the lobe,
// Ls is linear in ks and falls off as I/r^2, nothing below the horizon, and the highlight
// sits where n . h is largest. Every view is compared with the reference solution by the
// public tests (public/lab02_specular.cpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "02_specular/scene.h"
#include "blinn_phong_oracle.h"
#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab02_views.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/sphere_scene.h"

namespace {

using namespace grading;
using namespace graded;
using namespace lab02;
namespace sc = sandbox::scene;
using sandbox::Image;

const std::vector<std::string> kIncludes = {"02_specular/specular.glsl"};

constexpr float kPi = 3.14159265f;
float radians(float degrees) { return degrees * kPi / 180.0f; }
float degrees(float radians) { return radians * 180.0f / kPi; }

// ---- generated inputs ----

constexpr unsigned kSeed = 202;
constexpr int kFunctionCases = 1216;  // 19 rows of the harness's 64
constexpr float kZeroChannelChance = 0.25f;  // ks per channel
constexpr float kMinBisector = 0.05f;        // |v + l| of the inputs: never v = -l
constexpr float kMinR2 = 0.5f, kMaxR2 = 1e4f;
constexpr float kMinIntensity = 0.5f, kMaxIntensity = 50.0f;
constexpr float kMinExponent = 1.0f, kMaxExponent = 500.0f;
constexpr float kGrazing = 1e-3f;  // n . l at grazing incidence
// pow amplifies the float error of n . h p times: a correct solution that computes n . h a
// little differently (normalize(n), normalize(v + l), inversesqrt) is a few ulps off, so at
// p = 500 Ls may be ~2e-4 off. The tolerance of Ls: that amplification, or function_check.h's.
constexpr float kNDotHError = 1e-6f;
constexpr float kSpecularTolerance = std::max(kRelativeTolerance, kMaxExponent * kNDotHError);

// Lab 02's inputs: unit vectors drawn from a height and an angle, and the ranges above.
class SpecularRandom : public graded::Random {
public:
    explicit SpecularRandom(unsigned seed) : Random(seed, Floats::Library, Units::Angles) {}
    // A unit vector at `angle` (radians) from the unit vector `axis`, in a random direction.
    glm::vec3 around(const glm::vec3& axis, float angle) {
        return glm::normalize(std::cos(angle) * axis + std::sin(angle) * perpendicular(axis));
    }
    // ks per RGB channel in [0, 1], each channel 0 with probability kZeroChannelChance.
    glm::vec3 ks() { return colour(kZeroChannelChance); }
    float exponent() { return logUniform(kMinExponent, kMaxExponent); }
    float r2() { return logUniform(kMinR2, kMaxR2); }
    float intensity() { return uniform(kMinIntensity, kMaxIntensity); }
    // A light direction for the view direction v, never opposite to it.
    glm::vec3 lightFor(const glm::vec3& v) {
        glm::vec3 l = unit();
        while (glm::length(v + l) < kMinBisector) l = unit();
        return l;
    }
};

// The angle between n and h at which max(0, n . h)^p falls to half its peak.
float halfWidth(float p) { return std::acos(std::pow(0.5f, 1.0f / p)); }
// v and its mirror image l about the unit vector h: then halfVector(v, l) = h (for h . v > 0).
struct ViewAndLight {
    glm::vec3 v, l;
};
ViewAndLight mirroredAbout(const glm::vec3& h, const glm::vec3& v) { return {v, 2.0f * glm::dot(h, v) * h - v}; }

// ---- blinnPhongSpecular on the GPU ----

struct SpecularInput {
    glm::vec3 ks;
    float I, r2;
    glm::vec3 n, v, l;
    float p;
};
// in0 = (ks, I), in1 = (n, r2), in2 = (v, p), in3 = (l, -)
GpuCase encode(const SpecularInput& s) {
    GpuCase c;
    c.in = {glm::vec4(s.ks, s.I), glm::vec4(s.n, s.r2), glm::vec4(s.v, s.p), glm::vec4(s.l, 0.0f)};
    return c;
}
SpecularInput decode(const GpuCase& c) {
    return {glm::vec3(c.in[0]), c.in[0].w, c.in[1].w, glm::vec3(c.in[1]), glm::vec3(c.in[2]), glm::vec3(c.in[3]),
            c.in[2].w};
}
std::vector<GpuCase> encodeAll(const std::vector<SpecularInput>& inputs) {
    std::vector<GpuCase> cases;
    for (const SpecularInput& s : inputs) cases.push_back(encode(s));
    return cases;
}

std::vector<glm::vec4> evaluateSpecular(const std::vector<SpecularInput>& inputs) {
    return runStudent(kIncludes,
                      "result = vec4(blinnPhongSpecular(in0.xyz, in0.w, in1.w, in1.xyz, in2.xyz, in3.xyz, in2.w), 0.0);",
                      encodeAll(inputs));
}

glm::vec3 expectedLs(const SpecularInput& s) { return oracle::blinnPhongSpecular(s.ks, s.I, s.r2, s.n, s.v, s.l, s.p); }
float nDotH(const SpecularInput& s) { return glm::dot(s.n, oracle::halfVector(s.v, s.l)); }
float rDotV(const SpecularInput& s) { return glm::dot(glm::reflect(-s.l, s.n), s.v); }

std::string describe(const SpecularInput& s) {
    return "ks = " + str(s.ks) + ", I = " + str(s.I) + ", r² = " + str(s.r2) + ", n = " + str(s.n) + ", v = " +
           str(s.v) + ", l = " + str(s.l) + ", p = " + str(s.p) + " (so n·h = " + str(nDotH(s)) + ", R·v = " +
           str(rDotV(s)) + ", n·l = " + str(glm::dot(s.n, s.l)) + ")";
}
float largest(const glm::vec3& c) { return std::max({c.x, c.y, c.z}); }

// The first index in [from, to) at which `wrong` holds, and at how many it does.
struct Found {
    int first = -1, count = 0;
};
Found findWrong(int from, int to, const std::function<bool(size_t)>& wrong) {
    Found f;
    for (int i = from; i < to; ++i)
        if (wrong(size_t(i)) && f.count++ == 0) f.first = i;
    return f;
}

// ---- likely mistakes (likely_mistake.h) ----

glm::vec3 falloff(const SpecularInput& s) { return s.ks * (s.I / s.r2); }
float lobe(float cosine, float p) { return std::pow(std::max(0.0f, cosine), p); }
glm::vec3 perChannelPow(const glm::vec3& base, float p) {
    return {std::pow(base.x, p), std::pow(base.y, p), std::pow(base.z, p)};
}
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

const char* const kLecture = "Blinn-Phong 高光着色: Ls = ks (I/r²) max(0, n·h)^p with the half vector (半程向量) "
                             "h = halfVector(v, l) = (v + l)/‖v + l‖.";
const char* const kPhongMistake =
    "max(0, R·v)^p with the reflection vector R = reflect(−l, n): that is the Phong model (Phong 模型), not "
    "Blinn-Phong. Blinn-Phong 是改进的模型: 观察角度与镜面反射角度接近 ⇔ 半程向量与法向量接近 — compare the half vector "
    "h = (v + l)/‖v + l‖ with the normal, max(0, n·h)^p.";
const char* const kNDotLMistake =
    "Ls multiplied by max(0, n·l): Blinn-Phong 没有考虑光线与平面的角度 — the lecture crosses that factor out "
    "(an empirical simplification); Ls = ks (I/r²) max(0, n·h)^p only.";
const char* const kExponentMistake =
    "the exponent p applied to ks or I/r² too (e.g. pow(ks * (I / r2) * max(0, n·h), p)): 余弦指数 p applies to "
    "max(0, n·h) only, Ls = ks (I/r²) max(0, n·h)^p.";

// The mistakes a student's blinnPhongSpecular makes most often, as formulas (on a tie the first
// that explains the results wins: all zeros reads as the starter).
const std::vector<Suspect<SpecularInput>>& specularSuspects() {
    static const std::vector<Suspect<SpecularInput>> suspects = {
        {"Ls is 0 for every input here: is blinnPhongSpecular still the starter's return vec3(0.0)?",
         [](const SpecularInput&) { return glm::vec3(0.0f); }},
        {kPhongMistake,
         [](const SpecularInput& s) { return oracle::phongSpecular(s.ks, s.I, s.r2, s.n, s.v, s.l, s.p); }},
        {kNDotLMistake, [](const SpecularInput& s) { return expectedLs(s) * std::max(0.0f, glm::dot(s.n, s.l)); }},
        {"no highlight where the light is below the surface (n·l < 0) although n·h > 0: Blinn-Phong 没有考虑光线与平面"
         "的角度 — Ls does not look at n·l at all.",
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
        {"I/r instead of I/r²: r2 is already the squared distance r².",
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
// "\nLikely mistake: ..." when a suspect explains the wrong results, else `otherwise`.
std::string likelyMistakeOr(const std::vector<SpecularInput>& inputs, const std::vector<glm::vec4>& got,
                            const std::string& otherwise) {
    const std::string likely = likelySpecularMistake(inputs, got);
    return likely.empty() ? otherwise : "\nLikely mistake: " + likely;
}

// blinnPhongSpecular on `inputs` against the oracle, with the likely mistake named first.
::testing::AssertionResult specularMatchesOracle(const std::vector<SpecularInput>& inputs, const std::string& hint) {
    const std::vector<glm::vec4> got = evaluateSpecular(inputs);
    FunctionCheck check{"blinnPhongSpecular", [](const GpuCase& c) { return glm::vec4(expectedLs(decode(c)), 0.0f); },
                        [](const GpuCase& c) { return describe(decode(c)); }, hint, kSpecularTolerance};
    return matchesOracleNaming(check, likelySpecularMistake(inputs, got), encodeAll(inputs), got);
}

// ---- scaling laws: Ls(changed) = factor Ls(base), channel by channel ----

struct Scaling {
    SpecularInput base, changed;
    glm::vec3 factor;
    std::string change;  // "ks (1, 1, 1) → (0.3, 0, 0.8)"
};
// What a wrong ratio Ls(changed) / Ls(base) usually means: the ratio a typical mistake gives.
using WrongRatio = Suspect<Scaling>;
// A highlight that is clearly there: Ls(base) at least this, so that ratios mean something.
constexpr float kClearHighlight = 1e-3f;
constexpr float kRatioTolerance = 1e-3f;

::testing::AssertionResult scalesAsTheLectureSays(const std::string& law, const std::vector<Scaling>& scalings,
                                                  const std::vector<WrongRatio>& wrongRatios) {
    std::vector<SpecularInput> inputs;
    for (const Scaling& s : scalings) inputs.push_back(s.base), inputs.push_back(s.changed);
    const std::vector<glm::vec4> got = evaluateSpecular(inputs);
    int wrong = 0, shown = -1;
    bool clearShown = false;
    std::vector<int> explained(wrongRatios.size(), 0);
    const auto clearHighlight = [&](size_t i) { return finite(got[2 * i]) && largest(glm::vec3(got[2 * i])) >= kClearHighlight; };
    for (size_t i = 0; i < scalings.size(); ++i) {
        const Scaling& s = scalings[i];
        const glm::vec3 base = glm::vec3(got[2 * i]), changed = glm::vec3(got[2 * i + 1]);
        const bool clear = clearHighlight(i);
        if (clear && finite(got[2 * i + 1]) &&
            closeEnough(glm::vec4(s.factor * base, 0.0f), glm::vec4(changed, 0.0f), kRatioTolerance))
            continue;
        // The example: the first wrong pair, or better the first whose base has a clear highlight.
        if (wrong++ == 0 || (clear && !clearShown)) shown = int(i), clearShown = clear;
        for (size_t m = 0; m < wrongRatios.size(); ++m)
            explained[m] += closeEnough(glm::vec4(wrongRatios[m].formula(s) * base, 0.0f), glm::vec4(changed, 0.0f),
                                        kRatioTolerance);
    }
    if (wrong == 0) return ::testing::AssertionSuccess();
    const Scaling& s = scalings[size_t(shown)];
    const glm::vec3 base = glm::vec3(got[2 * size_t(shown)]), changed = glm::vec3(got[2 * size_t(shown) + 1]);
    auto failure = ::testing::AssertionFailure();
    failure << law << "\nThis fails for " << wrong << " of " << scalings.size() << " pairs of inputs. For example "
            << describe(s.base) << ": yours is " << str(base);
    if (clearShown)
        failure << "; with " << s.change << " it must be " << str(s.factor) << " × that = " << str(s.factor * base)
                << ", yours is " << str(changed) << ".";
    else
        failure << ", but the highlight must be clearly there: expected " << str(expectedLs(s.base)) << ".";
    // The wrong ratio that explains the wrong pairs, else the wrong formula that explains the results.
    for (size_t m = 0; m < wrongRatios.size(); ++m)
        if (clearShown && explained[m] >= kExplainedShare * wrong)
            return failure << "\nLikely mistake: " << wrongRatios[m].mistake;
    return failure << likelyMistakeOr(inputs, got, "");
}

// ks at least kLeastKs per channel and the light near, so that a highlight clearly shows; n
// random, v, l and p for the caller to choose.
constexpr float kLeastKs = 0.1f, kMaxNearR2 = 20.0f;
SpecularInput clearlyLit(SpecularRandom& random) {
    SpecularInput s;
    s.ks = random.ks() + glm::vec3(kLeastKs);
    s.I = random.intensity();
    s.r2 = random.uniform(1.0f, kMaxNearR2);
    s.n = random.unit();
    return s;
}

// Inputs in a highlight (n close to h) with a falloff near 1, so that Ls is clearly there.
SpecularInput inHighlight(SpecularRandom& random, float maxExponent) {
    SpecularInput s;
    s.ks = glm::vec3(1.0f);
    s.I = random.uniform(1.0f, 10.0f);
    s.r2 = random.uniform(1.0f, 10.0f);
    s.p = random.logUniform(kMinExponent, maxExponent);
    s.v = random.unit();
    s.l = random.lightFor(s.v);
    s.n = random.around(oracle::halfVector(s.v, s.l), random.uniform(0.0f, halfWidth(s.p)));
    return s;
}

}  // namespace

// ---- 半程向量 The half vector ----

GRADED_TEST(Lab02, HalfVectorIsBisector, 10) {
    constexpr int kSameDirection = 64;  // cases with v = l
    constexpr float kUnitTolerance = 1e-4f;
    SpecularRandom random(kSeed);
    std::vector<GpuCase> cases;
    for (int i = 0; i < kFunctionCases; ++i) {
        const glm::vec3 v = random.unit();
        const glm::vec3 l = i < kSameDirection ? v : random.lightFor(v);
        cases.push_back({{glm::vec4(v, 0.0f), glm::vec4(l, 0.0f)}});
    }
    const auto got = runStudent(kIncludes, "result = vec4(halfVector(in0.xyz, in1.xyz), 0.0);", cases);

    const auto v = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const auto l = [](const GpuCase& c) { return glm::vec3(c.in[1]); };
    const auto inputs = [&](const GpuCase& c) { return "v = " + str(v(c)) + ", l = " + str(l(c)); };
    // The finite results that break `broken`.
    const auto findBroken = [&](const std::function<bool(const GpuCase&, const glm::vec3&)>& broken) {
        return findWrong(0, int(cases.size()), [&](size_t i) { return finite(got[i]) && broken(cases[i], glm::vec3(got[i])); });
    };
    const std::string ofAll = " of " + std::to_string(cases.size()) + " inputs";

    const Found notUnit = findBroken(
        [](const GpuCase&, const glm::vec3& h) { return std::abs(glm::length(h) - 1.0f) > kUnitTolerance; });
    if (notUnit.count) {
        const glm::vec3 h{got[size_t(notUnit.first)]};
        ADD_FAILURE() << "半程向量 h must be a unit vector (归一化 normalised): for " << inputs(cases[size_t(notUnit.first)])
                      << " yours is h = " << str(h) << " with ‖h‖ = " << str(glm::length(h)) << " (" << notUnit.count
                      << ofAll << "). Divide v + l by its length: h = (v + l)/‖v + l‖.";
        return;
    }
    const Found notBisector = findBroken([&](const GpuCase& c, const glm::vec3& h) {
        return std::abs(glm::dot(h, v(c)) - glm::dot(h, l(c))) > kUnitTolerance || glm::dot(h, v(c) + l(c)) <= 0.0f;
    });
    if (notBisector.count) {
        const GpuCase& c = cases[size_t(notBisector.first)];
        const glm::vec3 h{got[size_t(notBisector.first)]};
        ADD_FAILURE() << "半程向量 h = bisector(v, l) (角平分线): h lies between v and l, at the same angle from both, so "
                         "h·v = h·l > 0. For "
                      << inputs(c) << " yours is h = " << str(h) << ", with h·v = " << str(glm::dot(h, v(c)))
                      << " and h·l = " << str(glm::dot(h, l(c))) << " (" << notBisector.count << ofAll
                      << "). Is it v − l? v − l points from l to v, not between them: h = (v + l)/‖v + l‖.";
        return;
    }
    FunctionCheck check{"halfVector",
                        [&](const GpuCase& c) { return glm::vec4(oracle::halfVector(v(c), l(c)), 0.0f); }, inputs,
                        "半程向量 h = (v + l)/‖v + l‖, the unit bisector of v and l; for v = l it is v."};
    expectOk(matchesOracle(check, cases, got));
}

// ---- Blinn-Phong 高光着色: Ls = ks (I/r^2) max(0, n . h)^p ----

GRADED_TEST(Lab02, SpecularMatchesFormula, 20) {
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

GRADED_TEST(Lab02, NoNDotLFactor, 8) {
    // The light at a grazing angle (n . l small, some cases just below the surface) and v near
    // its mirror direction, so that n . h is large: the highlight is bright, whatever n . l.
    constexpr int kCases = 256;
    constexpr float kMinNL = 0.02f, kMaxNL = 0.5f;  // light above the surface
    constexpr float kBelowShare = 0.2f;             // cases with the light just below ...
    constexpr float kMinBelowNL = -0.2f, kMaxBelowNL = -0.01f;
    constexpr float kMaxViewTilt = 20.0f;  // ... and v within this many degrees of n
    constexpr float kMaxBelowExponent = 8.0f;
    SpecularRandom random(kSeed + 3);
    std::vector<SpecularInput> inputs;
    while (int(inputs.size()) < kCases) {
        SpecularInput s = clearlyLit(random);
        if (random.chance(kBelowShare)) {
            s.p = random.uniform(kMinExponent, kMaxBelowExponent);
            s.l = random.around(s.n, std::acos(random.uniform(kMinBelowNL, kMaxBelowNL)));
            s.v = random.around(s.n, radians(random.uniform(0.0f, kMaxViewTilt)));
        } else {
            s.p = random.logUniform(10.0f, 150.0f);
            s.l = random.around(s.n, std::acos(random.uniform(kMinNL, kMaxNL)));
            s.v = random.around(glm::reflect(-s.l, s.n), random.uniform(0.0f, halfWidth(s.p)));
        }
        if (glm::length(s.v + s.l) < kMinBisector || largest(expectedLs(s)) < kClearHighlight * largest(falloff(s)))
            continue;
        inputs.push_back(s);
    }
    expectOk(specularMatchesOracle(
        inputs, std::string(kLecture) +
                    " There is no max(0, n·l) factor: Blinn-Phong 没有考虑光线与平面的角度 (crossed out in the lecture), so "
                    "with the light at a grazing angle and h close to n the highlight stays bright."));
}

// ---- 余弦指数 The cosine exponent p ----

GRADED_TEST(Lab02, HighlightNarrowsWithP, 8) {
    // n = +z; h swept from n down to the horizon, v and l mirrored about it: n . h = cos(angle).
    constexpr float kStepDegrees = 0.1f, kSweepDegrees = 90.0f;
    constexpr float kSpreadDegrees = 30.0f;                // between h and v (and l)
    constexpr float kKs = 0.6f, kI = 2.0f, kR2 = 2.0f;     // the peak ks I/r² = 0.6: any power of it shows
    constexpr float kPeakTolerance = 1e-3f;                // relative
    constexpr float kWidthTolerance = 0.03f, kMinWidthTolerance = 0.2f;  // relative; degrees
    const auto& powers = specular::kCosinePowers;
    const int steps = int(std::lround(kSweepDegrees / kStepDegrees)) + 1;
    const glm::vec3 n{0.0f, 0.0f, 1.0f}, across{0.0f, 1.0f, 0.0f};
    std::vector<SpecularInput> inputs;
    for (float p : powers)
        for (int i = 0; i < steps; ++i) {
            const float angle = radians(i * kStepDegrees), spread = radians(kSpreadDegrees);
            const glm::vec3 h{std::sin(angle), 0.0f, std::cos(angle)};
            const ViewAndLight vl = mirroredAbout(h, std::cos(spread) * h + std::sin(spread) * across);
            inputs.push_back({glm::vec3(kKs), kI, kR2, n, vl.v, vl.l, p});
        }
    const std::vector<glm::vec4> got = evaluateSpecular(inputs);
    const float peak = kKs * kI / kR2;

    std::string peaks, widths, wantWidths;
    bool peaksRight = true, peaksVary = false, widthsRight = true, allSameWidth = true;
    float firstWidth = 0.0f;
    for (size_t k = 0; k < powers.size(); ++k) {
        const auto at = [&](int i) { return got[k * steps + size_t(i)].x; };
        const std::string forP = " (p = " + str(powers[k]) + ")";
        peaks += (k ? ", " : "") + str(at(0)) + forP;
        peaksRight = peaksRight && finite(got[k * steps]) && closeEnough(peak, at(0), kPeakTolerance);
        peaksVary = peaksVary || !closeEnough(got[0].x, at(0), kPeakTolerance);
        // The first angle at which Ls falls below half its peak, linearly interpolated.
        float width = kSweepDegrees;
        for (int i = 1; i < steps; ++i)
            if (at(i) < 0.5f * at(0)) {
                width = (i - 1 + (at(i - 1) - 0.5f * at(0)) / (at(i - 1) - at(i))) * kStepDegrees;
                break;
            }
        const float want = degrees(halfWidth(powers[k]));
        widthsRight = widthsRight && std::abs(width - want) <= std::max(kMinWidthTolerance, kWidthTolerance * want);
        if (k == 0) firstWidth = width;
        allSameWidth = allSameWidth && std::abs(width - firstWidth) < kMinWidthTolerance;
        widths += (k ? ", " : "") + str(width) + "°" + forP;
        wantWidths += (k ? ", " : "") + str(want) + "°" + forP;
    }
    if (!peaksRight) {
        ADD_FAILURE() << "余弦指数 p: at the centre of the highlight n·h = 1, so Ls = ks (I/r²) · 1^p = " << str(peak)
                      << " whatever p (here ks = " << str(kKs) << ", I = " << str(kI) << ", r² = " << str(kR2)
                      << "); yours there is " << peaks << "."
                      << likelyMistakeOr(inputs, got,
                                         peaksVary ? "\nThe exponent p applies to max(0, n·h) only — not to ks, not to "
                                                     "I/r²: Ls = ks (I/r²) max(0, n·h)^p."
                                                   : "");
        return;
    }
    if (!widthsRight)
        ADD_FAILURE() << "余弦指数 p: 增加指数 p 使反射波变窄 — the highlight narrows as p grows. Its half-width (the angle "
                         "between n and h at which Ls falls to half its peak, where max(0, n·h)^p = 1/2) must be "
                      << wantWidths << "; yours is " << widths << "."
                      << likelyMistakeOr(inputs, got,
                                         allSameWidth ? "\nYours is the same for every p: is the exponent p missing? "
                                                        "Ls = ks (I/r²) max(0, n·h)^p."
                                                      : "");
}

GRADED_TEST(Lab02, KsScalesHighlight, 6) {
    constexpr int kPairs = 608;
    SpecularRandom random(kSeed + 4);
    std::vector<Scaling> scalings;
    for (int i = 0; i < kPairs; ++i) {
        const SpecularInput base = inHighlight(random, kMaxExponent / 4);
        SpecularInput changed = base;
        changed.ks = random.ks();
        scalings.push_back({base, changed, changed.ks, "ks " + str(base.ks) + " → " + str(changed.ks)});
    }
    expectOk(scalesAsTheLectureSays(
        "镜面反射光系数 ks: Ls = ks (I/r²) max(0, n·h)^p is linear in ks, channel by channel: ks = (0.3, 0, 0.8) gives "
        "0.3, 0 and 0.8 times the highlight of ks = (1, 1, 1) in red, green and blue.",
        scalings,
        {{kExponentMistake, [](const Scaling& s) { return perChannelPow(s.factor, s.changed.p); }},
         {"one channel of ks for all three: use ks as a vec3, per channel.",
          [](const Scaling& s) { return glm::vec3(s.factor.x); }},
         {"Ls does not change with ks: multiply by ks.", [](const Scaling&) { return glm::vec3(1.0f); }}}));
}

// ---- 光线衰减 Light falloff ----

GRADED_TEST(Lab02, SpecularFalloff, 6) {
    constexpr int kPairs = 608;
    constexpr float kMaxFarther = 100.0f;  // r² times up to this
    constexpr float kMinBrighter = 0.2f, kMaxBrighter = 5.0f;  // I times this
    SpecularRandom random(kSeed + 5);
    std::vector<Scaling> scalings;
    for (int i = 0; i < kPairs; ++i) {
        const SpecularInput base = inHighlight(random, kMaxExponent / 4);
        SpecularInput changed = base;
        if (i % 2 == 0) {
            changed.r2 = base.r2 * random.uniform(1.5f, kMaxFarther);
            scalings.push_back({base, changed, glm::vec3(base.r2 / changed.r2),
                                "r² " + str(base.r2) + " → " + str(changed.r2) + " (the light farther away)"});
        } else {
            changed.I = base.I * random.uniform(kMinBrighter, kMaxBrighter);
            scalings.push_back({base, changed, glm::vec3(changed.I / base.I), "I " + str(base.I) + " → " + str(changed.I)});
        }
    }
    expectOk(scalesAsTheLectureSays(
        "光线衰减 Light falloff: the highlight receives I/r² of the light, as the diffuse term does: Ls = ks (I/r²) "
        "max(0, n·h)^p is proportional to I and to 1/r² (twice the distance, 4× r²: a quarter of the highlight).",
        scalings,
        {{"no I/r² on the specular term: Ls = ks (I/r²) max(0, n·h)^p.", [](const Scaling&) { return glm::vec3(1.0f); }},
         {"I/r instead of I/r²: r2 is already the squared distance r².",
          [](const Scaling& s) { return glm::sqrt(s.factor); }},
         {"the exponent p applied to I/r² too: 余弦指数 p applies to max(0, n·h) only.",
          [](const Scaling& s) { return perChannelPow(s.factor, s.changed.p); }}}));
}

// ---- nothing below the horizon ----

GRADED_TEST(Lab02, NoHighlightBelowHorizon, 8) {
    // h below the surface (n . h < 0), just below to far below, with integer and non-integer p;
    // and a few inputs in the highlight, which must be lit.
    constexpr int kBelow = 512, kLit = 64;
    constexpr float kMaxBelowDegrees = 60.0f;  // h at 90° + up to this from n
    constexpr float kJustBelowDegrees = 0.05f;
    const float kExponents[] = {1.0f, 2.5f, 10.0f, 37.3f, 150.0f, 150.5f, 333.3f, kMaxExponent};
    SpecularRandom random(kSeed + 6);
    std::vector<SpecularInput> inputs;
    for (int i = 0; i < kBelow + kLit; ++i) {
        SpecularInput s = clearlyLit(random);
        const bool below = i < kBelow;
        s.p = below ? kExponents[i % std::size(kExponents)] : random.uniform(kMinExponent, 10.0f);
        const float tilt = below ? 90.0f + random.logUniform(kJustBelowDegrees, kMaxBelowDegrees) : random.uniform(0.0f, 10.0f);
        const glm::vec3 h = random.around(s.n, radians(tilt));
        const ViewAndLight vl = mirroredAbout(h, random.around(h, radians(random.uniform(0.0f, 80.0f))));
        s.v = vl.v, s.l = vl.l;
        inputs.push_back(s);
    }
    const std::vector<glm::vec4> got = evaluateSpecular(inputs);
    const auto example = [&](int i) {
        return "For example " + describe(inputs[size_t(i)]) + ": yours is " + str(glm::vec3(got[size_t(i)])) + ".";
    };
    // What must not come out below the horizon, and what it usually means (unless a suspect
    // explains the results).
    struct Wrong {
        const char* what;
        std::function<bool(const glm::vec3&)> is;
        const char* guess;
    };
    const Wrong wrongs[] = {
        {"NaN or Inf", [](const glm::vec3& c) { return !finite(glm::vec4(c, 0.0f)); },
         "\npow() of a negative number is undefined in GLSL (NaN here): clamp first, pow(max(0.0, n·h), p)."},
        {"negative", [](const glm::vec3& c) { return std::min({c.x, c.y, c.z}) < 0.0f; },
         "\nClamp before the power: max(0, n·h)^p."},
        {"positive", [](const glm::vec3& c) { return largest(c) > kAbsoluteTolerance; },
         "\nmax(0, n·h) clamps a negative n·h to 0 (not abs(n·h))."},
    };
    for (const Wrong& w : wrongs) {
        const Found found = findWrong(0, kBelow, [&](size_t i) { return w.is(glm::vec3(got[i])); });
        if (!found.count) continue;
        ADD_FAILURE() << "Blinn-Phong 高光: where h points below the surface (n·h < 0) Ls = ks (I/r²) max(0, n·h)^p = 0 "
                         "— never negative, never NaN. Yours is "
                      << w.what << " for " << found.count << " of " << kBelow << " inputs with n·h < 0. "
                      << example(found.first) << likelyMistakeOr(inputs, got, w.guess);
        return;
    }
    const Found dark = findWrong(kBelow, kBelow + kLit, [&](size_t i) { return !(largest(glm::vec3(got[i])) > kClearHighlight); });
    if (dark.count)
        ADD_FAILURE() << "Blinn-Phong 高光: in the highlight (n·h close to 1) Ls = ks (I/r²) max(0, n·h)^p is clearly "
                         "there, but yours is not for "
                      << dark.count << " of " << kLit << " such inputs. " << example(dark.first) << " Expected "
                      << str(expectedLs(inputs[size_t(dark.first)])) << "." << likelyMistakeOr(inputs, got, "");
}

// ---- the highlight in the render ----

GRADED_TEST(Lab02, HighlightWhereNDotHIsLargest, 6) {
    // The shaded view with kd = 0 shows Ls alone: its brightest pixel must be where n . h is
    // largest on the sphere (观察角度与镜面反射角度接近 ⇔ 半程向量与法向量接近).
    constexpr float kMaxDistance = 2.5f;  // pixels
    constexpr int kLeastAboveBackground = 30;  // 8-bit levels (summed over RGB)
    const Image image = renderView(kLab, "shaded", Shaders::Student, {kViewSize, kViewSize, {"kd=0"}});
    const SphereView sphere(image.width, image.height, SphereView::RayFrom::Eye);
    float bestNH = -2.0f;
    glm::vec2 expected{0.0f};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (const auto s = sphere.at(x, y)) {
                const float nh = glm::dot(s->n, oracle::halfVector(oracle::toLight(s->p, sc::kSphereEye),
                                                                   oracle::toLight(s->p, sc::kDefaultLightPosition)));
                if (nh > bestNH) bestNH = nh, expected = {float(x), float(y)};
            }
    // The centre of the brightest pixels (summed RGB) of the student's render.
    const auto brightness = [&](int x, int y) {
        const glm::ivec3 c = rgb(image, x, y);
        return c.r + c.g + c.b;
    };
    int brightest = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) brightest = std::max(brightest, brightness(x, y));
    glm::vec2 sum{0.0f};
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (brightness(x, y) == brightest) sum += glm::vec2(x, y), ++count;
    const glm::vec2 yours = sum / float(count);
    const glm::vec3 background = glm::round(sc::kClearColour * 255.0f);
    const std::string where = "In the shaded view rendered with kd = 0 (so only Ls shows), n·h is largest at " +
                              pixelName(expected, image.height) + " (computed from scene.h's sphere, camera and light)";
    if (brightest < int(background.x + background.y + background.z) + kLeastAboveBackground) {
        ADD_FAILURE() << "Blinn-Phong 高光: the highlight must sit where n·h is largest (半程向量与法向量接近). " << where
                      << ", but your render has no highlight at all.";
        return;
    }
    const float distance = glm::length(yours - expected);
    if (distance > kMaxDistance)
        ADD_FAILURE() << "Blinn-Phong 高光: the highlight must sit where n·h is largest (观察角度与镜面反射角度接近 ⇔ "
                         "半程向量与法向量接近). "
                      << where << ", but your brightest pixel is " << pixelName(yours, image.height) << ", "
                      << str(distance) << " pixels away. h = (v + l)/‖v + l‖ with v and l both pointing away from the "
                      << "surface, to the viewer and to the light.";
}
