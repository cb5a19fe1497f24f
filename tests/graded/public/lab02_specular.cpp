// Lab 02's public graded tests: 高光 Specular highlights (shaders/02_specular/specular.glsl).
// The lecture's claims, checked on the student's own results: h is the unit bisector of v and
// l, the exponent p narrows the highlight, Ls is linear in ks and falls off as I/r², it does
// not depend on n·l, nothing below the horizon, and the highlight sits where the reference
// render's does; every view against the reference render. The inputs are built from the half
// vector h (v and l mirrored about it), never from the student's formula. halfVector and
// blinnPhongSpecular against the lecture's formulas (and Phong's R·v against n·h) are hidden
// tests; the hidden file also names the likely mistake behind a failure here (diagnosis.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "02_specular/scene.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab02_inputs.h"
#include "public/lab02_views.h"
#include "public/views_agree.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab02_specular {

namespace {

using namespace grading;
using namespace graded;
using namespace lab02;
namespace sc = sandbox::scene;
using sandbox::Image;

// "\nLikely mistake: ..." when the hidden diagnosis names one (never in a handout), else `otherwise`.
std::string likelyMistakeOr(const std::vector<SpecularInput>& inputs, const std::vector<glm::vec4>& got,
                            const std::string& otherwise) {
    const std::string likely = diagnosis(SpecularSeen{inputs, got});
    return likely.empty() ? otherwise : "\nLikely mistake: " + likely;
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

// Every base input has n within the highlight's half-width of h, so max(0, n·h)^p >= 1/2 there.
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
        failure << ", but the highlight must be clearly there: n is within the highlight's half-width of h "
                   "(max(0, n·h)^p ≥ 1/2), so Ls is at least half of ks (I/r²).";
    // The wrong ratio that explains the wrong pairs, else the likely mistake behind the results.
    for (size_t m = 0; m < wrongRatios.size(); ++m)
        if (clearShown && explained[m] >= kExplainedShare * wrong)
            return failure << "\nLikely mistake: " << wrongRatios[m].mistake;
    return failure << likelyMistakeOr(inputs, got, "");
}

// Inputs in a highlight with a falloff near 1, so that Ls is clearly there: the half vector h
// first, v around it and l its mirror image, and n within the highlight's half-width of h.
constexpr float kMaxSpreadDegrees = 85.0f;  // between h and v (and l): |v + l| >= 2 cos 85° > kMinBisector
SpecularInput inHighlight(SpecularRandom& random, float maxExponent) {
    SpecularInput s;
    s.ks = glm::vec3(1.0f);
    s.I = random.uniform(1.0f, 10.0f);
    s.r2 = random.uniform(1.0f, 10.0f);
    s.p = random.logUniform(kMinExponent, maxExponent);
    s.h = random.unit();
    const ViewAndLight vl = mirroredAbout(s.h, random.around(s.h, radians(random.uniform(0.0f, kMaxSpreadDegrees))));
    s.v = vl.v, s.l = vl.l;
    s.n = random.around(s.h, random.uniform(0.0f, halfWidth(s.p)));
    return s;
}

}  // namespace

// ---- 半程向量 The half vector ----

