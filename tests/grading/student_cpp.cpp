#include "student_cpp.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "../graded/probes/probe_protocol.h"
#include "containment.h"
#include "core/paths.h"
#include "harness.h"
#include "process/process.h"
#include "submission_text.h"

#if !defined(SANDBOX_CXX_COMPILER) || !defined(SANDBOX_GLM_INCLUDE_DIRS)
#error "tests/CMakeLists.txt gives the grader SANDBOX_CXX_COMPILER and SANDBOX_GLM_INCLUDE_DIRS"
#endif

namespace fs = std::filesystem;

namespace grading {
namespace {

constexpr const char* kStandard = "-std=c++17";
constexpr const char* kOptimisation = "-O1";
// A compiler that takes longer than this is stuck (template recursion, say).
constexpr double kCompileSeconds = 120.0;  // of CPU time
// The wall-clock backstop of a compile: this many times its CPU limit.
constexpr double kWallBackstopFactor = 3.0;
// What a compiler or a probe may use: memory (address space), the largest file it writes.
constexpr std::uint64_t kCompileMemoryBytes = 4096 * kMiB;
constexpr std::uint64_t kCompileFileBytes = 512 * kMiB;
constexpr std::uint64_t kProgramFileBytes = 64 * kMiB;
// Above the probe's own limit (probe_main.h), which turns a runaway allocation into bad_alloc.
constexpr std::uint64_t kProgramMemoryBytes = 6144 * kMiB;
// RLIMIT_NPROC counts every process of the jail's user on the machine, including jails of this
// grader that have ended but are not yet reaped: at 64, a fresh clone's CI saw "bwrap: Can't fork
// for pid 1" late in a lab with many probe runs. Still a bound on a fork bomb.
constexpr std::uint64_t kStudentProcesses = 256;
// The probe's answer for the largest meshes is a few MiB; more is not an answer.
constexpr std::size_t kMaxOutputFileBytes = std::size_t(64) << 20;

// Where a program's framework files are (StudentProgram::framework), and their folder in a build.
constexpr const char* kFrameworkRoot = "common";
constexpr const char* kFrameworkFolder = "framework";

// How many more times a probe run whose jail seems not to have started is tried.
constexpr int kJailRetries = 2;

// Lists (directories, object files) joined with kListSeparator by tests/CMakeLists.txt.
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

// The probe's output file as the probe left it: a link it put there (to a file of the
// grader's, say), or anything but a plain file of a sane size, reads as nothing.
std::string readOutputFile(const std::string& path) {
    const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return "";
    struct stat st{};
    std::string text;
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && std::size_t(st.st_size) <= kMaxOutputFileBytes) {
        text.resize(std::size_t(st.st_size));
        const ssize_t n = pread(fd, text.data(), text.size(), 0);
        text.resize(n > 0 ? std::size_t(n) : 0);
    }
    close(fd);
    return text;
}

std::string shortened(std::string text) {
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return cutSubmissionText(text);
}

// A fresh folder for one jailed step, in this process's scratch folder.
std::string freshFolder(const std::string& kind) {
    static int count = 0;
    const std::string dir = scratchFolder() + "/" + kind + std::to_string(count++);
    fs::create_directories(dir);
    return dir;
}

Jail studentJail(const std::string& workDir, double seconds, std::uint64_t memory, std::uint64_t fileBytes) {
    Jail j;
    j.role = Role::StudentCpp;
    j.writable = {workDir};
    j.workDir = workDir;
    j.limits.cpuSeconds = seconds;
    j.limits.memoryBytes = memory;
    j.limits.fileBytes = fileBytes;
    j.limits.processes = kStudentProcesses;
    return j;
}

// Lines with backslash-newlines spliced, as the preprocessor sees them, each with the line of
// the file it starts on.
std::vector<std::pair<int, std::string>> splicedLines(const std::string& text) {
    std::vector<std::pair<int, std::string>> lines{{1, ""}};
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
            ++i, ++line;
        } else if (text[i] == '\n') {
            lines.push_back({++line, ""});
        } else {
            lines.back().second += text[i];
        }
    }
    return lines;
}

