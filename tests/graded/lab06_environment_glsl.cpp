// Lab 06 — 环境光贴图 Environment mapping, the GLSL part's hidden graded tests (23 of its 60
// points): cubeFace and cubeFaceUv against a C++ oracle of the face rule (Mesa's ties: Z, Y, X)
// and GL's table, reflectDirection, latLongUv and mirrorBallUv against their formulas
// (lab06_glsl_oracle.h). This file also names the likely mistake behind a failure of the public
// tests (public/lab06_environment_mapping.cpp, 37 points; their diagnoses, grading/diagnosis.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "06_environment_mapping/scene.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "lab06_glsl_oracle.h"
#include "likely_mistake.h"
#include "public/lab06_inputs.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab06_environment_glsl {

namespace {

using namespace grading;
using namespace lab06;
using graded::expectOk;
namespace oracle = lab06_oracle;

const std::string kFile = em::kEnvironmentFile;

// ---------------------------------------------------------------- the cube map's likely mistakes

// A way to pick the face and its (s, t): the right one, or a typical wrong one.
struct CubeRule {
    std::function<int(const glm::vec3&)> face;
    std::function<glm::vec2(const glm::vec3&, int)> st;
};
const CubeRule kGlRule{[](const glm::vec3& d) { return oracle::cubeFace(d); }, oracle::cubeFaceUv};
const glm::ivec3 kXFirst{0, 1, 2};

// True when two or three components share the largest size: an edge or a corner of the cube.
bool onEdge(const glm::vec3& d) {
    const glm::vec3 a = glm::abs(d);
    const float most = std::max({a.x, a.y, a.z});
    return int(a.x == most) + int(a.y == most) + int(a.z == most) > 1;
}

const std::string kTiesXFirst =
    "on an edge or a corner (two components of equal size) the tie goes to X before Y before Z, or the "
    "comparisons are strict (x > |y|): GL (Mesa) takes Z when |z| >= |x| and |z| >= |y|, else Y when |y| >= |x|, "
    "else X.";
const std::string kTiesUnhandled =
    "edges and corners (two components of equal size) fall through your face rule: with strict > no face wins a "
    "tie. Use >= as GL does: Z when |z| >= |x| and |z| >= |y|, else Y when |y| >= |x|, else X.";
const std::string kTNotNegated =
    "tc's sign: GL's table has tc = -y on the four side faces (+X, -X, +Z, -Z) and +z / -z on +Y / -Y; the face "
    "images' rows run top to bottom, so t grows DOWN the side faces.";
const std::string kSignedMa =
    "divided by ma instead of |ma|: on a negative face (-X, -Y, -Z) ma < 0 and s and t come out mirrored.";
const std::string kStSwapped = "s and t swapped: s = (sc / |ma| + 1) / 2 comes from sc, the table's first column.";
const std::string kSignedLargest =
    "the face of the largest component, not of the largest |component|: (-5, 1, 0) is on -X, not +Y.";

const std::vector<std::pair<std::string, CubeRule>> kCubeSuspects = {
    {"cubeFace and cubeFaceUv return the starter's +Z and (0.5, 0.5): the TODOs.",
     {[](const glm::vec3&) { return 4; }, [](const glm::vec3&, int) { return glm::vec2(0.5f); }}},
    {kTiesXFirst, {[](const glm::vec3& d) { return oracle::cubeFace(d, kXFirst); }, oracle::cubeFaceUv}},
    {kTNotNegated,
     {kGlRule.face,
      [](const glm::vec3& d, int face) {
          const glm::vec2 st = oracle::cubeFaceUv(d, face);
          return glm::vec2(st.x, 1.0f - st.y);
      }}},
    {kSignedMa,
     {kGlRule.face,
      [](const glm::vec3& d, int face) {
          const glm::vec3 c = oracle::scTcMa(d, face);
          return (glm::vec2(c) / c.z + 1.0f) / 2.0f;
      }}},
    {kStSwapped,
     {kGlRule.face,
      [](const glm::vec3& d, int face) {
          const glm::vec2 st = oracle::cubeFaceUv(d, face);
          return glm::vec2(st.y, st.x);
      }}},
    {kSignedLargest,
     {[](const glm::vec3& d) {
          const int axis = d.z >= d.x && d.z >= d.y ? 2 : d.y >= d.x ? 1 : 0;
          return 2 * axis + (d[axis] >= 0.0f ? 0 : 1);
      },
      oracle::cubeFaceUv}},
};

// The texel of the id faces a rule reads at d.
Texel texelBy(const CubeRule& rule, const glm::vec3& d) {
    const int face = rule.face(d);
    const glm::ivec2 t = oracle::nearestTexel(rule.st(d, face), kIdFaceSize);
    return {face, t.x, t.y};
}

// Of the suspects that explain at least graded::kExplainedShare of the directions where the
// student's texel is not GL's, the one that explains the most; ties unhandled when every wrong
// direction is on an edge; "" otherwise.
std::string likelyCubeMistake(const CubeLookupSeen& seen) {
    std::vector<size_t> wrong;
    for (size_t i = 0; i < seen.cases.size(); ++i)
        if (!(seen.yours[i] == seen.gl[i])) wrong.push_back(i);
    if (wrong.empty()) return "";
    std::string likely;
    size_t best = 0;
    for (const auto& [mistake, rule] : kCubeSuspects) {
        size_t explained = 0;
        for (const size_t i : wrong) explained += texelBy(rule, directionOf(seen.cases[i])) == seen.yours[i];
        if (explained > best && explained >= graded::kExplainedShare * float(wrong.size())) best = explained, likely = mistake;
    }
    if (!likely.empty()) return likely;
    const bool onlyEdges =
        std::all_of(wrong.begin(), wrong.end(), [&](size_t i) { return onEdge(directionOf(seen.cases[i])); });
    return onlyEdges ? kTiesUnhandled : "";
}

// ---------------------------------------------------------------- the uv functions' likely mistakes

// Close in u around the circle (0 and 1 the same meridian; u anything at a pole) and in v.
// llvmpipe's asin is off by up to ~4e-4 radians near +-1 (1e-4 of v); the mistakes are far off.
constexpr float kUvTolerance = 1e-3f;
bool uvClose(const glm::vec3& d, glm::vec2 want, const glm::vec4& got, bool wrapU) {
    if (!finite(got)) return false;
    float du = std::abs(got.x - want.x);
    if (wrapU) du = std::min(du, std::abs(1.0f - du));
    const bool pole = wrapU && d.x == 0.0f && d.z == 0.0f;
    return (pole || du <= kUvTolerance) && std::abs(got.y - want.y) <= kUvTolerance;
}
using UvFormula = std::function<glm::vec2(const glm::vec3&)>;
struct UvSuspect {
    std::string mistake;
    UvFormula uv;
};
std::string likelyUvMistake(const std::vector<UvSuspect>& suspects, const UvFormula& right, const GlslSeen& seen, bool wrapU) {
    std::vector<size_t> wrong;
    for (size_t i = 0; i < seen.cases.size(); ++i) {
        const glm::vec3 d = directionOf(seen.cases[i]);
        if (!uvClose(d, right(d), seen.got[i], wrapU)) wrong.push_back(i);
    }
    std::string likely;
    size_t best = 0;
    for (const UvSuspect& s : suspects) {
        size_t explained = 0;
        for (const size_t i : wrong) {
            const glm::vec3 d = directionOf(seen.cases[i]);
            const glm::vec2 want = s.uv(d);
            // A suspect's NaN is followed by a NaN.
            explained += std::isfinite(want.x + want.y) ? uvClose(d, want, seen.got[i], wrapU) : !finite(seen.got[i]);
        }
        if (!wrong.empty() && explained > best && explained >= graded::kExplainedShare * float(wrong.size()))
            best = explained, likely = s.mistake;
    }
    return likely;
}
// The student's uv at every case against `right`, naming the likely mistake.
void expectUvMatches(const std::string& function, const std::vector<GpuCase>& cases, const std::vector<glm::vec4>& got,
                     const UvFormula& right, const std::vector<UvSuspect>& suspects, bool wrapU, const std::string& hint) {
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::vec3 d = directionOf(cases[i]);
        if (!uvClose(d, right(d), got[i], wrapU) && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    const glm::vec3 d = directionOf(cases[shown]);
    const std::string likely = likelyUvMistake(suspects, right, GlslSeen{cases, got}, wrapU);
    ADD_FAILURE() << function << " is wrong for " << wrong << " of " << cases.size() << " directions. For example d = "
                  << str(d) << ": expected (" << str(right(d).x) << ", " << str(right(d).y) << "), yours ("
                  << str(got[shown].x) << ", " << str(got[shown].y) << ")."
                  << (likely.empty() ? "" : "\nLikely mistake: " + likely) << "\n" << hint;
}

const float kTwoPi = glm::two_pi<float>(), kPi = glm::pi<float>();
const std::vector<UvSuspect> kLatLongSuspects = {
    {"latLongUv returns the starter's (0.5, 0.5): the TODO.", [](const glm::vec3&) { return glm::vec2(0.5f); }},
    {"u and v swapped: u (around, from atan) is the first coordinate, v (up, from asin) the second.",
     [](const glm::vec3& d) {
         const glm::vec2 uv = oracle::latLongUv(d);
         return glm::vec2(uv.y, uv.x);
     }},
    {"atan's arguments in the wrong order: GLSL's atan(y, x) is atan2, and u = atan(d.x, -d.z) / (2 pi) + 0.5 puts "
     "-Z (straight ahead) at u = 0.5 and +X at 0.75.",
     [](const glm::vec3& d) {
         const glm::vec3 u = glm::normalize(d);
         return glm::vec2(std::atan2(-u.z, u.x) / kTwoPi + 0.5f, oracle::latLongUv(d).y);
     }},
    {"atan(d.x, d.z): the sign of z is the convention's, u = atan(d.x, -d.z) / (2 pi) + 0.5 (0.5 is -Z, straight "
     "ahead).",
     [](const glm::vec3& d) {
         const glm::vec3 u = glm::normalize(d);
         return glm::vec2(std::atan2(u.x, u.z) / kTwoPi + 0.5f, oracle::latLongUv(d).y);
     }},
    {"d not normalised: asin(d.y) needs the unit vector's y (a direction here may have any length).",
     [](const glm::vec3& d) {
         return glm::vec2(oracle::latLongUv(d).x, std::asin(d.y) / kPi + 0.5f);  // NaN where |d.y| > 1
     }},
    {"v = acos(d.y) / pi: that is 0 straight UP; the convention's v is 0 straight down, v = asin(d.y) / pi + 0.5.",
     [](const glm::vec3& d) { return glm::vec2(oracle::latLongUv(d).x, std::acos(glm::normalize(d).y) / kPi); }},
};
const std::vector<UvSuspect> kMirrorBallSuspects = {
    {"mirrorBallUv returns the starter's (0.5, 0.5): the TODO.", [](const glm::vec3&) { return glm::vec2(0.5f); }},
    {"m without the +1: m = 2 sqrt(r.x^2 + r.y^2 + (r.z + 1)^2), the length of 2 (r + z), z = +Z, since the ball's "
     "normal is half-way between r and z (without it m = 2 for every unit r).",
     [](const glm::vec3& r) { return oracle::mirrorBallUv(r, false); }},
    {"r not normalised: the formula is for a unit r (a direction here may have any length).",
     [](const glm::vec3& r) {
         const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
         return glm::vec2(r.x / m + 0.5f, r.y / m + 0.5f);
     }},
    {"(s, t) = (r.x, r.y) / 2 + 0.5: that is where r itself, not the normal half-way between r and +Z, meets the "
     "ball's picture.",
     [](const glm::vec3& r) { return glm::vec2(glm::normalize(r)) * 0.5f + 0.5f; }},
};

// ---------------------------------------------------------------- reflectDirection's likely mistakes

const std::string kReflectVN =
    "reflect(v, n): GLSL's reflect(I, n) = I - 2 (n . I) n wants the INCIDENT vector I = -v, from the camera; with v "
    "it gives -r, the direction behind the surface. reflect(-v, n), or 2 (n . v) n - v by hand.";
const std::vector<graded::Suspect<GpuCase>> kReflectSuspects = {
    {"reflectDirection returns the starter's n: the TODO.", [](const GpuCase& c) { return normalOf(c); }},
    {kReflectVN, [](const GpuCase& c) { return -oracle::reflectDirection(normalOf(c), viewOf(c)); }},
    {"the 2 missing: (n . v) n - v is v's part across n, and adding it once only lays r in the surface; r = 2 (n . v) n - v.",
     [](const GpuCase& c) { return glm::dot(normalOf(c), viewOf(c)) * normalOf(c) - viewOf(c); }},
    {"+ v instead of - v: r = 2 (n . v) n - v.",
     [](const GpuCase& c) { return 2.0f * glm::dot(normalOf(c), viewOf(c)) * normalOf(c) + viewOf(c); }},
    {"n and v swapped: the mirror is the surface, so r = 2 (n . v) n - v mirrors v about n (reflect(-v, n)), not n "
     "about v.",
     [](const GpuCase& c) { return oracle::reflectDirection(viewOf(c), normalOf(c)); }},
};
// r . n against n . v: the mirror keeps the angle to the normal, r . n = n . v.
const grading::FunctionCheck kReflectCheck = grading::withPlot(
    {"reflectDirection", [](const GpuCase& c) { return glm::vec4(oracle::reflectDirection(normalOf(c), viewOf(c)), 0.0f); },
     [](const GpuCase& c) { return "n = " + str(normalOf(c)) + ", v = " + str(viewOf(c)); },
     "The mirror direction: r = 2 (n . v) n - v, with v the unit vector from the surface TOWARDS the camera."},
    {"n·v", "r·n", "r yours; n·v when right: the mirror keeps the angle to the normal",
     grading::sameInEveryChannel([](const GpuCase& c) { return glm::dot(normalOf(c), viewOf(c)); }),
     [](const GpuCase& c, const glm::vec4& result, int) { return glm::dot(glm::vec3(result), normalOf(c)); },
     {grading::kWholeResult}});

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab06, CubeLookupIsGlCubeMap, CubeLookupSeen, seen) { return likelyCubeMistake(seen); }
GRADED_DIAGNOSIS(Lab06, ReflectDirectionIsAMirror, GlslSeen, seen) {
    return graded::likelyMistake(kReflectSuspects, seen.cases, seen.got, kReflectCheck.expected,
                                 kReflectCheck.relativeTolerance, graded::MostOf::WrongResults);
}
GRADED_DIAGNOSIS(Lab06, LatLongUvGoesBack, GlslSeen, seen) {
    return likelyUvMistake(kLatLongSuspects, oracle::latLongUv, seen, true);
}
GRADED_DIAGNOSIS(Lab06, MirrorBallUvGoesBack, GlslSeen, seen) {
    return likelyUvMistake(kMirrorBallSuspects, [](const glm::vec3& r) { return oracle::mirrorBallUv(r); }, seen, false);
}

// ---------------------------------------------------------------- the formulas

GRADED_TEST(Lab06, CubeFaceMatchesRule, 5) {
    const std::vector<GpuCase> cases = makeDirections();
    const auto got = graded::runStudent({kFile}, "result = vec4(float(cubeFace(in0.xyz)), 0.0, 0.0, 0.0);", cases);
    int wrong = 0, wrongOnEdges = 0, explainedByXFirst = 0;
    size_t shown = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::vec3 d = directionOf(cases[i]);
        if (finite(got[i]) && got[i].x == float(oracle::cubeFace(d))) continue;
        if (wrong++ == 0) shown = i;
        wrongOnEdges += onEdge(d);
        explainedByXFirst += got[i].x == float(oracle::cubeFace(d, kXFirst));
    }
    if (wrong == 0) return;
    const glm::vec3 d = directionOf(cases[shown]);
    const int face = oracle::cubeFace(d), yours = int(got[shown].x);
    std::string likely;
    if (explainedByXFirst >= graded::kExplainedShare * float(wrong)) likely = kTiesXFirst;
    else if (wrongOnEdges == wrong) likely = kTiesUnhandled;
    ADD_FAILURE() << "cubeFace is wrong for " << wrong << " of " << cases.size() << " directions (" << wrongOnEdges
                  << " of them on an edge or corner). For example d = " << str(d) << ": expected " << face << " ("
                  << kFaceNames[size_t(face)] << "), yours " << str(got[shown].x)
                  << (yours >= 0 && yours < kFaces && float(yours) == got[shown].x
                          ? std::string(" (") + kFaceNames[size_t(yours)] + ")"
                          : std::string())
                  << "." << (likely.empty() ? "" : "\nLikely mistake: " + likely)
                  << "\nThe face of the largest |component| (0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z), + when it is >= 0; "
                     "ties: Z before Y before X.";
}