GRADED_TEST(Lab02, HalfVectorIsBisector, 10) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
    constexpr int kSameDirection = 64;  // cases with v = l
    constexpr float kUnitTolerance = 1e-4f;
    constexpr double kLeastSine = 1e-3;  // |v × l|: v and l far enough from parallel to span a plane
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
    const Found nonFinite = findWrong(0, int(cases.size()), [&](size_t i) { return !finite(got[i]); });
    if (nonFinite.count) {
        ADD_FAILURE() << "半程向量 h = (v + l)/‖v + l‖ is a unit vector for every v and l here (never v = −l), but yours "
                         "is NaN or Inf for "
                      << nonFinite.count << ofAll << ": for " << inputs(cases[size_t(nonFinite.first)]) << " yours is h = "
                      << str(glm::vec3(got[size_t(nonFinite.first)])) << ".";
        return;
    }
    // Unit, at the same angle from v and l and towards them: h is the bisector when it also lies
    // in the plane of v and l (for v = l: when it is v).
    const auto outOfPlane = [&](const GpuCase& c, const glm::vec3& h) {
        const glm::dvec3 across = glm::cross(glm::dvec3(v(c)), glm::dvec3(l(c)));
        return glm::length(across) < kLeastSine ? 0.0 : glm::dot(glm::dvec3(h), across) / glm::length(across);
    };
    const Found notInPlane = findBroken([&](const GpuCase& c, const glm::vec3& h) {
        if (v(c) == l(c)) return glm::any(glm::greaterThan(glm::abs(h - v(c)), glm::vec3(kUnitTolerance)));
        return std::abs(outOfPlane(c, h)) > kUnitTolerance;
    });
    if (notInPlane.count) {
        const GpuCase& c = cases[size_t(notInPlane.first)];
        const glm::vec3 h{got[size_t(notInPlane.first)]};
        if (v(c) == l(c))
            ADD_FAILURE() << "半程向量 h = bisector(v, l) (角平分线): for v = l the bisector is v itself. For " << inputs(c)
                          << " yours is h = " << str(h) << " (" << notInPlane.count << ofAll
                          << " are off the bisector of v and l): h = (v + l)/‖v + l‖.";
        else
            ADD_FAILURE() << "半程向量 h = bisector(v, l) (角平分线) lies in the plane of v and l, half-way between them. "
                             "For "
                          << inputs(c) << " yours is h = " << str(h) << ", " << str(float(outOfPlane(c, h)))
                          << " out of that plane (along v × l) (" << notInPlane.count << ofAll
                          << " are off the bisector of v and l): h = (v + l)/‖v + l‖.";
        return;
    }
    // The file's rule: where v + l vanishes (v = -l exactly, or nearly) return v, never NaN. Each
    // v with l = -v exactly, and l turned from -v by a tiny angle (‖v + l‖ about that angle).
    constexpr int kOppositeCases = 64;
    constexpr float kNearlyOpposite[] = {1e-7f, 1e-5f, 1e-3f};  // radians from -v
    std::vector<GpuCase> opposite;
    for (int i = 0; i < kOppositeCases; ++i) {
        const glm::vec3 w = random.unit();
        opposite.push_back({{glm::vec4(w, 0.0f), glm::vec4(-w, 0.0f)}});
        for (float angle : kNearlyOpposite)
            opposite.push_back({{glm::vec4(w, 0.0f), glm::vec4(random.around(-w, angle), 0.0f)}});
    }
    const auto gotOpposite = runStudent(kIncludes, "result = vec4(halfVector(in0.xyz, in1.xyz), 0.0);", opposite);
    for (size_t i = 0; i < opposite.size(); ++i) {
        const GpuCase& c = opposite[i];
        const glm::vec3 h{gotOpposite[i]}, bisector = v(c) + l(c);
        // v itself; or, nearly opposite, a unit vector (the bisector, whose direction float
        // rounding of v + l leaves uncertain, where the file's test finds it long enough).
        const bool isV = finite(gotOpposite[i]) && glm::length(h - v(c)) <= kUnitTolerance;
        const bool isUnit = finite(gotOpposite[i]) && std::abs(glm::length(h) - 1.0f) <= kUnitTolerance;
        if (isV || (isUnit && v(c) != -l(c))) continue;
        ADD_FAILURE() << "半程向量 h where v + l vanishes: for " << inputs(c) << " (‖v + l‖ = " << str(glm::length(bisector))
                      << ") yours is h = " << str(h)
                      << ". The light exactly (or nearly) opposite the viewer has no bisector; as your file says, "
                         "return v there (when ‖v + l‖ is nearly 0), never NaN, Inf or a vector that is not unit.";
        return;
    }
}

// ---- Blinn-Phong 高光着色: no n·l factor ----

GRADED_TEST(Lab02, NoNDotLFactor, 8) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
    // Pairs with the same n, h, ks, I, r² and p: the light and the eye along h (n·l = n·h), then
    // the light at a grazing angle (n·l small, some cases just below the surface) and v its
    // mirror image about h. n·h is the same, so Ls must be too, whatever n·l.
    constexpr int kPairs = 256;
    constexpr float kMinNL = 0.02f, kMaxNL = 0.5f;  // light above the surface
    constexpr float kBelowShare = 0.2f;             // pairs with the light just below ...
    constexpr float kMinBelowNL = -0.2f, kMaxBelowNL = -0.01f;
    constexpr float kMaxBelowExponent = 8.0f;  // ... and a wide highlight
    SpecularRandom random(kSeed + 3);
    std::vector<Scaling> scalings;
    for (int i = 0; i < kPairs; ++i) {
        SpecularInput along = clearlyLit(random);
        const bool below = i < kBelowShare * kPairs;
        along.p = below ? random.uniform(kMinExponent, kMaxBelowExponent) : random.logUniform(10.0f, 150.0f);
        SpecularInput grazing;
        do {  // until v, the mirror image of l about h, is not nearly -l
            along.h = random.around(along.n, random.uniform(0.0f, halfWidth(along.p)));
            along.v = along.l = along.h;
            grazing = along;
            const float nl = below ? random.uniform(kMinBelowNL, kMaxBelowNL) : random.uniform(kMinNL, kMaxNL);
            grazing.l = random.around(along.n, std::acos(nl));
        } while (glm::dot(grazing.l, along.h) < kMinBisector);
        grazing.v = mirroredAbout(along.h, grazing.l).l;
        scalings.push_back({along, grazing, glm::vec3(1.0f),
                            "the light at a grazing angle, l = " + str(grazing.l) + " (n·l = " +
                                str(glm::dot(along.n, grazing.l)) + "), and v = " + str(grazing.v) +
                                " its mirror image about h (n·h the same)"});
    }
    const auto nl = [](const SpecularInput& s) { return std::max(0.0f, glm::dot(s.n, s.l)); };
    expectOk(scalesAsTheLectureSays(
        "Blinn-Phong 高光着色: Ls = ks (I/r²) max(0, n·h)^p. There is no max(0, n·l) factor: Blinn-Phong "
        "没有考虑光线与平面的角度 (crossed out in the lecture), so with h as close to n the highlight is as bright with the "
        "light at a grazing angle as with the light and the eye along h.",
        scalings,
        {{kLightBelowMistake,
          [](const Scaling& s) { return glm::vec3(glm::dot(s.changed.n, s.changed.l) > 0.0f ? 1.0f : 0.0f); }},
         {kNDotLMistake, [nl](const Scaling& s) { return glm::vec3(nl(s.changed) / nl(s.base)); }}}));
}

