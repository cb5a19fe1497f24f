// The graded tests' order (tests/grading/registry.h): by source file, then as each file
// registered them, whatever order the linker ran the files' registrations in.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "registry.h"

namespace {

using grading::Visibility;

// Registered as a linker might: the second file's tests first, one of the first file's between.
[[maybe_unused]] const bool kOrdered = [] {
    grading::registerGradedTest("Lab98", "SecondFileFirst", 1, Visibility::Public, "tests/graded/public/lab98.cpp");
    grading::registerGradedTest("Lab98", "FirstFileFirst", 1, Visibility::Hidden, "tests/graded/lab98.cpp");
    grading::registerGradedTest("Lab98", "SecondFileSecond", 1, Visibility::Public, "tests/graded/public/lab98.cpp");
    grading::registerGradedTest("Lab98", "FirstFileSecond", 1, Visibility::Hidden, "tests/graded/lab98.cpp");
    return true;
}();

// Graded tests with bodies, handed to GoogleTest: they run in the registry's order.
class Ran : public ::testing::Test {
public:
    void TestBody() override {}
};
::testing::Test* makeRan() { return new Ran; }
[[maybe_unused]] const bool kWithBodies = [] {
    grading::registerGradedTest("Lab97", "Later", 1, Visibility::Public, "b.cpp", 1, &makeRan);
    grading::registerGradedTest("Lab97", "Earlier", 1, Visibility::Hidden, "a.cpp", 1, &makeRan);
    grading::registerWithGoogleTest();
    return true;
}();

TEST(GradedTestOrder, GoogleTestRunsThemInTheRegistrysOrder) {
    const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
    std::vector<std::string> registered;
    for (int i = 0; i < unit.total_test_suite_count(); ++i)
        if (std::string(unit.GetTestSuite(i)->name()) == "Lab97")
            for (int j = 0; j < unit.GetTestSuite(i)->total_test_count(); ++j)
                registered.push_back(unit.GetTestSuite(i)->GetTestInfo(j)->name());
    EXPECT_EQ(registered, (std::vector<std::string>{"Earlier", "Later"}));
}

TEST(GradedTestOrder, ByFileThenRegistration) {
    std::vector<std::string> names;
    for (const auto& t : grading::gradedTestsOfLab(98)) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"FirstFileFirst", "FirstFileSecond", "SecondFileFirst", "SecondFileSecond"}));
}

}  // namespace
