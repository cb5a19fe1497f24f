// Lab 05 — 纹理映射 Texture mapping, the C++ part's public graded tests: barycentric and
// interpolate (labs/05_texture_mapping/barycentric.h), run as public/lab05_barycentric.h says,
// 24 of the C++ part's 40 points. The rules that need no weight computed here: at a corner the
// weights are that corner's (1, 0, 0), (0, 1, 0), (0, 0, 1); they sum to 1 and reproduce p;
// their signs say inside, on an edge, outside (for points built on that side); either winding
// gives the same weights; a zero-area triangle gives kNoWeights and a tiny or thin one does
// not; interpolate is linear and gives a corner its own value. The weights against an oracle,
// on 1500 points and at every scale, are hidden tests, and so is naming the likely mistake
// behind a failure here (diagnosis.h).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "harness.h"
#include "public/lab05_barycentric.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab05_barycentric {

namespace {

using namespace lab05;

constexpr int kRandomPoints = 1200;
constexpr int kEdgePoints = 100;
constexpr int kCornerTriangles = 100;
constexpr int kSidedPoints = 200;
constexpr int kDegenerateTriangles = 200;
constexpr int kWindingPoints = 300;
constexpr int kLinearityChecks = 200;
// Every kind of triangle the hidden tests ask about, at every scale.
const Shape* const kShapes[] = {&kTexture, &kFewTexels, &kUvSpace, &kTiny, &kThin, &kNeedle};

// The likely mistakes behind these answers, from the hidden diagnosis ("" in a handout).
std::function<std::string()> likelyWeights(const std::vector<PointCase>& cases, const std::vector<vec3>& got) {
    return [&cases, &got] { return grading::diagnosis(WeightsSeen{cases, got}); };
}
std::function<std::string()> likelyValues(const std::vector<ValuesCase>& cases, const std::vector<vec3>& got) {
    return [&cases, &got] { return grading::diagnosis(ValuesSeen{cases, got}); };
}

// Runs the student's barycentric on `cases`; false when it could not (the test has failed).
bool weightsOf(const std::vector<PointCase>& cases, const std::string& what, std::vector<vec3>& weights) {
    Answers answers;
    if (!runStudent(cases, {}, what, answers)) return false;
    weights = answers.weights;
    return true;
}

// Runs the student's barycentric on `cases` and judges each answer by `rule`; false when it
// could not run (the test has failed and ends).
bool expectWeights(const std::vector<PointCase>& cases, const std::string& what, const std::string& statement,
                   const Rule<PointCase>& rule) {
    std::vector<vec3> got;
    if (!weightsOf(cases, what, got)) return false;
    EXPECT_TRUE(allKeep("barycentric", cases, got, statement, rule, likelyWeights(cases, got), kBarycentricHint));
    return true;
}

// Random points inside, outside and at the corners of every kind of triangle, and on edges.
std::vector<PointCase> randomPoints(Cases& cases) {
    std::vector<PointCase> points;
    const Where kinds[] = {Where::Inside, Where::Outside, Where::Corner};
    for (int i = 0; i < kRandomPoints; ++i)
        points.push_back(cases.point(*kShapes[i % std::size(kShapes)], kinds[(i / std::size(kShapes)) % std::size(kinds)]));
    for (int i = 0; i < kEdgePoints; ++i) points.push_back(cases.onEdge());
    return points;
}

std::string offBy(double difference) { return "off by " + grading::str(float(difference)); }

}  // namespace

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab05, CornersGiveUnitWeights, 3) {
    Cases cases;
    std::vector<PointCase> corners;
    for (int t = 0; t < kCornerTriangles; ++t) {
        PointCase c = cases.point(*kShapes[t % std::size(kShapes)], Where::Corner);
        const vec2 at[] = {c.a, c.b, c.c};
        for (int n = 0; n < 3; ++n) {
            c.p = at[n];
            c.built = dvec3(0.0);
            c.built[n] = 1.0;
            corners.push_back(c);
        }
    }
    expectWeights(corners, "the corners of " + std::to_string(kCornerTriangles) + " triangles",
                  "At its corners a triangle's weights are (1, 0, 0) at a, (0, 1, 0) at b, (0, 0, 1) at c",
                  [](std::size_t, const PointCase& c, const vec3& got) {
                      const double off = largestDifference(c.built, got);
                      return off <= weightTolerance(c) ? "" : "expected " + exact(vec3(c.built)) + ", " + offBy(off);
                  });
}

