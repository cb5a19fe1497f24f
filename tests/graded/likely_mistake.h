#pragma once
// Naming a student's likely mistake (the typical wrong formula that reproduces the wrong results), for every lab's graded tests.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "function_check.h"
#include "harness.h"

namespace graded {

// A suspect: a typical wrong formula of a graded function, and what it means in the lecture's words.
template <class Input>
struct Suspect {
    std::string mistake;
    std::function<glm::vec3(const Input&)> formula;
};
// A suspect must explain this share of the wrong results (degenerate cases may differ).
constexpr float kExplainedShare = 0.9f;

// A result that follows a suspect: NaN where it is NaN (pow of a negative number), Inf where
// it overflows, close (relative `tolerance`) elsewhere.
inline bool follows(const glm::vec3& suspected, const glm::vec4& got, float tolerance) {
    for (int i = 0; i < 3; ++i) {
        const float s = suspected[i], g = got[i];
        const bool same = std::isfinite(s) ? grading::closeEnough(s, g, tolerance) : std::isnan(s) ? std::isnan(g) : s == g;
        if (!same) return false;
    }
    return true;
}

// Among the suspects that explain enough of the wrong results, the one that explains the most
// of all the results, or the most of the wrong ones.
enum class MostOf { AllResults, WrongResults };

// Of the suspects that explain at least kExplainedShare of the results the oracle rejects
// (oracle(input) a vec4, compared with relative `tolerance`), the one that explains the most
// (`mostOf`); the first on a tie, "" when none does.
template <class Input, class Oracle>
std::string likelyMistake(const std::vector<Suspect<Input>>& suspects, const std::vector<Input>& inputs,
                          const std::vector<glm::vec4>& got, const Oracle& oracle, float tolerance, MostOf mostOf) {
    std::vector<bool> wrong(inputs.size());
    size_t wrongCount = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
        wrong[i] = !grading::finite(got[i]) || !grading::closeEnough(oracle(inputs[i]), got[i], tolerance);
        wrongCount += wrong[i];
    }
    std::string best;
    size_t bestCount = 0;
    for (const Suspect<Input>& s : suspects) {
        size_t all = 0, ofWrong = 0;
        for (size_t i = 0; i < inputs.size(); ++i)
            if ((mostOf == MostOf::AllResults || wrong[i]) && follows(s.formula(inputs[i]), got[i], tolerance))
                ++all, ofWrong += wrong[i];
        const size_t count = mostOf == MostOf::AllResults ? all : ofWrong;
        if (wrongCount > 0 && ofWrong >= kExplainedShare * wrongCount && count > bestCount) best = s.mistake, bestCount = count;
    }
    return best;
}

// matchesOracle, with `mistake` (when there is one) first in the hint.
inline ::testing::AssertionResult matchesOracleNaming(grading::FunctionCheck check, const std::string& mistake,
                                                      const std::vector<grading::GpuCase>& cases,
                                                      const std::vector<glm::vec4>& got) {
    if (!mistake.empty()) check.hint = "Likely mistake: " + mistake + "\n" + check.hint;
    return grading::matchesOracle(check, cases, got);
}

// matchesOracle, with the likely mistake among suspects of the cases themselves first.
inline ::testing::AssertionResult matchesOracleOrSuspect(const grading::FunctionCheck& check,
                                                         const std::vector<Suspect<grading::GpuCase>>& suspects,
                                                         const std::vector<grading::GpuCase>& cases,
                                                         const std::vector<glm::vec4>& got, MostOf mostOf) {
    const std::string mistake = likelyMistake(suspects, cases, got, check.expected, check.relativeTolerance, mostOf);
    return matchesOracleNaming(check, mistake, cases, got);
}

}  // namespace graded
