#pragma once
// Lab 05's C++ part, barycentric and interpolate (labs/05_texture_mapping/barycentric.h), as
// its public and hidden graded tests both run it: the student's file is built with our probe
// (probes/barycentric_probe.cpp) into a program of its own and run in a child process once per
// set of cases (grading/student_cpp.h), so a compile error, a crash or a hang costs points, not
// the grader. Here: running the student's functions, and saying in the lecture's words which
// rule a case breaks. Nothing here computes a weight or an interpolated value: what a case must
// give comes from how it was built (lab05_cases.h), from the student's own answers to other
// cases, or from the oracle of the hidden tests.
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "05_texture_mapping/barycentric.h"  // kNoWeights: the contract's own
#include "harness.h"
#include "public/lab05_cases.h"
#include "public/probe_answers.h"
#include "student_cpp.h"

namespace lab05 {

inline const grading::StudentProgram kProgram{5, "05_texture_mapping", "barycentric.cpp",
                                              "tests/graded/probes/barycentric_probe.cpp"};
inline const bool kBuiltBeforeTests = grading::buildBeforeTests(kProgram);

inline const std::string kBarycentricRule =
    "重心坐标 barycentric coordinates (φ_i, φ_j, φ_k) of p in the triangle (a, b, c): p = φ_i a + φ_j b + φ_k c "
    "and φ_i + φ_j + φ_k = 1";
inline const std::string kBarycentricHint =
    "Check, with the 2D cross product cross(u, v) = u.x v.y − u.y v.x: area = cross(b − a, c − a) (twice the "
    "signed area), φ_i = cross(b − p, c − p) / area (the sub-triangle opposite a), φ_j = cross(c − p, a − p) / area "
    "(opposite b), φ_k = 1 − φ_i − φ_j; kNoWeights when area is exactly 0.";
inline const std::string kInterpolateRule =
    "利用重心坐标插值: color(x) = color(x_i) φ_i + color(x_j) φ_j + color(x_k) φ_k, the same for any attribute";
inline const std::string kInterpolateHint = "Check: interpolate(w, fi, fj, fk) = w.x fi + w.y fj + w.z fk.";

// One call of interpolate: the weights and the values at the corners a, b, c.
struct ValuesCase {
    vec3 weights, fi, fj, fk;
    const char* what;  // in messages: "colours at the corners, weights of a point inside"
};

// What a public test saw, for its hidden diagnosis (grading/diagnosis.h), which names the
// typical mistake that gives these answers.
struct WeightsSeen {
    const std::vector<PointCase>& cases;
    const std::vector<vec3>& weights;
};
struct ValuesSeen {
    const std::vector<ValuesCase>& cases;
    const std::vector<vec3>& values;
};

// ---------------------------------------------------------------- describing a case

// Every digit of a float, so that a student can call their function on the very case.
inline std::string exact(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(v));
    return text;
}
inline std::string exact(vec2 v) { return "(" + exact(v.x) + ", " + exact(v.y) + ")"; }
inline std::string exact(const vec3& v) { return "(" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + ")"; }

inline const char* whereText(Where where) {
    switch (where) {
        case Where::Corner: return "p at a corner";
        case Where::Inside: return "p inside it";
        case Where::OnEdge: return "p on an edge";
        case Where::Outside: return "p outside it";
        case Where::Degenerate: break;
    }
    return "p anywhere";
}

inline std::string describe(const PointCase& c) {
    const double area = doubledArea(c);
    std::ostringstream s;
    s << "p = " << exact(c.p) << " in the triangle a = " << exact(c.a) << ", b = " << exact(c.b)
      << ", c = " << exact(c.c) << " (" << c.triangle << ", ";
    if (area == 0.0) s << "its doubled area cross(b − a, c − a) is exactly 0";
    else s << (area > 0.0 ? "counter-clockwise" : "clockwise") << ", doubled area " << area << "; " << whereText(c.where);
    s << ")";
    return s.str();
}

inline std::string describe(const ValuesCase& c) {
    return "interpolate(weights " + exact(c.weights) + ", fi " + exact(c.fi) + ", fj " + exact(c.fj) + ", fk " +
           exact(c.fk) + ") (" + c.what + ")";
}

inline bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Why an answer of this kind is wrong whatever the rule ("" when that is not so): NaN or Inf, or
// kNoWeights for a triangle that has an area.
inline std::string whyAlwaysWrong(const PointCase& c, const vec3& got) {
    const double area = doubledArea(c);
    if (!finite(got) && area == 0.0)
        return "This triangle's doubled area is exactly 0: dividing by it gives NaN (0/0) or Inf. Test the area "
               "first and return kNoWeights (−1, −1, −1).";
    if (!finite(got))
        return "This triangle's area is not 0, so its weights are finite numbers; a NaN or Inf comes from a division "
               "by something else that is 0 here, or from a degeneracy test that is not 'area == 0'.";
    if (got == kNoWeights && area != 0.0)
        return "This triangle's doubled area is " + grading::str(float(area)) +
               ", not 0: only an area of exactly 0 is degenerate. An epsilon on the area ('area < 1e-6') depends on "
               "the triangle's scale (in uv space a texel-sized triangle of a 4096² texture has a doubled area of "
               "1e-7): compare it with 0 exactly.";
    return "";
}
inline std::string whyAlwaysWrong(const ValuesCase&, const vec3& got) {
    return finite(got) ? "" : "The weights and the values are finite here, so w.x fi + w.y fj + w.z fk is too.";
}

// ---------------------------------------------------------------- judging the answers