GRADED_TEST(Lab05, WeightsSumToOne, 3) {
    Cases cases;
    expectWeights(randomPoints(cases), "random points and triangles",
                  kBarycentricRule + ": the weights sum to 1, inside the triangle and outside",
                  [](std::size_t, const PointCase& c, const vec3& got) {
                      const double sum = double(got.x) + double(got.y) + double(got.z);
                      return std::abs(sum - 1.0) <= 3.0 * weightTolerance(c) ? "" : "which sum to " + grading::str(float(sum));
                  });
}

GRADED_TEST(Lab05, WeightsReproducePoint, 5) {
    Cases cases;
    expectWeights(randomPoints(cases), "random points and triangles",
                  kBarycentricRule + ": the weights reproduce p from the corners",
                  [](std::size_t, const PointCase& c, const vec3& got) {
                      // Σ φ_n (corner_n − p): the point they give less p, whatever their sum.
                      const dvec2 p(c.p);
                      const dvec2 residual = double(got.x) * (dvec2(c.a) - p) + double(got.y) * (dvec2(c.b) - p) +
                                             double(got.z) * (dvec2(c.c) - p);
                      const double sum = double(got.x) + double(got.y) + double(got.z);
                      const double off = glm::length(residual), reach = reachOf(c);
                      if (off <= 3.0 * weightTolerance(c) * reach) return std::string();
                      const dvec2 given = p * sum + residual;
                      return "which give φ_i a + φ_j b + φ_k c = " + exact(vec2(given)) + ", " + offBy(off) +
                             " from p (its farthest corner is " + grading::str(float(reach)) + " away)";
                  });
}

GRADED_TEST(Lab05, SignSaysInside, 4) {
    // Points built kSideMargin inside or outside a well-shaped triangle: each weight's sign is
    // certain. Points exactly on an edge: the opposite corner's weight is 0.
    Cases cases;
    std::vector<PointCase> points;
    for (int i = 0; i < kSidedPoints; ++i) points.push_back(cases.sided(Where::Inside));
    for (int i = 0; i < kSidedPoints; ++i) points.push_back(cases.sided(Where::Outside));
    for (int i = 0; i < kEdgePoints; ++i) points.push_back(cases.onEdge());
    expectWeights(points, "points inside, outside and on the edges of triangles",
                  "The signs of the weights say where p is: inside the triangle all three are > 0; on an edge the "
                  "weight of the corner opposite it is 0; beyond an edge the weight of the corner opposite it is < 0 "
                  "(so the areas are signed)",
                  [](std::size_t, const PointCase& c, const vec3& got) -> std::string {
                      const char* corners[] = {"φ_i (of a)", "φ_j (of b)", "φ_k (of c)"};
                      for (int n = 0; n < 3; ++n) {
                          const double want = c.built[n], have = got[n];
                          if (c.where == Where::OnEdge) {
                              if (want == 0.0 && std::abs(have) > weightTolerance(c))
                                  return std::string(corners[n]) + " should be 0 (p is on the edge opposite that corner)";
                              if (want > 0.0 && have < -weightTolerance(c))
                                  return std::string(corners[n]) + " should be >= 0 (p is on an edge of the triangle)";
                          } else if (std::abs(want) >= kSideMargin && (want > 0.0) != (have > 0.0)) {
                              return std::string(corners[n]) + " should be " + (want > 0.0 ? "> 0" : "< 0") +
                                     " (p is " + (want > 0.0 ? "on that corner's side of" : "beyond") +
                                     " the edge opposite that corner)";
                          }
                      }
                      return "";
                  });
}

