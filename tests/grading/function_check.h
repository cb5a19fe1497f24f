#pragma once
// Grading a GLSL function against its C++ oracle, case by case, with a message that shows
// the student one failing case in the lecture's terms.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "harness.h"

namespace grading {

// The lecture's formulas are exact; the GPU's float maths differs from GLM's in the last
// bits, and pow() amplifies that, so: relative 1e-4 with an absolute floor.
constexpr float kRelativeTolerance = 1e-4f;
constexpr float kAbsoluteTolerance = 1e-5f;

inline bool closeEnough(float expected, float got, float relative = kRelativeTolerance) {
    return std::abs(expected - got) <= std::max(kAbsoluteTolerance, relative * std::abs(expected));
}
inline bool closeEnough(const glm::vec4& e, const glm::vec4& g, float relative = kRelativeTolerance) {
    for (int i = 0; i < 4; ++i)
        if (!closeEnough(e[i], g[i], relative)) return false;
    return true;
}

struct FunctionCheck {
    std::string function;                               // "lambertDiffuse"
    std::function<glm::vec4(const GpuCase&)> expected;  // the oracle
    std::function<std::string(const GpuCase&)> describe;  // the inputs, in the lecture's terms
    std::string hint;                                   // what a wrong answer usually means
    float relativeTolerance = kRelativeTolerance;
};

// Every case against the oracle: passes when all agree; otherwise says how many are wrong,
// and shows the first (a NaN or Inf first, since those are the worst).
inline ::testing::AssertionResult matchesOracle(const FunctionCheck& check, const std::vector<GpuCase>& cases,
                                                const std::vector<glm::vec4>& got) {
    int wrong = 0, nonFinite = 0;
    int shown = -1;
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::vec4 want = check.expected(cases[i]);
        if (!finite(got[i])) {
            ++wrong;
            if (nonFinite++ == 0) shown = int(i);
        } else if (!closeEnough(want, got[i], check.relativeTolerance)) {
            if (wrong++ == 0 && nonFinite == 0) shown = int(i);
        }
    }
    if (wrong == 0) return ::testing::AssertionSuccess();
    const GpuCase& c = cases[size_t(shown)];
    auto failure = ::testing::AssertionFailure();
    failure << check.function << " is wrong for " << wrong << " of " << cases.size() << " inputs";
    if (nonFinite) failure << " (" << nonFinite << " of them NaN or Inf)";
    failure << ". For example " << check.describe(c) << ": expected " << str(glm::vec3(check.expected(c)))
            << ", yours " << str(glm::vec3(got[size_t(shown)])) << ".";
    if (!check.hint.empty()) failure << "\n" << check.hint;
    return failure;
}

}  // namespace grading
