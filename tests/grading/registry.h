#pragma once
// Graded tests: GoogleTest tests with points. The suite names the lab by number:
//
//   GRADED_TEST(Lab01, NoLightFromBehind, 10) { ... EXPECT_...(...) << "feedback"; }
//
// A test scores its points when it passes and 0 otherwise; its failure messages are the
// student's feedback, so they speak the lecture's words.
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace grading {

struct GradedTestInfo {
    std::string suite;  // "Lab01"
    std::string name;   // "NoLightFromBehind"
    int lab = 0;        // 1
    int points = 0;
    std::string fullName() const { return suite + "." + name; }
};

bool registerGradedTest(const char* suite, const char* name, int points);
const std::vector<GradedTestInfo>& gradedTests();  // in registration order
std::vector<GradedTestInfo> gradedTestsOfLab(int lab);
std::vector<int> gradedLabs();  // lab numbers that have tests, ascending

}  // namespace grading

#define GRADED_TEST(Suite, Name, Points)                                                          \
    static const bool kGraded_##Suite##_##Name = ::grading::registerGradedTest(#Suite, #Name, Points); \
    TEST(Suite, Name)