GRADED_TEST(Lab05, DegenerateHasNoWeights, 4) {
    Cases cases;
    std::vector<PointCase> zero;
    for (int i = 0; i < kDegenerateTriangles; ++i) zero.push_back(cases.degenerate());
    const bool ran = expectWeights(zero, "triangles of zero area",
                  "A triangle whose doubled area cross(b − a, c − a) is exactly 0 has no weights: barycentric returns "
                  "kNoWeights (−1, −1, −1), never NaN",
                  [](std::size_t, const PointCase&, const vec3& got) {
                      return got == kNoWeights ? "" : "expected kNoWeights (−1, −1, −1)";
                  });
    if (!ran) return;
    std::vector<PointCase> small;
    const Shape* const smallOrThin[] = {&kTiny, &kUvSpace, &kThin, &kNeedle};
    for (int i = 0; i < kDegenerateTriangles; ++i)
        small.push_back(cases.point(*smallOrThin[i % std::size(smallOrThin)], i % 2 ? Where::Inside : Where::Outside));
    expectWeights(small, "tiny and thin triangles",
                  "Only an area of exactly 0 is degenerate: a triangle of non-zero area, however small or thin, has "
                  "weights, finite and not kNoWeights",
                  [](std::size_t, const PointCase&, const vec3& got) {
                      return got != kNoWeights ? "" : "which is kNoWeights";
                  });
}

GRADED_TEST(Lab05, BothWindingsAgree, 2) {
    // The same point and triangle three ways: (a, b, c), the other winding (a, c, b), and the
    // corners turned (b, c, a). The weights follow the corners.
    Cases cases;
    std::vector<PointCase> points;
    const Where kinds[] = {Where::Inside, Where::Outside, Where::Corner};
    for (int i = 0; i < kWindingPoints; ++i) {
        PointCase c = cases.point(*kShapes[i % std::size(kShapes)], kinds[i % std::size(kinds)]);
        PointCase other = c, turned = c;
        other.b = c.c, other.c = c.b;
        turned.a = c.b, turned.b = c.c, turned.c = c.a;
        points.insert(points.end(), {c, other, turned});
    }
    std::vector<vec3> got;
    if (!weightsOf(points, "points in triangles of either winding", got)) return;
    std::vector<PointCase> compared;
    std::vector<vec3> answers;
    for (std::size_t i = 0; i < points.size(); i += 3) {
        compared.insert(compared.end(), {points[i + 1], points[i + 2]});
        answers.insert(answers.end(), {got[i + 1], got[i + 2]});
    }
    EXPECT_TRUE(allKeep<PointCase>(
        "barycentric", compared, answers,
        "Either winding gives the same weights: each weight belongs to its corner, so barycentric(p, a, c, b) is "
        "barycentric(p, a, b, c) with φ_j and φ_k swapped, and barycentric(p, b, c, a) has them turned",
        [&](std::size_t i, const PointCase& c, const vec3& have) {
            const vec3 first = got[(i / 2) * 3];
            const vec3 want = i % 2 == 0 ? vec3(first.x, first.z, first.y) : vec3(first.y, first.z, first.x);
            const double off = largestDifference(dvec3(want), have);
            return off <= 2.0 * weightTolerance(c)
                       ? std::string()
                       : "but for the same point in (a, b, c) = (" + exact(points[(i / 2) * 3].a) + ", " +
                             exact(points[(i / 2) * 3].b) + ", " + exact(points[(i / 2) * 3].c) + ") yours are " +
                             exact(first) + ", so here " + exact(want) + " (" + offBy(off) + ")";
        },
        likelyWeights(points, got), kBarycentricHint));
}

