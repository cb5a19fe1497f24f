// Lab 05 — 纹理映射 Texture mapping, the C++ part's hidden graded tests: barycentric and
// interpolate (labs/05_texture_mapping/barycentric.h), run as public/lab05_barycentric.h says,
// on 1500 random points and triangles, at texel and uv scale, and on thin ones. Every answer
// is compared with the lecture's weights computed here in double precision from signed areas
// (the sub-triangle opposite a corner over the whole triangle), and interpolate with
// Σ color(x_i) φ_i in double. A wrong answer is matched against the typical mistakes, which
// the message then names; so are the answers of the public tests (public/lab05_barycentric.cpp),
// as their diagnoses (grading/diagnosis.h). These tests are 16 of the C++ part's 40 points.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab05_barycentric.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab05_barycentric {

namespace {

using namespace lab05;

constexpr std::uint32_t kHiddenSeed = 20200319;  // other points than the public tests'
constexpr int kOraclePoints = 1500;
constexpr int kScalePoints = 400;
constexpr int kThinPoints = 400;
constexpr int kValueCases = 500;
// A suspect explains an answer within this relative distance: the mistakes are far from the
// lecture's weights (by 0.1 or more, mostly by 1), a correct float answer far closer.
constexpr float kSuspectTolerance = 1e-3f;

// ---------------------------------------------------------------- the oracle and the mistakes

double cross(const dvec2& u, const dvec2& v) { return u.x * v.y - u.y * v.x; }

// The doubled signed areas of the three sub-triangles (p, b, c), (p, c, a), (p, a, b), each
// opposite its corner, and of the whole triangle; exact in double for float inputs but for one
// rounding.
struct Areas {
    dvec3 sub;
    double whole;
};
Areas areasOf(const PointCase& c) {
    const dvec2 p(c.p), a(c.a), b(c.b), k(c.c);
    return {dvec3(cross(b - p, k - p), cross(k - p, a - p), cross(a - p, b - p)), cross(b - a, k - a)};
}

dvec3 lectureWeights(const PointCase& c) {
    const Areas s = areasOf(c);
    if (s.whole == 0.0) return dvec3(kNoWeights);
    return s.sub / s.whole;
}

dvec3 lectureValue(const ValuesCase& c) {
    return double(c.weights.x) * dvec3(c.fi) + double(c.weights.y) * dvec3(c.fj) + double(c.weights.z) * dvec3(c.fk);
}

// A typical wrong barycentric, from the areas (kNoWeights for a zero area unless it says otherwise).
using WrongWeights = std::function<dvec3(const Areas&)>;
graded::Suspect<PointCase> weightSuspect(const std::string& mistake, const WrongWeights& wrong) {
    return {mistake, [wrong](const PointCase& c) {
                const Areas s = areasOf(c);
                return s.whole == 0.0 ? kNoWeights : vec3(wrong(s));
            }};
}
// The mistake both ways a student may take the third weight: as computed, or as 1 − φ_i − φ_j.
void addBothThirds(std::vector<graded::Suspect<PointCase>>& suspects, const std::string& mistake,
                   const WrongWeights& wrong) {
    suspects.push_back(weightSuspect(mistake, wrong));
    suspects.push_back(weightSuspect(mistake, [wrong](const Areas& s) {
        const dvec3 w = wrong(s);
        return dvec3(w.x, w.y, 1.0 - w.x - w.y);
    }));
}

std::vector<graded::Suspect<PointCase>> weightSuspects() {
    std::vector<graded::Suspect<PointCase>> suspects;
    // Every other order of the three weights.
    const char* names[] = {"φ_i", "φ_j", "φ_k"};
    const int orders[][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& order : orders) {
        const std::string yours = std::string("(") + names[order[0]] + ", " + names[order[1]] + ", " + names[order[2]] + ")";
        suspects.push_back(weightSuspect(
            "Your weights are in the wrong order: yours are " + yours + " of the lecture's (φ_i, φ_j, φ_k). φ_i belongs "
            "to a: it is the area of the sub-triangle (p, b, c) opposite a, over the whole triangle's; φ_j that of "
            "(p, c, a) opposite b, φ_k that of (p, a, b) opposite c.",
            [order](const Areas& s) {
                const dvec3 w = s.sub / s.whole;
                return dvec3(w[order[0]], w[order[1]], w[order[2]]);
            }));
    }
    const std::string unsignedAreas =
        "Your weights come from unsigned areas (abs): a point outside the triangle then gets a positive weight where "
        "it needs a negative one, and the weights no longer reproduce p. Keep the signs of the cross products: beyond "
        "the edge bc the sub-triangle (p, b, c) turns the other way round from (a, b, c), so φ_i < 0 there.";
    addBothThirds(suspects, unsignedAreas, [](const Areas& s) { return glm::abs(s.sub) / std::abs(s.whole); });
    const std::string notDivided =
        "Your weights are not divided by the whole triangle's area: φ_i = area(p, b, c) / area(a, b, c), a share of "
        "the triangle, between 0 and 1 inside it.";
    addBothThirds(suspects, notDivided, [](const Areas& s) { return s.sub; });
    addBothThirds(suspects, notDivided, [](const Areas& s) { return s.sub / 2.0; });
    const std::string halfOrTwice =
        "Your weights are twice or half the lecture's: a sub-triangle's area and the whole triangle's must both be "
        "halves of their cross products, or both the cross products themselves.";
    addBothThirds(suspects, halfOrTwice, [](const Areas& s) { return 2.0 * s.sub / s.whole; });
    addBothThirds(suspects, halfOrTwice, [](const Areas& s) { return 0.5 * s.sub / s.whole; });
    suspects.push_back(weightSuspect(
        "Your third weight is 1 − φ_i, not 1 − φ_i − φ_j: the three weights sum to 1.", [](const Areas& s) {
            const dvec3 w = s.sub / s.whole;
            return dvec3(w.x, w.y, 1.0 - w.x);
        }));
    suspects.push_back(weightSuspect(
        "Your third weight has the wrong sign: cross(b − p, a − p) turns the other way round; φ_k = cross(a − p, b − p) "
        "/ area, or 1 − φ_i − φ_j.",
        [](const Areas& s) {
            const dvec3 w = s.sub / s.whole;
            return dvec3(w.x, w.y, -w.z);
        }));
    addBothThirds(suspects,
                  "Your weights are negated for clockwise triangles: you divided by |area| (or took the area of every "
                  "triangle as if it were counter-clockwise) but kept the signs of the sub-triangles. Divide the "
                  "signed areas by the signed area: then either winding gives the same weights.",
                  [](const Areas& s) { return s.sub / std::abs(s.whole); });
    addBothThirds(suspects,
                  "Your weights are negated: the whole triangle's area and the sub-triangles' must turn the same way, "
                  "area = cross(b − a, c − a) with φ_i = cross(b − p, c − p) / area.",
                  [](const Areas& s) { return -s.sub / s.whole; });
    suspects.push_back({"Every point gets the weights (1/3, 1/3, 1/3) of the triangle's centre (the starter's): "
                        "compute them from the sub-triangles' areas.",
                        [](const PointCase&) { return vec3(1.0f / 3.0f); }});
    return suspects;
}

std::vector<graded::Suspect<ValuesCase>> valueSuspects() {
    const std::string wrongCorners =
        "Your interpolate pairs the weights with the wrong corners: weights.x (φ_i) goes with fi, the value at a; "
        ".y with fj and .z with fk.";
    return {
        {"Your interpolate returns the first corner's value fi (the starter's): color(x) = Σ color(x_i) φ_i weighs "
         "all three corners' values.",
         [](const ValuesCase& c) { return c.fi; }},
        {"Your interpolate averages the corners' values, (fi + fj + fk) / 3, whatever the weights: multiply each by "
         "its weight.",
         [](const ValuesCase& c) { return (c.fi + c.fj + c.fk) / 3.0f; }},
        {"Your interpolate adds the corners' values without their weights: multiply each by its weight.",
         [](const ValuesCase& c) { return c.fi + c.fj + c.fk; }},
        {wrongCorners, [](const ValuesCase& c) { return c.weights.z * c.fi + c.weights.y * c.fj + c.weights.x * c.fk; }},
        {wrongCorners, [](const ValuesCase& c) { return c.weights.y * c.fi + c.weights.z * c.fj + c.weights.x * c.fk; }},
        {wrongCorners, [](const ValuesCase& c) { return c.weights.z * c.fi + c.weights.x * c.fj + c.weights.y * c.fk; }},
    };
}

std::vector<glm::vec4> asVec4(const std::vector<vec3>& got) {
    std::vector<glm::vec4> out;
    for (const vec3& g : got) out.emplace_back(g, 0.0f);
    return out;
}

// The typical mistake behind these answers, "" when none explains them.
std::string namedWeightMistake(const std::vector<PointCase>& cases, const std::vector<vec3>& got) {
    static const auto suspects = weightSuspects();
    return graded::likelyMistake(
        suspects, cases, asVec4(got), [](const PointCase& c) { return glm::vec4(vec3(lectureWeights(c)), 0.0f); },
        kSuspectTolerance, graded::MostOf::AllResults);
}
std::string namedValueMistake(const std::vector<ValuesCase>& cases, const std::vector<vec3>& got) {
    static const auto suspects = valueSuspects();
    return graded::likelyMistake(
        suspects, cases, asVec4(got), [](const ValuesCase& c) { return glm::vec4(vec3(lectureValue(c)), 0.0f); },
        kSuspectTolerance, graded::MostOf::AllResults);
}

// ---------------------------------------------------------------- comparing with the oracle

// Runs the student's barycentric on `cases` and compares every weight with the lecture's;
// `hint` follows a failure that no typical mistake explains.
void expectLectureWeights(const std::vector<PointCase>& cases, const std::string& what, const std::string& hint) {
    Answers answers;
    if (!runStudent(cases, {}, what, answers)) return;
    const std::vector<vec3>& got = answers.weights;
    EXPECT_TRUE(allKeep<PointCase>(
        "barycentric", cases, got,
        kBarycentricRule + ", φ_i the signed area of the sub-triangle (p, b, c) over that of (a, b, c)",
        [](std::size_t, const PointCase& c, const vec3& have) {
            const dvec3 want = lectureWeights(c);
            if (want == dvec3(kNoWeights)) return have == kNoWeights ? std::string() : "expected kNoWeights";
            const double off = largestDifference(want, have);
            return off <= weightTolerance(c) ? std::string()
                                              : "expected " + exact(vec3(want)) + " (off by " + grading::str(float(off)) + ")";
        },
        [&] { return namedWeightMistake(cases, got); }, hint));
}

std::vector<PointCase> pointsOf(Cases& cases, const std::vector<const Shape*>& shapes, int count) {
    std::vector<PointCase> points;
    const Where kinds[] = {Where::Inside, Where::Outside, Where::Inside, Where::Outside, Where::Corner};
    for (int i = 0; i < count; ++i)
        points.push_back(cases.point(*shapes[std::size_t(i) % shapes.size()], kinds[(i / shapes.size()) % std::size(kinds)]));
    return points;
}

// ---------------------------------------------------------------- the public tests' likely mistakes

}  // namespace