GRADED_TEST(Lab06, CubeFaceUvMatchesTable, 5) {
    // On the face each direction belongs to (the oracle's): GL's (s, t).
    const std::vector<GpuCase> base = makeDirections();
    std::vector<GpuCase> cases;
    for (const GpuCase& c : base) cases.push_back({{c.in[0], glm::vec4(float(oracle::cubeFace(directionOf(c))))}});
    const auto got = graded::runStudent({kFile}, "result = vec4(cubeFaceUv(in0.xyz, int(in1.x)), 0.0, 0.0);", cases);
    const auto faceOf = [](const GpuCase& c) { return int(c.in[1].x); };
    grading::FunctionCheck check{
        "cubeFaceUv",
        [&](const GpuCase& c) { return glm::vec4(oracle::cubeFaceUv(directionOf(c), faceOf(c)), 0.0f, 0.0f); },
        [&](const GpuCase& c) {
            return "d = " + str(directionOf(c)) + " on face " + std::to_string(faceOf(c)) + " (" +
                   kFaceNames[size_t(faceOf(c))] + ")";
        },
        "GL's table (sc, tc, ma): +X (-z, -y, x), -X (+z, -y, x), +Y (+x, +z, y), -Y (+x, -z, y), +Z (+x, -y, z), -Z "
        "(-x, -y, z); s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2."};
    std::vector<graded::Suspect<GpuCase>> suspects;
    for (const auto& [mistake, rule] : kCubeSuspects)
        suspects.push_back({mistake, [rule = rule, faceOf](const GpuCase& c) {
                                return glm::vec3(rule.st(directionOf(c), faceOf(c)), 0.0f);
                            }});
    expectOk(graded::matchesOracleOrSuspect(check, suspects, cases, got, graded::MostOf::WrongResults));
}

