#pragma once
// Graded tests: GoogleTest tests with points. The suite names the lab by number:
//
//   GRADED_TEST(Lab01, NoLightFromBehind, 10) { ... EXPECT_...(...) << "feedback"; }
//
// A test scores its points when it passes and 0 otherwise; its failure messages are the
// student's feedback, so they speak the lecture's words.
//
// Public or hidden is decided by the file's folder: a test in tests/graded/public/ is public
// (it ships in the handout and runs in a student's ./sandbox check; CMake compiles that
// folder with GRADED_PUBLIC_TEST); every other graded test is hidden (the instructor's grade
// only; in results.json, visible to students after the grades are published). A public test
// must not need the reference solutions or a C++ oracle of a formula the student writes; the
// likely mistake behind its failure may come from a hidden file (diagnosis.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace grading {

enum class Visibility { Hidden, Public };

struct GradedTestInfo {
    std::string suite;  // "Lab01"
    std::string name;   // "NoLightFromBehind"
    int lab = 0;        // 1
    int points = 0;
    Visibility visibility = Visibility::Hidden;
    std::string file;   // the source file it is defined in
    std::string fullName() const { return suite + "." + name; }
};

// `file` orders the tests (then the order within the file), whatever order the linker
// put the files' registrations in.
bool registerGradedTest(const char* suite, const char* name, int points, Visibility visibility,
                        const char* file = "");
const std::vector<GradedTestInfo>& gradedTests();  // by file, then in registration order
std::vector<GradedTestInfo> gradedTestsOfLab(int lab);
std::vector<int> gradedLabs();  // lab numbers that have tests, ascending

}  // namespace grading

#ifdef GRADED_PUBLIC_TEST
#define GRADED_TEST_VISIBILITY ::grading::Visibility::Public
#else
#define GRADED_TEST_VISIBILITY ::grading::Visibility::Hidden
#endif

#define GRADED_TEST(Suite, Name, Points)                                                              \
    static const bool kGraded_##Suite##_##Name =                                                      \
        ::grading::registerGradedTest(#Suite, #Name, Points, GRADED_TEST_VISIBILITY, __FILE__);       \
    TEST(Suite, Name)
