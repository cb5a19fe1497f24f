#include "registry.h"

#include <algorithm>
#include <stdexcept>

namespace grading {
namespace {
std::vector<GradedTestInfo>& tests() {
    static std::vector<GradedTestInfo> all;
    return all;
}
constexpr const char* kSuitePrefix = "Lab";
}  // namespace

bool registerGradedTest(const char* suite, const char* name, int points, Visibility visibility, const char* file,
                        int line, GradedTestFactory factory) {
    const std::string s = suite;
    if (s.rfind(kSuitePrefix, 0) != 0 || s.size() <= 3)
        throw std::logic_error("graded test suite '" + s + "' must be named LabNN");
    GradedTestInfo test{s, name, std::stoi(s.substr(3)), points, visibility, file, line, factory};
    auto& all = tests();
    const auto after = std::upper_bound(all.begin(), all.end(), test,
                                        [](const GradedTestInfo& a, const GradedTestInfo& b) { return a.file < b.file; });
    all.insert(after, std::move(test));
    return true;
}

const std::vector<GradedTestInfo>& gradedTests() { return tests(); }

std::vector<GradedTestInfo> gradedTestsOfLab(int lab) {
    std::vector<GradedTestInfo> result;
    for (const auto& t : tests())
        if (t.lab == lab) result.push_back(t);
    return result;
}

void registerWithGoogleTest() {
    for (const GradedTestInfo& t : tests())
        if (t.factory)
            ::testing::RegisterTest(t.suite.c_str(), t.name.c_str(), nullptr, nullptr, t.file.c_str(), t.line, t.factory);
}

std::vector<int> gradedLabs() {
    std::vector<int> labs;
    for (const auto& t : tests())
        if (std::find(labs.begin(), labs.end(), t.lab) == labs.end()) labs.push_back(t.lab);
    std::sort(labs.begin(), labs.end());
    return labs;
}

}  // namespace grading