GRADED_TEST(Lab06, ReflectDirectionMatchesFormula, 4) {
    const std::vector<GpuCase> cases = makeReflectCases();
    const auto got = graded::runStudent({kFile}, "result = vec4(reflectDirection(in0.xyz, in1.xyz), 0.0);", cases);
    expectOk(graded::matchesOracleOrSuspect(kReflectCheck, kReflectSuspects, cases, got, graded::MostOf::WrongResults));
}

// environment.glsl states the range of latLongUv's uv: u = atan(d.x, -d.z) / (2 pi) + 0.5 and
// v = asin(d.y) / pi + 0.5 both lie in [0, 1]. u + 1 samples the same texel under GL_REPEAT,
// so the formula test (u modulo 1) cannot tell it; the range can. A float's rounding of the
// formula may pass an end by this much.
constexpr float kUvRangeSlack = 1e-6f;
// Directions on either side of the seam (+Z, u = 0 and 1), a hair off it, in world space.
constexpr float kSeamOffsets[] = {1e-6f, 1e-3f, 0.1f};

void expectUvInRange(const std::string& function, const std::vector<GpuCase>& cases, const std::vector<glm::vec4>& got) {
    int outside = 0;
    size_t shown = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const bool inside = finite(got[i]) && got[i].x >= -kUvRangeSlack && got[i].x <= 1.0f + kUvRangeSlack &&
                            got[i].y >= -kUvRangeSlack && got[i].y <= 1.0f + kUvRangeSlack;
        if (!inside && outside++ == 0) shown = i;
    }
    if (outside == 0) return;
    ADD_FAILURE() << function << " returns a uv outside [0, 1] x [0, 1] for " << outside << " of " << cases.size()
                  << " directions. For example d = " << str(directionOf(cases[shown])) << ": yours ("
                  << str(got[shown].x) << ", " << str(got[shown].y) << ").\n球面环境贴图: u = atan(d.x, -d.z) / (2 pi) "
                  << "+ 0.5 runs from 0 to 1 once around (0 and 1 are +Z), v = asin(d.y) / pi + 0.5 from 0 straight "
                     "down to 1 straight up (environment.glsl). A u a whole turn off (u + 1, u - 1) samples the same "
                     "texel only under GL_REPEAT; it is not the map's coordinate.";
}

