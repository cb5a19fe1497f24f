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

TEST(GradedTestOrder, ByFileThenRegistration) {
    std::vector<std::string> names;
    for (const auto& t : grading::gradedTestsOfLab(98)) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"FirstFileFirst", "FirstFileSecond", "SecondFileFirst", "SecondFileSecond"}));
}

}  // namespace
