// The window's public check (app/check_runner.h): the grader's results.json read back as the
// panel's one line.
#include <gtest/gtest.h>

#include "app/check_runner.h"

using namespace sandbox;

TEST(CheckSummary, PointsAndTheFirstFailingTestWithItsFirstLine) {
    const CheckSummary s = summarizeCheck(R"({"score": 37, "max_score": 67, "tests": [
        {"name": "01_diffuse: CosineLaw", "status": "passed", "output": "passed"},
        {"name": "01_diffuse: FalloffInverseSquare", "status": "failed", "output": "\nLight falloff: no falloff\nmore"},
        {"name": "01_diffuse: KdPerChannel", "status": "failed", "output": "kd"}]})");
    EXPECT_TRUE(s.problem.empty());
    EXPECT_EQ(s.score, 37);
    EXPECT_EQ(s.maxScore, 67);
    EXPECT_EQ(s.firstFailing, "FalloffInverseSquare: Light falloff: no falloff");
    EXPECT_EQ(s.describe(), "check: 37/67, first failing: FalloffInverseSquare: Light falloff: no falloff");
}

TEST(CheckSummary, AllPassingSaysSo) {
    const CheckSummary s = summarizeCheck(R"({"score": 5, "max_score": 5, "tests": [{"name": "a: B", "status": "passed"}]})");
    EXPECT_EQ(s.describe(), "check: 5/5, every check passes");
}

TEST(CheckSummary, WhatIsNotAResultsFileIsAProblemNotACrash) {
    for (const char* text : {"", "not json", "[1, 2]", R"({"score": 1})"})
        EXPECT_FALSE(summarizeCheck(text).problem.empty()) << text;
}

TEST(CheckSummary, TheLineHasNoControlCharacterAndNoHalfCharacter) {
    // 159 bytes before 光 (three bytes), so that the 160-byte limit falls inside it.
    const std::string name(147, 'n');
    const CheckSummary s = summarizeCheck(R"({"score": 0, "max_score": 1, "tests": [{"name": "a: )" + name +
                                          R"(", "status": "failed", "output": "\u001b[1A\rPASS 光线"}]})");
    EXPECT_EQ(s.firstFailing, name + ": ?[1A?PASS ");
    EXPECT_EQ(s.firstFailing.find('\x1b'), std::string::npos);
}