// ---- 余弦指数 The cosine exponent p ----

GRADED_TEST(Lab02, HighlightNarrowsWithP, 8) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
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
            inputs.push_back({glm::vec3(kKs), kI, kR2, n, vl.v, vl.l, p, h});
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
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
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
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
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
         {kFalloffRMistake, [](const Scaling& s) { return glm::sqrt(s.factor); }},
         {"the exponent p applied to I/r² too: 余弦指数 p applies to max(0, n·h) only.",
          [](const Scaling& s) { return perChannelPow(s.factor, s.changed.p); }}}));
}

// ---- nothing below the horizon ----

GRADED_TEST(Lab02, NoHighlightBelowHorizon, 8) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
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
        s.h = random.around(s.n, radians(tilt));
        const ViewAndLight vl = mirroredAbout(s.h, random.around(s.h, radians(random.uniform(0.0f, 80.0f))));
        s.v = vl.v, s.l = vl.l;
        inputs.push_back(s);
    }
    const std::vector<glm::vec4> got = evaluateSpecular(inputs);
    const auto example = [&](int i) {
        return "For example " + describe(inputs[size_t(i)]) + ": yours is " + str(glm::vec3(got[size_t(i)])) + ".";
    };
    // What must not come out below the horizon, and what it usually means (unless the hidden
    // diagnosis names the likely mistake).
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
                      << dark.count << " of " << kLit << " such inputs. " << example(dark.first)
                      << likelyMistakeOr(inputs, got, "");
}

// ---- the highlight in the render ----

namespace {

// The centre of the brightest pixels (summed RGB) of a render, and how bright they are.
struct Brightest {
    glm::vec2 centre{0.0f};
    int brightness = 0;
};
Brightest brightestPixels(const Image& image) {
    const auto brightness = [&](int x, int y) {
        const glm::ivec3 c = rgb(image, x, y);
        return c.r + c.g + c.b;
    };
    Brightest b;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) b.brightness = std::max(b.brightness, brightness(x, y));
    glm::vec2 sum{0.0f};
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (brightness(x, y) == b.brightness) sum += glm::vec2(x, y), ++count;
    b.centre = sum / float(count);
    return b;
}

}  // namespace

GRADED_TEST(Lab02, HighlightWhereNDotHIsLargest, 6) {
    expectViewsAgree(lab02Views());  // the same functions in the views (view_probes.h)
    // The shaded view with kd = 0 shows Ls alone: its brightest pixels must be where the
    // reference render's are, where n . h is largest on the sphere (观察角度与镜面反射角度接近 ⇔
    // 半程向量与法向量接近).
    constexpr float kMaxDistance = 2.5f;  // pixels
    constexpr int kLeastAboveBackground = 30;  // 8-bit levels (summed over RGB)
    const sandbox::RenderSettings settings{kViewSize, kViewSize, {"kd=0"}};
    const Image image = renderView(kLab, "shaded", Shaders::Student, settings);
    const glm::vec2 expected = brightestPixels(renderView(kLab, "shaded", Shaders::Reference, settings)).centre;
    const Brightest yours = brightestPixels(image);
    const glm::vec3 background = glm::round(sc::kClearColour * 255.0f);
    const std::string where = "In the shaded view rendered with kd = 0 (so only Ls shows), n·h is largest at " +
                              pixelName(expected, image.height) + " (where the reference render's highlight is)";
    if (yours.brightness < int(background.x + background.y + background.z) + kLeastAboveBackground) {
        ADD_FAILURE() << "Blinn-Phong 高光: the highlight must sit where n·h is largest (半程向量与法向量接近). " << where
                      << ", but your render has no highlight at all.";
        return;
    }
    const float distance = glm::length(yours.centre - expected);
    if (distance > kMaxDistance)
        ADD_FAILURE() << "Blinn-Phong 高光: the highlight must sit where n·h is largest (观察角度与镜面反射角度接近 ⇔ "
                         "半程向量与法向量接近). "
                      << where << ", but your brightest pixel is " << pixelName(yours.centre, image.height) << ", "
                      << str(distance) << " pixels away. h = (v + l)/‖v + l‖ with v and l both pointing away from the "
                      << "surface, to the viewer and to the light.";
}

// ---- every view against the reference solution ----

namespace {

void expectView(const std::string& view, const std::string& whatItShows) {
    graded::expectViewMatchesReference(kLab, view, viewSettings(view), whatItShows);
}

}  // namespace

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

}  // namespace public_lab02_specular
