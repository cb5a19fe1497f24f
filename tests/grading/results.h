#pragma once
// What a grading run found, and the four ways it is written out: a terminal table,
// Gradescope's results.json, JUnit XML and an HTML report with the images.
#include <iosfwd>
#include <string>
#include <vector>

#include "registry.h"

namespace grading {

// Expected | Yours | Difference of one image test; paths relative to the output folder.
struct ImageTriple {
    std::string label, expected, yours, diff;
};

struct TestResult {
    GradedTestInfo test;
    bool passed = false;
    std::string message;  // feedback; empty when passed
    std::vector<ImageTriple> images;
    int score() const { return passed ? test.points : 0; }
};

struct LabResult {
    int lab = 0;
    std::string labName;  // "01_diffuse"
    std::vector<TestResult> tests;
    int score() const;
    int maxScore() const;
};

// The child -> parent protocol: one line per event, fields tab-separated and escaped, so a
// child that dies mid-run still leaves every finished test readable.
std::string startLine(const GradedTestInfo& test);
std::string endLine(const TestResult& result);
struct ChildReport {
    std::vector<std::string> started;  // full names, in order
    std::vector<TestResult> finished;  // `test` holds only suite and name
};
ChildReport parseChildReport(const std::string& text);

void printTable(std::ostream& out, const std::vector<LabResult>& labs, bool brief);
// `containment`: how student code was contained (containment.h), its name and a sentence.
std::string gradescopeJson(const std::vector<LabResult>& labs, double seconds, const std::string& containment = "",
                           const std::string& containmentText = "");
std::string junitXml(const std::vector<LabResult>& labs);
std::string htmlReport(const std::vector<LabResult>& labs);

}  // namespace grading