GRADED_DIAGNOSIS(Lab05, CornersGiveUnitWeights, WeightsSeen, seen) { return namedWeightMistake(seen.cases, seen.weights); }
GRADED_DIAGNOSIS(Lab05, WeightsSumToOne, WeightsSeen, seen) { return namedWeightMistake(seen.cases, seen.weights); }
GRADED_DIAGNOSIS(Lab05, WeightsReproducePoint, WeightsSeen, seen) { return namedWeightMistake(seen.cases, seen.weights); }
GRADED_DIAGNOSIS(Lab05, SignSaysInside, WeightsSeen, seen) { return namedWeightMistake(seen.cases, seen.weights); }
GRADED_DIAGNOSIS(Lab05, DegenerateHasNoWeights, WeightsSeen, seen) { return namedWeightMistake(seen.cases, seen.weights); }
GRADED_DIAGNOSIS(Lab05, BothWindingsAgree, WeightsSeen, seen) { return namedWeightMistake(seen.cases, seen.weights); }
GRADED_DIAGNOSIS(Lab05, InterpolateIsLinear, ValuesSeen, seen) { return namedValueMistake(seen.cases, seen.values); }

namespace {

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab05, BarycentricMatchesOracle, 6) {
    Cases cases(kHiddenSeed);
    std::vector<PointCase> points = pointsOf(cases, {&kTexture, &kUvSpace, &kWellShaped}, kOraclePoints);
    for (int i = 0; i < kOraclePoints / 10; ++i) points.push_back(cases.onEdge());
    expectLectureWeights(points, "random points and triangles", kBarycentricHint);
}