GRADED_TEST(Lab06, LatLongUvMatchesFormula, 5) {
    std::vector<GpuCase> cases = makeDirections();  // random, the axes (the poles +-Y), the cube's edges
    for (const float x : kSeamOffsets)
        for (const float y : {0.0f, 0.5f, -0.5f})
            for (const float side : {1.0f, -1.0f}) cases.push_back({{glm::vec4(side * x, y, 1.0f, 0.0f)}});
    const auto got = graded::runStudent({kFile}, "result = vec4(latLongUv(in0.xyz), 0.0, 0.0);", cases);
    expectUvMatches("latLongUv", cases, got, oracle::latLongUv, kLatLongSuspects, true,
                    "With d normalised: u = atan(d.x, -d.z) / (2 pi) + 0.5, v = asin(d.y) / pi + 0.5 (u = 0 and u = 1 "
                    "are the same meridian, +Z).");
    expectUvInRange("latLongUv", cases, got);
}

GRADED_TEST(Lab06, MirrorBallUvMatchesFormula, 4) {
    // Away from straight ahead (-Z, the rim), where going back is ill-conditioned and any rim point is right.
    constexpr float kAwayFromRim = -0.99f;  // of the unit direction's z
    std::vector<GpuCase> cases;
    for (const GpuCase& c : makeDirections())
        if (glm::normalize(directionOf(c)).z > kAwayFromRim) cases.push_back(c);
    const auto got = graded::runStudent({kFile}, "result = vec4(mirrorBallUv(in0.xyz), 0.0, 0.0);", cases);
    expectUvMatches("mirrorBallUv", cases, got, [](const glm::vec3& r) { return oracle::mirrorBallUv(r); },
                    kMirrorBallSuspects, false,
                    "With r normalised: m = 2 sqrt(r.x^2 + r.y^2 + (r.z + 1)^2), (s, t) = (r.x / m + 0.5, r.y / m + 0.5).");
}

}  // namespace hidden_lab06_environment_glsl