// An #include of the student's file that reaches outside the lab's headers and the system's
// (and glm's): "file:line: ..." for the student, or "" when there is none. The jail would stop
// it anyway; this says why, in the student's terms.
std::string refusedInclude(const std::string& text, const std::string& shownAs, const std::string& labDir,
                           const std::string& frameworkDir) {
    // # or the digraph %:, comments allowed before "include"; GCC's #include_next and #import
    // read a file as #include does.
    static const std::regex directive(R"(^\s*(#|%:)\s*(/\*.*?\*/\s*)*(include|include_next|import)\b\s*(.*)$)");
    static const std::regex argument(R"(^(["<])([^">]*)[">]\s*(//.*|/\*.*)?$)");
    for (const auto& [line, content] : splicedLines(text)) {
        std::smatch d, a;
        if (!std::regex_match(content, d, directive)) continue;
        const std::string where = shownAs + ":" + std::to_string(line) + ": #" + d[3].str() + " " + d[4].str();
        const std::string arg = d[4];
        if (!std::regex_match(arg, a, argument))
            return where + ": write #include \"header.h\" or #include <header>, a name, not a macro";
        const fs::path name(a[2].str());
        if (sandbox::nameLeavesFolder(name.string()))
            return where + " leaves your file's folder: include the lab's headers by their name "
                           "(\"vertex_normals.h\") and the system's and glm's with <...>";
        if (a[1] == "\"" && !fs::is_regular_file(fs::path(labDir) / name) &&
            !fs::is_regular_file(fs::path(frameworkDir) / name))
            return where + ": no such header in your file's folder (a quoted #include names a header of "
                           "the lab's folder or one the lab's headers include; the system's and glm's take <...>)";
    }
    return "";
}

// Copies of what a build needs and nothing else of the project: the student's file and the
// lab's headers in lab/, the probe and its headers in probe/, the framework files the program
// lists in framework/ (as they are below common/).
void copyBuildInputs(const StudentProgram& program, const StudentFile& file, const std::string& dir) {
    const std::string root = sandbox::sourceRoot();
    fs::create_directories(dir + "/lab");
    fs::create_directories(dir + "/probe");
    for (const auto& entry : fs::directory_iterator(root + "/labs/" + program.labFolder))
        if (entry.is_regular_file() && entry.path().extension() == ".h")
            fs::copy_file(entry.path(), dir + "/lab/" + entry.path().filename().string());
    fs::copy_file(file.path, dir + "/lab/" + program.studentFile);
    const fs::path probe = root + "/" + program.probe;
    for (const auto& entry : fs::directory_iterator(probe.parent_path()))
        if (entry.is_regular_file() && (entry.path().extension() == ".h" || entry.path() == probe))
            fs::copy_file(entry.path(), dir + "/probe/" + entry.path().filename().string());
    for (const std::string& file : program.framework) {
        const fs::path target = fs::path(dir) / kFrameworkFolder / fs::path(file).lexically_relative(kFrameworkRoot);
        fs::create_directories(target.parent_path());
        fs::copy_file(root + "/" + file, target);
    }
}

// The object file the build made of our source `source` (its name: <file>.o), copied into the
// build folder `dir`, or `source` itself when the build made none: compiling only the
// student's file saves about half a second per source at grading time.
std::string prebuiltOrSource(const std::string& source, const std::string& dir) {
    const std::string objectName = fs::path(source).filename().string() + ".o";
    for (const std::string& object : splitList(SANDBOX_PROBE_OBJECTS)) {
        if (fs::path(object).filename() != objectName || !fs::is_regular_file(object)) continue;
        const std::string copy = dir + "/probe/" + objectName;
        fs::copy_file(object, copy, fs::copy_options::overwrite_existing);
        return copy;
    }
    return source;
}

// Programs that timed out, and the test they did it in.
std::map<std::string, std::string>& timedOutPrograms() {
    static std::map<std::string, std::string> programs;
    return programs;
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
    const Config& c = config();
    const bool inSubmission = !c.submission.empty() && file.path.rfind(c.submission + "/", 0) == 0;
    const std::string link = linkRefusal(inSubmission ? c.submission : sandbox::sourceRoot(), file.path, file.shownAs);
    if (!link.empty()) {
        build.messages = link;
        return build;
    }
    if (!fs::is_regular_file(file.path)) {
        build.messages = file.shownAs + ": no such file: lab " + std::to_string(program.lab) + " needs your " +
                         program.studentFile + " there";
        return build;
    }
    const std::string dir = freshFolder("build");
    copyBuildInputs(program, file, dir);
    const std::string frameworkDir = dir + "/" + kFrameworkFolder;
    const std::string refused = refusedInclude(sandbox::readTextFile(file.path), file.shownAs, dir + "/lab", frameworkDir);
    if (!refused.empty()) {
        build.messages = "your " + file.shownAs + " cannot be built:\n" + refused;
        return build;
    }
    const std::string executable = dir + "/" + fs::path(program.probe).stem().string();
    std::vector<std::string> args = {SANDBOX_CXX_COMPILER, kStandard, kOptimisation, "-I" + dir + "/lab",
                                     "-I" + frameworkDir};
    for (const std::string& include : splitList(SANDBOX_GLM_INCLUDE_DIRS)) args.insert(args.end(), {"-isystem", include});
    args.push_back(dir + "/lab/" + program.studentFile);
    // Our own sources (the probe, framework files) as the build compiled them, where it did.
    std::vector<std::string> ours = {dir + "/probe/" + fs::path(program.probe).filename().string()};
    for (const std::string& framework : program.framework)
        if (fs::path(framework).extension() == ".cpp")
            ours.push_back((fs::path(frameworkDir) / fs::path(framework).lexically_relative(kFrameworkRoot)).string());
    for (const std::string& source : ours) args.push_back(prebuiltOrSource(source, dir));
    args.insert(args.end(), {"-o", executable});
    sandbox::ProcessOptions options;
    // The limit is CPU time, which a busy machine does not change; the wall clock a backstop.
    options.timeoutSeconds = kCompileSeconds * kWallBackstopFactor;
    const Jail compileJail = studentJail(dir, kCompileSeconds, kCompileMemoryBytes, kCompileFileBytes);
    const Jailed jailed = jail(args, compileJail, options);
    sandbox::ProcessResult result = sandbox::runProcess(jailed.argv, jailed.options);
    if (killedFromOutside(result, jailed)) result = sandbox::runProcess(jailed.argv, jailed.options);
    if (result.exited && result.exitCode == 0) {
        build.built = true;
        build.executable = executable;
        return build;
    }
    // The student's file as the student knows it; the probe and the lab's headers by their
    // names in the repository.
    const std::string messages =
        renamePaths(result.err + result.out, {{dir + "/lab/" + program.studentFile, file.shownAs},
                                              {dir + "/lab/", "labs/" + program.labFolder + "/"},
                                              {frameworkDir + "/", std::string(kFrameworkRoot) + "/"},
                                              {dir + "/probe/", fs::path(program.probe).parent_path().string() + "/"}});
    build.messages = "your " + file.shownAs + " does not compile";
    if (!result.exited)
        build.messages += " (the compiler " + describeJailedEnd(result, jailed, options.timeoutSeconds) + ")";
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
    if (auto it = timedOutPrograms().find(build.executable); it != timedOutPrograms().end()) {
        run.failure = "timed out earlier (in " + it->second + "), so this test did not run it again";
        noteAfterTimeOut();
        return run;
    }
    const std::string dir = freshFolder("run");
    const std::string inputPath = dir + "/input", outputPath = dir + "/output";
    std::ofstream(inputPath, std::ios::binary) << input;
    sandbox::ProcessOptions options;
    options.timeoutSeconds = secondsForStudentCode();
    Jail j = studentJail(dir, options.timeoutSeconds, kProgramMemoryBytes, kProgramFileBytes);
    j.readOnly = {fs::path(build.executable).parent_path().string()};
    const Jailed jailed = jail({build.executable, inputPath, outputPath}, j, options);
    sandbox::ProcessResult result = sandbox::runProcess(jailed.argv, jailed.options);
    // Exit code 1 with no output: the jail itself may have failed to start (bwrap could not
    // fork at the process limit, kStudentProcesses); the probe is deterministic, so run it
    // again before blaming the student.
    // A SIGKILL from outside it (the machine, not the student) is not the probe's either.
    for (int retry = 0; retry < kJailRetries && ((result.exited && result.exitCode == 1 &&
                                                  readOutputFile(outputPath).empty()) ||
                                                 killedFromOutside(result, jailed));
         ++retry)
        result = sandbox::runProcess(jailed.argv, jailed.options);
    std::string output = readOutputFile(outputPath);
    std::error_code ignored;
    fs::remove_all(dir, ignored);

    const std::string endLine = std::string(probe::kProbeEndLine) + "\n";
    const std::string threw = probe::kProbeThrewPrefix;
    const std::string badInput = std::string(probe::kProbeBadInputLine) + "\n";
    const bool ended = output.size() >= endLine.size() &&
                       output.compare(output.size() - endLine.size(), endLine.size(), endLine) == 0;
    if (result.timedOut) {
        timedOutPrograms().emplace(build.executable, currentTestName());
        noteTimedOut();
        run.failure = result.describe(options.timeoutSeconds);
    } else if (!result.exited) {
        run.failure = describeJailedEnd(result, jailed, options.timeoutSeconds);
    } else if (result.exitCode == probe::kProbeExitThrew) {
        const std::size_t at = output.rfind(threw);
        std::string what = at == std::string::npos ? "" : output.substr(at + threw.size());
        while (!what.empty() && what.back() == '\n') what.pop_back();
        run.failure = "threw an exception: " + cutSubmissionText(what);
    } else if (result.exitCode == probe::kProbeExitBadInput && output == badInput) {
        throw std::logic_error("the grader's probe " + build.executable +
                               " could not read its input (a bug of the grader)");
    } else if (result.exitCode != 0) {
        run.failure = "stopped the program (exit code " + std::to_string(result.exitCode) + ")";
        // The probe sends the student's own printing to /dev/null: what is left is the jail's.
        if (const std::string said = result.err.substr(0, result.err.find('\n')); !said.empty())
            run.failure += " [" + said + "]";
    } else if (!ended) {
        run.failure = "stopped the program before returning";
    } else {
        output.resize(output.size() - endLine.size());
        run.output = output;
    }
    return run;
}

}  // namespace grading