GRADED_TEST(Lab05, LargeAndSmallCoordinates, 4) {
    Cases cases(kHiddenSeed);
    expectLectureWeights(pointsOf(cases, {&kFewTexels, &kTexture, &kTiny, &kUvSpace}, kScalePoints),
                         "triangles at texel coordinates up to 4096 and tiny ones near the origin",
                         kBarycentricHint +
                             " At texel coordinates up to 4096 a product of two coordinates has lost the digits a "
                             "small triangle needs: take differences first (b − p, c − p, b − a, c − a), then cross "
                             "them; and only an area of exactly 0 is degenerate, however small the triangle.");
}

GRADED_TEST(Lab05, NearDegenerateTriangles, 3) {
    Cases cases(kHiddenSeed);
    expectLectureWeights(pointsOf(cases, {&kThin, &kNeedle}, kThinPoints), "thin triangles and needles",
                         kBarycentricHint +
                             " In a thin triangle the area is small next to the edges, and rounding grows with their "
                             "ratio: signed areas of differences keep float accuracy; formulas of dot products (the "
                             "Gram matrix of the edges) square the loss of digits.");
}

GRADED_TEST(Lab05, InterpolateMatchesOracle, 3) {
    Cases cases(kHiddenSeed);
    std::vector<ValuesCase> calls;
    for (int i = 0; i < kValueCases; ++i)
        calls.push_back({vec3(cases.weights()), cases.cornerValue(), cases.cornerValue(), cases.cornerValue(),
                         "random weights and corner values: colours, normals, positions"});
    Answers answers;
    if (!runStudent({}, calls, "random weights and corner values", answers)) return;
    const std::vector<vec3>& got = answers.values;
    EXPECT_TRUE(allKeep<ValuesCase>(
        "interpolate", calls, got, kInterpolateRule,
        [](std::size_t, const ValuesCase& c, const vec3& have) {
            const dvec3 want = lectureValue(c);
            return largestDifference(want, have) <= valueTolerance(c) ? std::string() : "expected " + exact(vec3(want));
        },
        [&] { return namedValueMistake(calls, got); }, kInterpolateHint));
}

}  // namespace

}  // namespace hidden_lab05_barycentric
