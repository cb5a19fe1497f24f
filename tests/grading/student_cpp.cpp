#include "student_cpp.h"

#include <gtest/gtest.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "../graded/probes/probe_protocol.h"
#include "core/paths.h"
#include "harness.h"
#include "process/process.h"

#if !defined(SANDBOX_CXX_COMPILER) || !defined(SANDBOX_GLM_INCLUDE_DIRS)
#error "tests/CMakeLists.txt gives the grader SANDBOX_CXX_COMPILER and SANDBOX_GLM_INCLUDE_DIRS"
#endif

namespace fs = std::filesystem;

namespace grading {
namespace {

constexpr const char* kStandard = "-std=c++17";
constexpr const char* kOptimisation = "-O1";
// A compiler that takes longer than this is stuck (template recursion, say).
constexpr double kCompileSeconds = 120.0;
// Template errors can run to pages; the first errors are the ones that matter.
constexpr std::size_t kMaxCompilerMessageChars = 4000;
// Left of a test's time for the test to report a hang itself, before its alarm ends the process.
constexpr double kReportMarginSeconds = 0.5;
constexpr double kMinRunSeconds = 0.1;
// Time limits are rounded down to this, so that messages read "timed out after 2.5 s".
constexpr double kLimitResolutionSeconds = 0.1;

// Directories joined with kListSeparator by tests/CMakeLists.txt.
constexpr char kListSeparator = '|';

std::vector<std::string> splitList(const std::string& list) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(kListSeparator, start), list.size());
        if (end > start) items.push_back(list.substr(start, end - start));
        start = end + 1;
    }
    return items;
}

std::string readWholeFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// At each position, the first of `names` that starts there is replaced.
std::string renamePaths(const std::string& text, const std::vector<std::pair<std::string, std::string>>& names) {
    std::string result;
    for (std::size_t i = 0; i < text.size();) {
        const auto match = std::find_if(names.begin(), names.end(), [&](const auto& name) {
            return !name.first.empty() && text.compare(i, name.first.size(), name.first) == 0;
        });
        if (match == names.end()) {
            result += text[i++];
        } else {
            result += match->second;
            i += match->first.size();
        }
    }
    return result;
}

std::string shortened(std::string text) {
    while (!text.empty() && text.back() == '\n') text.pop_back();
    if (text.size() <= kMaxCompilerMessageChars) return text;
    const std::size_t cut = text.rfind('\n', kMaxCompilerMessageChars);
    const std::size_t keep = cut == std::string::npos ? kMaxCompilerMessageChars : cut;
    return text.substr(0, keep) + "\n... (" + std::to_string(text.size() - keep) + " more characters)";
}

// What is left of the current test's alarm (the grader's per-test limit), less the margin.
double secondsForARun() {
    itimerval timer{};
    if (getitimer(ITIMER_REAL, &timer) != 0) return kStudentRunSeconds;
    const double left = double(timer.it_value.tv_sec) + 1e-6 * double(timer.it_value.tv_usec);
    if (left <= 0.0) return kStudentRunSeconds;
    const double limit = std::floor((left - kReportMarginSeconds) / kLimitResolutionSeconds) * kLimitResolutionSeconds;
    return std::max(kMinRunSeconds, limit);
}

class BuildEnvironment : public ::testing::Environment {
public:
    explicit BuildEnvironment(StudentProgram program) : program_(std::move(program)) {}
    void SetUp() override {
        if (config().lab == program_.lab) compileStudentProgram(program_);
    }

private:
    StudentProgram program_;
};

}  // namespace

StudentFile studentCppFile(const StudentProgram& program) {
    const std::string relative = "labs/" + program.labFolder + "/" + program.studentFile;
    const Config& c = config();
    const bool underTest = c.lab == program.lab && !c.solution;
    if (underTest && !c.submission.empty()) {
        const std::string path = (fs::path(c.submission) / relative).lexically_normal().string();
        return {path, path};
    }
    // An earlier lab's C++ used by a later lab comes from the reference solution.
    const std::string shown = underTest ? relative : "labs/solutions/" + program.labFolder + "/" + program.studentFile;
    return {sandbox::sourceRoot() + "/" + shown, shown};
}