// What is wrong with the answer to case number `index` ("" when nothing is), after
// "yours <answer>, ".
template <class Case>
using Rule = std::function<std::string(std::size_t index, const Case&, const vec3& got)>;

// Every answer against `rule`; a failure says how many break it (NaN or Inf first), shows one
// case, and ends with why that answer is always wrong (whyAlwaysWrong), or likelyMistake() (the
// typical mistake that gives these answers, "" when none does; from a hidden file), or `hint`.
template <class Case>
::testing::AssertionResult allKeep(const char* function, const std::vector<Case>& cases, const std::vector<vec3>& got,
                                   const std::string& statement, const Rule<Case>& rule,
                                   const std::function<std::string()>& likelyMistake, const std::string& hint) {
    int wrong = 0, nonFinite = 0;
    std::size_t shown = 0;
    std::string shownWhy;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const bool isFinite = finite(got[i]);
        const std::string why = isFinite ? rule(i, cases[i], got[i]) : "which is not a number";
        if (why.empty()) continue;
        if ((!isFinite && nonFinite++ == 0) || (wrong == 0 && nonFinite == 0)) shown = i, shownWhy = why;
        ++wrong;
    }
    if (wrong == 0) return ::testing::AssertionSuccess();
    auto failure = ::testing::AssertionFailure();
    failure << function << " is wrong for " << wrong << " of " << cases.size() << " cases";
    if (nonFinite) failure << " (" << nonFinite << " of them NaN or Inf)";
    failure << ". " << statement << ".\nFor example " << describe(cases[shown]) << ": yours " << exact(got[shown])
            << ", " << shownWhy << ".\n";
    const std::string always = whyAlwaysWrong(cases[shown], got[shown]);
    if (!always.empty()) return failure << always;
    const std::string likely = likelyMistake();
    return failure << (likely.empty() ? hint : "Likely mistake: " + likely);
}

// How far interpolate's float answer may be from the exact one: a few float epsilons of the
// largest term, kFloatErrorFactor of them (any order of the three products and sums); at
// least the smallest normal float, where every term is 0.
constexpr double kValueFloor = FLT_MIN;
inline double valueTolerance(const ValuesCase& c) {
    const dvec3 terms = glm::abs(dvec3(c.weights.x) * dvec3(c.fi)) + glm::abs(dvec3(c.weights.y) * dvec3(c.fj)) +
                        glm::abs(dvec3(c.weights.z) * dvec3(c.fk));
    return kFloatErrorFactor * kFloatEpsilon * std::max({terms.x, terms.y, terms.z, kValueFloor});
}

// The largest difference of two answers in any coordinate, in double.
inline double largestDifference(const dvec3& want, const vec3& got) {
    const dvec3 d = glm::abs(want - dvec3(got));
    return std::max({d.x, d.y, d.z});
}

// ---------------------------------------------------------------- running the student's functions

// Every case of both functions, as the probe reads them.
inline std::string probeInput(const std::vector<PointCase>& points, const std::vector<ValuesCase>& values) {
    std::string text = "barycentric " + std::to_string(points.size()) + "\n";
    char line[512];
    for (const PointCase& c : points) {
        std::snprintf(line, sizeof line, "%a %a %a %a %a %a %a %a\n", double(c.p.x), double(c.p.y), double(c.a.x),
                      double(c.a.y), double(c.b.x), double(c.b.y), double(c.c.x), double(c.c.y));
        text += line;
    }
    text += "interpolate " + std::to_string(values.size()) + "\n";
    for (const ValuesCase& c : values) {
        const vec3 all[] = {c.weights, c.fi, c.fj, c.fk};
        for (const vec3& v : all) {
            std::snprintf(line, sizeof line, "%a %a %a ", double(v.x), double(v.y), double(v.z));
            text += line;
        }
        text += "\n";
    }
    return text;
}

// How runStudentProgram's failure begins for a program that timed out in an earlier test
// (student_cpp.h: "its later runs fail at once").
inline constexpr const char* kTimedOutEarlier = "timed out earlier";

struct Answers {
    std::vector<vec3> weights;  // barycentric's, one per point
    std::vector<vec3> values;   // interpolate's, one per ValuesCase
};

// Runs the student's barycentric on every point and interpolate on every set of values (one
// of the two, in the tests), in one program run. A compile error, crash, hang or exception fails the test (false: the
// caller ends it); `what` names the cases in that message.
inline bool runStudent(const std::vector<PointCase>& points, const std::vector<ValuesCase>& values,
                       const std::string& what, Answers& answers) {
    const grading::StudentBuild& build = grading::compileStudentProgram(kProgram);
    if (!build.built) {
        ADD_FAILURE() << build.messages;
        return false;
    }
    const grading::StudentRun run = grading::runStudentProgram(build, probeInput(points, values));
    if (!run.failure.empty()) {
        // A program that hung before is not run again: it is the file, not this test's function.
        const bool earlier = run.failure.rfind(kTimedOutEarlier, 0) == 0;
        ADD_FAILURE() << "your " << (earlier ? kProgram.studentFile : points.empty() ? "interpolate" : "barycentric")
                      << " " << run.failure << " on " << what;
        return false;
    }
    std::istringstream in(run.output);
    std::string rest;
    if (!graded::readVectors(in, "weights", answers.weights) || answers.weights.size() != points.size() ||
        !graded::readVectors(in, "values", answers.values) || answers.values.size() != values.size() || (in >> rest)) {
        ADD_FAILURE() << "the grader could not read what its probe wrote (a bug of the grader): " << run.output;
        return false;
    }
    return true;
}

}  // namespace lab05
