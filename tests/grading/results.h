#pragma once
// What a grading run found, and the ways it is written out: a terminal table, Gradescope's
// results.json, PrairieLearn's results.json, GitHub Classroom's step result, JUnit XML and an
// HTML report with the images. The JSON is written with nlohmann/json.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "function_plot.h"
#include "registry.h"

namespace grading {

// Expected | Yours | Difference of one image test; paths relative to the output folder.
struct ImageTriple {
    std::string label, expected, yours, diff;
    double differing = 0;  // the share of pixels that differ from the reference, 0..1
};

// How the wall clock ended a failed test's student code: on a busy machine that is not the
// student's fault alone, so the grader's parent runs such a test again before it costs points.
enum class WallClock {
    None,
    TimedOut,      // student code run for this test timed out
    AfterTimeOut,  // it did not run, because it had timed out in an earlier test ("timed out earlier")
};

struct TestResult {
    GradedTestInfo test;
    bool passed = false;
    std::string message;  // feedback; empty when passed
    std::vector<ImageTriple> images;
    std::vector<FunctionPlot> plots;  // a function test's yours against expected (function_plot.h)
    WallClock wallClock = WallClock::None;  // when failed
    int score() const { return passed ? test.points : 0; }
};

struct LabResult {
    int lab = 0;
    std::string labName;  // "01_diffuse"
    std::vector<TestResult> tests;
    std::string renderer;  // the GL its child drew with (renderer_note.h), "" when none reported
    int score() const;
    int maxScore() const;
};

// The child -> parent protocol: one line per event, fields tab-separated and escaped, so a
// child that dies mid-run still leaves every finished test readable.
std::string startLine(const GradedTestInfo& test);
std::string endLine(const TestResult& result);
std::string rendererReportLine(const std::string& renderer);  // the GL the child draws with
struct ChildReport {
    std::vector<std::string> started;  // full names, in order
    std::vector<TestResult> finished;  // `test` holds only suite and name
    std::string renderer;              // "" when the child reported none
};
ChildReport parseChildReport(const std::string& text);

// What is known of the run as a whole, beside its tests.
struct RunSummary {
    double seconds = 0;
    std::string containment, containmentText;  // how student code was contained (containment.h)
    std::vector<std::string> missing;          // the graded labs' student files the submission lacks
    bool nothingSubmitted = false;             // not one of them is there
    std::vector<std::string> notes;            // how the submission's files were found (--notes)
    std::string outDir;                        // where the images are (their paths are relative to it)
};

// Every text that is printed goes through terminalText (report_text.h): no control characters.
void printTable(std::ostream& out, const std::vector<LabResult>& labs, bool brief);
// The run's one-paragraph summary: the points, and the files that were missing.
std::string runOutput(const std::vector<LabResult>& labs, const RunSummary& run);
// Gradescope: hidden tests are after_published; each test's images are in its extra_data.
std::string gradescopeJson(const std::vector<LabResult>& labs, const RunSummary& run);
// The most bytes each results file ever has. A message is cut to kSubmissionTextMaxBytes
// (submission_text.h) where it is made; when a run's messages together would still make a
// file larger, the later ones are shortened with a note, never the file cut into invalid JSON,
// XML or HTML. results.json: Gradescope shows it in the browser; prairielearn.json: PrairieLearn
// refuses more than 1 MB; classroom.json: GitHub Classroom's reporter reads it base64-encoded
// (4/3 larger) from a step output, which GitHub limits to 1 MB; junit.xml: a CI's test report;
// report.html: its function plots are inline SVG (its images are files beside it).
inline constexpr std::size_t kGradescopeMaxBytes = 1024 * 1024;
inline constexpr std::size_t kPrairieLearnMaxBytes = 1024 * 1024;
inline constexpr std::size_t kClassroomMaxBytes = 512 * 1024;
inline constexpr std::size_t kJunitMaxBytes = 1024 * 1024;
inline constexpr std::size_t kHtmlReportMaxBytes = 8 * 1024 * 1024;
// PrairieLearn: score in 0..1, points per test, the failing tests' Expected | Yours |
// Difference and plots (plot_svg.h, as SVG) as data URLs while the file stays under
// kPrairieLearnMaxBytes; not gradable when nothing was submitted.
std::string prairielearnJson(const std::vector<LabResult>& labs, const RunSummary& run);
// GitHub Classroom's command-grader result (its reporter reads it base64-encoded).
std::string classroomJson(const std::vector<LabResult>& labs, const RunSummary& run);
std::string base64(const std::string& bytes);
std::string junitXml(const std::vector<LabResult>& labs);
// Expected | Yours | Difference per image test, a plot per function test (plot_svg.h): open
// on a failing test, folded away on a passing one.
std::string htmlReport(const std::vector<LabResult>& labs);

}  // namespace grading
