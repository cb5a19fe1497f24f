// A public test's hidden diagnosis (tests/grading/diagnosis.h): found by the running test's
// name, given what the test saw, absent where no hidden file registered one (a handout).
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagnosis.h"
#include "registry.h"

namespace diagnosis_test {

struct Seen {
    std::vector<float> got;
};

}  // namespace diagnosis_test

namespace {

using diagnosis_test::Seen;

// A public graded test with a diagnosis, one without, and a diagnosis of no graded test.
[[maybe_unused]] const bool kPublic = grading::registerGradedTest("Lab99", "Diagnosed", 1, grading::Visibility::Public);
[[maybe_unused]] const bool kPlain = grading::registerGradedTest("Lab99", "NotDiagnosed", 1, grading::Visibility::Public);

GRADED_DIAGNOSIS(Lab99, Diagnosed, diagnosis_test::Seen, seen) {
    return seen.got.empty() ? "" : "all " + std::to_string(seen.got.size()) + " results are 0";
}
GRADED_DIAGNOSIS(Lab99, NoSuchTest, diagnosis_test::Seen, seen) { return seen.got.empty() ? "" : "never asked"; }

}  // namespace

TEST(Lab99, Diagnosed) {
    EXPECT_EQ(grading::diagnosis(Seen{{0.0f, 0.0f}}), "all 2 results are 0");
    EXPECT_EQ(grading::diagnosis(Seen{}), "");  // it sees no mistake
    EXPECT_THROW(grading::diagnosis(std::string("another type")), std::logic_error);
}

TEST(Lab99, NotDiagnosed) { EXPECT_EQ(grading::diagnosis(Seen{{0.0f}}), ""); }

TEST(Diagnosis, ByNameOutsideATest) {
    const Seen one{{1.0f}};
    EXPECT_EQ(grading::diagnose("Lab99.Diagnosed", typeid(Seen), &one), "all 1 results are 0");
    EXPECT_EQ(grading::diagnose("Lab99.Unknown", typeid(Seen), nullptr), "");
}

TEST(Diagnosis, OnePerTest) {
    EXPECT_THROW(grading::registerDiagnosis<Seen>("Lab99", "Diagnosed", [](const Seen&) { return std::string(); }),
                 std::logic_error);
}

TEST(Diagnosis, OfAPublicTestOnly) {
    const std::vector<std::string> stray = grading::diagnosesWithoutPublicTest();
    EXPECT_NE(std::find(stray.begin(), stray.end(), "Lab99.NoSuchTest"), stray.end());
    EXPECT_EQ(std::find(stray.begin(), stray.end(), "Lab99.Diagnosed"), stray.end());
}