GRADED_TEST(Lab05, InterpolateIsLinear, 3) {
    // color(x) = Σ color(x_i) φ_i is linear in the weights and in the corner values, and gives
    // a corner its own value. Per check: interpolate at w, at w', at a combination of them,
    // and with the values summed.
    Cases cases;
    graded::Random& random = cases.random();
    std::vector<ValuesCase> calls;
    struct Check {
        float alpha, beta;
        std::size_t first;  // calls[first...first + 5]: w, w', αw + βw', (w, f), (w, g), (w, f + g)
    };
    std::vector<Check> checks;
    constexpr float kCoefficient = 2.0f;
    for (int i = 0; i < kLinearityChecks; ++i) {
        const vec3 w(cases.weights()), w2(cases.weights());
        const vec3 f[] = {cases.cornerValue(), cases.cornerValue(), cases.cornerValue()};
        const vec3 g[] = {cases.cornerValue(), cases.cornerValue(), cases.cornerValue()};
        const float alpha = random.uniform(-kCoefficient, kCoefficient), beta = random.uniform(-kCoefficient, kCoefficient);
        checks.push_back({alpha, beta, calls.size()});
        calls.push_back({w, f[0], f[1], f[2], "w"});
        calls.push_back({w2, f[0], f[1], f[2], "w'"});
        calls.push_back({alpha * w + beta * w2, f[0], f[1], f[2], "a combination αw + βw' of the weights"});
        calls.push_back({w, g[0], g[1], g[2], "other values g"});
        calls.push_back({w, f[0] + g[0], f[1] + g[1], f[2] + g[2], "the values f + g"});
        const vec3 corner(float(i % 3 == 0), float(i % 3 == 1), float(i % 3 == 2));
        calls.push_back({corner, f[0], f[1], f[2], "the weights of a corner"});
    }
    Answers answers;
    if (!runStudent({}, calls, "weights and corner values", answers)) return;
    const std::vector<vec3>& got = answers.values;
    EXPECT_TRUE(allKeep<ValuesCase>(
        "interpolate", calls, got,
        kInterpolateRule + ": it is linear in the weights and in the values, and at a corner it is that corner's value",
        [&](std::size_t i, const ValuesCase& c, const vec3& have) -> std::string {
            const std::size_t k = i % 6;
            const Check& check = checks[i / 6];
            const ValuesCase* call = &calls[check.first];
            const vec3* result = &got[check.first];
            if (k == 2) {  // αw + βw' gives α I(w) + β I(w')
                const dvec3 want = double(check.alpha) * dvec3(result[0]) + double(check.beta) * dvec3(result[1]);
                const double tolerance = std::abs(check.alpha) * valueTolerance(call[0]) +
                                         std::abs(check.beta) * valueTolerance(call[1]) + valueTolerance(c);
                if (largestDifference(want, have) > tolerance)
                    return "but α interpolate(w) + β interpolate(w') = " + exact(vec3(want)) + " with α = " +
                           exact(check.alpha) + ", β = " + exact(check.beta) + ", w = " + exact(call[0].weights) + " (yours " + exact(result[0]) +
                           "), w' = " + exact(call[1].weights) + " (yours " + exact(result[1]) + ")";
            } else if (k == 4) {  // f + g gives I(f) + I(g)
                const dvec3 want = dvec3(result[0]) + dvec3(result[3]);
                if (largestDifference(want, have) > valueTolerance(call[0]) + valueTolerance(call[3]) + valueTolerance(c))
                    return "but with the values f yours is " + exact(result[0]) + " and with g " + exact(result[3]) +
                           ", whose sum is " + exact(vec3(want));
            } else if (k == 5) {  // a corner's weights give its value
                const vec3 want = c.weights.x == 1.0f ? c.fi : c.weights.y == 1.0f ? c.fj : c.fk;
                if (largestDifference(dvec3(want), have) > valueTolerance(c))
                    return "expected that corner's value " + exact(want);
            }
            return "";
        },
        likelyValues(calls, got), kInterpolateHint));
}

}  // namespace public_lab05_barycentric