const StudentBuild& compileStudentProgram(const StudentProgram& program) {
    static std::map<std::string, StudentBuild> builds;
    const StudentFile file = studentCppFile(program);
    const std::string key = file.path + "\n" + program.probe;
    if (auto it = builds.find(key); it != builds.end()) return it->second;
    StudentBuild& build = builds[key];
    if (!fs::is_regular_file(file.path)) {
        build.messages = file.shownAs + ": no such file: lab " + std::to_string(program.lab) + " needs your " +
                         program.studentFile + " there";
        return build;
    }
    const std::string root = sandbox::sourceRoot();
    const std::string probe = root + "/" + program.probe;
    const std::string executable =
        scratchFolder() + "/" + fs::path(program.probe).stem().string() + "-" + std::to_string(builds.size());
    std::vector<std::string> args = {SANDBOX_CXX_COMPILER, kStandard, kOptimisation,
                                     "-I" + root + "/labs/" + program.labFolder};
    for (const std::string& dir : splitList(SANDBOX_GLM_INCLUDE_DIRS)) args.insert(args.end(), {"-isystem", dir});
    args.insert(args.end(), {probe, file.path, "-o", executable});
    sandbox::ProcessOptions options;
    options.timeoutSeconds = kCompileSeconds;
    const sandbox::ProcessResult result = sandbox::runProcess(args, options);
    if (result.exited && result.exitCode == 0) {
        build.built = true;
        build.executable = executable;
        return build;
    }
    // The student's file as the student knows it; the project's files (the probe, the lab's
    // header) root-relative.
    const std::string messages = renamePaths(result.err + result.out, {{file.path, file.shownAs}, {root + "/", ""}});
    build.messages = "your " + file.shownAs + " does not compile";
    if (!result.exited) build.messages += " (the compiler " + result.describe(kCompileSeconds) + ")";
    build.messages += ":\n" + shortened(messages);
    return build;
}

bool buildBeforeTests(const StudentProgram& program) {
    ::testing::AddGlobalTestEnvironment(new BuildEnvironment(program));
    return true;
}

StudentRun runStudentProgram(const StudentBuild& build, const std::string& input) {
    StudentRun run;
    if (!build.built) {
        run.failure = "was not built: " + build.messages;
        return run;
    }
    static int runs = 0;
    const std::string base = scratchFolder() + "/run" + std::to_string(runs++);
    const std::string inputPath = base + ".in", outputPath = base + ".out";
    std::ofstream(inputPath, std::ios::binary) << input;
    sandbox::ProcessOptions options;
    options.timeoutSeconds = secondsForARun();
    const sandbox::ProcessResult result = sandbox::runProcess({build.executable, inputPath, outputPath}, options);
    std::string output = readWholeFile(outputPath);
    std::error_code ignored;
    fs::remove(inputPath, ignored);
    fs::remove(outputPath, ignored);

    const std::string endLine = std::string(probe::kProbeEndLine) + "\n";
    const std::string threw = probe::kProbeThrewPrefix;
    const std::string badInput = std::string(probe::kProbeBadInputLine) + "\n";
    const bool ended = output.size() >= endLine.size() &&
                       output.compare(output.size() - endLine.size(), endLine.size(), endLine) == 0;
    if (result.timedOut || !result.exited) {
        run.failure = result.describe(options.timeoutSeconds);
    } else if (result.exitCode == probe::kProbeExitThrew) {
        const std::size_t at = output.rfind(threw);
        std::string what = at == std::string::npos ? "" : output.substr(at + threw.size());
        while (!what.empty() && what.back() == '\n') what.pop_back();
        run.failure = "threw an exception: " + what;
    } else if (result.exitCode == probe::kProbeExitBadInput && output == badInput) {
        throw std::logic_error("the grader's probe " + build.executable +
                               " could not read its input (a bug of the grader)");
    } else if (result.exitCode != 0) {
        run.failure = "stopped the program (exit code " + std::to_string(result.exitCode) + ")";
    } else if (!ended) {
        run.failure = "stopped the program before returning";
    } else {
        output.resize(output.size() - endLine.size());
        run.output = output;
    }
    return run;
}

}  // namespace grading
