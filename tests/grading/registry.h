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

// Makes a graded test's GoogleTest object (the body GRADED_TEST defines).
using GradedTestFactory = ::testing::Test* (*)();

struct GradedTestInfo {
    std::string suite;  // "Lab01"
    std::string name;   // "NoLightFromBehind"
    int lab = 0;        // 1
    int points = 0;
    Visibility visibility = Visibility::Hidden;
    std::string file;   // the source file it is defined in, and the line
    int line = 0;
    GradedTestFactory factory = nullptr;  // none: known to the registry only (unit tests)
    std::string fullName() const { return suite + "." + name; }
};

// `file` orders the tests (then the order within the file), whatever order the linker
// put the files' registrations in.
bool registerGradedTest(const char* suite, const char* name, int points, Visibility visibility,
                        const char* file = "", int line = 0, GradedTestFactory factory = nullptr);
const std::vector<GradedTestInfo>& gradedTests();  // by file, then in registration order
std::vector<GradedTestInfo> gradedTestsOfLab(int lab);
std::vector<int> gradedLabs();  // lab numbers that have tests, ascending
// Hands every graded test with a body to GoogleTest, in gradedTests()' order, which is then
// the order they run in: a time-out in one decides what the later ones of its lab say. Once,
// before RUN_ALL_TESTS().
void registerWithGoogleTest();

}  // namespace grading

#ifdef GRADED_PUBLIC_TEST
#define GRADED_TEST_VISIBILITY ::grading::Visibility::Public
#else
#define GRADED_TEST_VISIBILITY ::grading::Visibility::Hidden
#endif

// A GoogleTest test, registered with GoogleTest by registerWithGoogleTest() (not by TEST(),
// whose order is the linker's).
#define GRADED_TEST(Suite, Name, Points)                                                              \
    class GradedTest_##Suite##_##Name : public ::testing::Test {                                      \
    public:                                                                                           \
        void TestBody() override;                                                                     \
    };                                                                                                \
    static const bool kGraded_##Suite##_##Name = ::grading::registerGradedTest(                      \
        #Suite, #Name, Points, GRADED_TEST_VISIBILITY, __FILE__, __LINE__,                            \
        []() -> ::testing::Test* { return new GradedTest_##Suite##_##Name; });                        \
    void GradedTest_##Suite##_##Name::TestBody()
