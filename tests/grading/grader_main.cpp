// The grader. The parent runs each lab's graded tests in a child process (this same program
// with --child) under a time limit, reads what the child reported test by test, and writes
// the table, results.json, junit.xml and report.html. A crash or a hang in a student's code
// costs only the test that was running: the parent starts a new child for the tests left.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <set>
#include <stdexcept>

#include "app/lab_registry.h"
#include "core/error.h"
#include "containment.h"
#include "context/context.h"
#include "core/paths.h"
#include "diagnosis.h"
#include "gl_worker.h"
#include "harness.h"
#include "process/process.h"
#include "registry.h"
#include "renderer_note.h"
#include "report_text.h"
#include "results.h"
#include "submission_text.h"

namespace fs = std::filesystem;
using namespace grading;

namespace {

constexpr double kDefaultTestSeconds = 30.0;
// Start-up and context creation of a child, on top of its tests' time.
constexpr double kChildStartSeconds = 30.0;
// What the parent keeps of a child's report (its tests' messages are cut before it).
constexpr std::size_t kChildReportBytes = std::size_t(256) << 20;
constexpr int kExitGraderFailed = 1;

struct Arguments {
    std::vector<int> labs;
    std::string submission, out = "out/grade", gl, recordReferences, notes;
    bool solution = false, brief = false, publicOnly = false, child = false;
    double testSeconds = kDefaultTestSeconds;
};

std::string labName(int lab) {
    char prefix[8];
    std::snprintf(prefix, sizeof prefix, "%02d_", lab);
    for (const std::string& name : sandbox::registeredLabs())
        if (name.rfind(prefix, 0) == 0) return name;
    return "lab " + std::to_string(lab);
}

Arguments parseArguments(int argc, char** argv) {
    Arguments a;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw sandbox::UsageError(arg + ": needs a value");
            return argv[++i];
        };
        if (arg == "--lab") {
            const std::string v = value();
            const int n = std::atoi(v.c_str());
            const auto labs = gradedLabs();
            if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos ||
                std::find(labs.begin(), labs.end(), n) == labs.end()) {
                std::string known;
                for (int l : labs) known += (known.empty() ? "" : ", ") + std::to_string(l);
                throw sandbox::UsageError("--lab " + v + ": no graded lab with that number (graded labs: " + known + ")");
            }
            a.labs.push_back(n);
        } else if (arg == "--submission") {
            a.submission = fs::absolute(value()).lexically_normal().string();
            if (!fs::is_directory(a.submission)) throw sandbox::UsageError("--submission " + a.submission + ": no such folder");
        } else if (arg == "--solution") a.solution = true;
        else if (arg == "--out") a.out = value();
        else if (arg == "--notes") {
            a.notes = value();
            if (!fs::is_regular_file(a.notes)) throw sandbox::UsageError("--notes " + a.notes + ": no such file");
        }
        else if (arg == "--gl") a.gl = value();
        else if (arg == "--brief") a.brief = true;
        else if (arg == "--public") a.publicOnly = true;
        else if (arg == "--record-references") a.recordReferences = fs::absolute(value()).string();
        else if (arg == "--test-timeout") a.testSeconds = std::atof(value().c_str());
        else if (arg == "--child") a.child = true;
        else if (arg.rfind("--gtest_", 0) == 0) continue;  // for the child's GoogleTest
        else throw sandbox::UsageError(arg + ": unknown option (grader [--lab N]... [--submission DIR] [--solution] [--out DIR] [--gl B] [--brief] [--public] [--test-timeout S] [--notes FILE] [--record-references DIR])");
    }
    if (a.solution && !a.submission.empty()) throw sandbox::UsageError("--solution and --submission: give one or the other");
    if (a.solution && !haveReferenceSolutions())
        throw sandbox::UsageError("--solution: the reference solutions are not in the handout (shaders/solutions/ "
                                  "is missing); grade your own work with ./sandbox check N");
    if (!a.recordReferences.empty() && !a.solution) throw sandbox::UsageError("--record-references needs --solution");
    if (a.testSeconds <= 0) throw sandbox::UsageError("--test-timeout: expected seconds > 0");
    if (a.labs.empty()) a.labs = gradedLabs();
    return a;
}

// ---- child: runs one lab's tests and reports each as it ends ----

class ReportingListener : public ::testing::EmptyTestEventListener {
public:
    // `fd`: the child's report, the parent's pipe (close-on-exec: no jailed program holds it).
    ReportingListener(int fd, double testSeconds) : file_(fdopen(fd, "w")), seconds_(testSeconds) {}
    ~ReportingListener() override {
        if (file_) std::fclose(file_);
    }
    // The GL this child draws the reference with; its GL worker draws the student's with the
    // same ($SANDBOX_GL). Reported once, after the worker's environment made the context.
    void OnEnvironmentsSetUpEnd(const ::testing::UnitTest&) override {
        try {
            glContext();
            const sandbox::GLInfo info = sandbox::queryGLInfo();
            write(rendererReportLine(rendererName(info.renderer, info.version)));
        } catch (const std::exception&) {
            // No context: the tests that need one say why.
        }
    }
    void OnTestStart(const ::testing::TestInfo& info) override {
        currentImages().clear();
        currentPlots().clear();
        clearWallClock();
        messages_.clear();
        write(startLine(infoOf(info)));
        // The default action of SIGALRM ends the process: a hang becomes "timed out".
        alarm(static_cast<unsigned>(std::max(1.0, seconds_)));
    }
    void OnTestPartResult(const ::testing::TestPartResult& part) override {
        if (part.failed()) messages_ += (messages_.empty() ? "" : "\n") + cleanMessage(part.summary());
    }
    void OnTestEnd(const ::testing::TestInfo& info) override {
        alarm(0);
        TestResult r;
        r.test = infoOf(info);
        r.passed = info.result()->Passed();
        r.message = cutSubmissionText(messages_);  // each part holds a submission's text, maybe several
        for (const auto& i : currentImages()) r.images.push_back({i.label, i.expected, i.yours, i.diff, i.differing});
        r.plots = currentPlots();
        r.wallClock = r.passed ? WallClock::None : currentTestWallClock();
        write(endLine(r));
    }

private:
    static GradedTestInfo infoOf(const ::testing::TestInfo& info) {
        return {info.test_suite_name(), info.name(), 0, 0};
    }
    // The student reads the feedback, not GoogleTest's wrapping of it: an exception thrown in
    // a test (a shader that does not compile) reads as its message, EXPECT_TRUE of an
    // AssertionResult as the result's message, ADD_FAILURE() without its "Failed".
    static std::string cleanMessage(std::string s) {
        const std::string prefix = "C++ exception with description \"", suffix = "\" thrown in the test body.";
        if (s.rfind(prefix, 0) == 0 && s.size() > prefix.size() + suffix.size() &&
            s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
            s = s.substr(prefix.size(), s.size() - prefix.size() - suffix.size());
        const std::string valueOf = "Value of: ", actual = "\n  Actual: false (", expected = ")\nExpected: true";
        const size_t open = s.find(actual), close = s.rfind(expected);
        if (s.rfind(valueOf, 0) == 0 && open != std::string::npos && close != std::string::npos && close > open)
            s = s.substr(open + actual.size(), close - open - actual.size()) + s.substr(close + expected.size());
        const std::string failed = "Failed\n";  // ADD_FAILURE() and FAIL()
        if (s.rfind(failed, 0) == 0) s.erase(0, failed.size());
        const size_t first = s.find_first_not_of('\n'), last = s.find_last_not_of('\n');
        return first == std::string::npos ? "" : s.substr(first, last - first + 1);
    }
    void write(const std::string& line) {
        if (!file_) return;
        std::fputs(line.c_str(), file_);
        std::fflush(file_);
    }
    std::FILE* file_;
    double seconds_;
    std::string messages_;
};

int runChild(int argc, char** argv, const Arguments& a) {
    // The report goes to the parent on the stdout it gave this process, kept for the report
    // alone; whatever else prints goes to stderr.
    const int report = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    if (report < 0 || dup2(STDERR_FILENO, STDOUT_FILENO) < 0) throw std::runtime_error("cannot keep the report's pipe");
    // What a student's code started and left comes to this process, which reaps it (containment.cpp).
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    registerWithGoogleTest();
    ::testing::InitGoogleTest(&argc, argv);
    setConfig({a.labs.front(), a.submission, a.solution, a.out, a.recordReferences});
    startWorkerBeforeTests();
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new ReportingListener(report, a.testSeconds));
    // The parent reads the reported results; exit code 0 says only that the child got to its end.
    [[maybe_unused]] const int failed = RUN_ALL_TESTS();
    return 0;
}

// ---- parent ----

// The child's own alarm (SIGALRM) and the parent's overall limit both read as a time-out.
std::string describeEnd(const sandbox::ProcessResult& p, double testSeconds) {
    if (p.timedOut || (!p.exited && p.signal == SIGALRM)) {
        std::ostringstream s;
        s << "timed out after " << testSeconds << " s";
        return s.str();
    }
    if (!p.exited && p.signal == SIGKILL) return "was stopped from outside (signal 9: the machine ran out of memory, or another program killed it)";
    if (!p.exited) return "crashed (signal " + std::to_string(p.signal) + ")";
    return "stopped with exit code " + std::to_string(p.exitCode);
}

// A wall-clock time-out (the child's alarm, the parent's limit), or a SIGKILL that the grader
// did not send (the machine out of memory): not a crash of the student's code.
bool endedByWallClockOrOutside(const sandbox::ProcessResult& p) {
    return p.timedOut || (!p.exited && (p.signal == SIGALRM || p.signal == SIGKILL));
}

// "the machine's load: 6.1 on 2 cores", for a time-out's message.
std::string machineLoad() {
    double load[1] = {0};
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "the machine's load: ";
    if (getloadavg(load, 1) == 1) s << load[0];
    else s << "unknown";
    s << " on " << sysconf(_SC_NPROCESSORS_ONLN) << " cores";
    return s.str();
}

struct ChildRun {
    ChildReport report;
    sandbox::ProcessResult process;
};

// One child process on `tests` of `lab`: what it reported, through its stdout (a pipe of this
// process's that no jailed program holds), and how it ended.
ChildRun runChildOn(int lab, const std::vector<GradedTestInfo>& tests, const Arguments& a, const std::string& self) {
    std::string filter;
    for (const auto& t : tests) filter += (filter.empty() ? "" : ":") + t.fullName();
    std::vector<std::string> args = {self, "--child", "--lab", std::to_string(lab), "--out",
                                     fs::absolute(a.out).string(), "--test-timeout", std::to_string(a.testSeconds),
                                     "--gtest_filter=" + filter};
    if (!a.submission.empty()) args.insert(args.end(), {"--submission", a.submission});
    if (a.solution) args.push_back("--solution");
    if (!a.recordReferences.empty()) args.insert(args.end(), {"--record-references", a.recordReferences});
    sandbox::ProcessOptions options;
    options.timeoutSeconds = kChildStartSeconds + a.testSeconds * double(tests.size());
    options.maxOutputBytes = kChildReportBytes;
    if (!a.gl.empty()) options.setEnv["SANDBOX_GL"] = a.gl;
    ChildRun run;
    run.process = sandbox::runProcess(args, options);
    endJailedProcesses();  // whatever the child's jails left
    run.report = parseChildReport(run.process.out);
    return run;
}

// The test that started and did not end: the one that crashed or hung ("" when none).
std::string unfinished(const ChildReport& report, const std::map<std::string, TestResult>& done) {
    std::string culprit;
    for (const std::string& s : report.started)
        if (!done.count(s)) culprit = s;
    return culprit;
}

// The lab's graded tests; with --public (a student's check) only the public ones.
std::vector<GradedTestInfo> testsToRun(int lab, const Arguments& a) {
    std::vector<GradedTestInfo> tests;
    for (const GradedTestInfo& t : gradedTestsOfLab(lab))
        if (!a.publicOnly || t.visibility == Visibility::Public) tests.push_back(t);
    return tests;
}

// Those of `files` (root-relative) that the folder `submission` lacks.
std::vector<std::string> missingFiles(const std::string& submission, const std::vector<std::string>& files) {
    std::vector<std::string> missing;
    for (const std::string& f : files) {
        std::error_code ec;
        if (!fs::is_regular_file(fs::path(submission) / f, ec)) missing.push_back(f);
    }
    return missing;
}

using Results = std::map<std::string, TestResult>;  // by full name

// The tests of a run that the wall clock (or a kill from outside) ended, and those that did not
// run because student code had timed out in an earlier test.
struct WallClockEnds {
    std::vector<GradedTestInfo> timedOut, afterTimeOut;
};

// Runs `remaining` in children until each has a result in `done`: a child that crashes or
// hangs costs the test it was in, and the tests after it run in a new child. `renderer`, when
// given, gets the GL a child reported drawing with.
WallClockEnds runTests(int lab, std::vector<GradedTestInfo> remaining, const Arguments& a, const std::string& self,
                       Results& done, std::string* renderer = nullptr) {
    WallClockEnds ends;
    const auto note = [&](const std::string& name, WallClock how) {
        for (const auto& t : remaining)
            if (t.fullName() == name) (how == WallClock::TimedOut ? ends.timedOut : ends.afterTimeOut).push_back(t);
    };
    while (!remaining.empty()) {
        const ChildRun run = runChildOn(lab, remaining, a, self);
        const sandbox::ProcessResult& p = run.process;
        if (renderer && !run.report.renderer.empty()) *renderer = run.report.renderer;
        for (const TestResult& r : run.report.finished) {
            done[r.test.fullName()] = r;
            if (r.wallClock != WallClock::None) note(r.test.fullName(), r.wallClock);
        }
        // The test that started and never ended is the one that crashed or hung.
        const std::string culprit = unfinished(run.report, done);
        if (!culprit.empty()) {
            done[culprit].message = "your code " + describeEnd(p, a.testSeconds) + " during this test";
            if (endedByWallClockOrOutside(p)) {
                done[culprit].wallClock = WallClock::TimedOut;
                note(culprit, WallClock::TimedOut);
            }
        } else if (run.report.finished.empty()) {
            // Nothing ran at all: the child could not start (no GL context, say).
            const std::string why = "the grader could not run this lab's tests (" + describeEnd(p, a.testSeconds) +
                                    "): " + cutSubmissionText(p.err);
            for (const auto& t : remaining) done[t.fullName()] = TestResult{t, false, why, {}};
        }
        std::vector<GradedTestInfo> next;
        for (const auto& t : remaining)
            if (!done.count(t.fullName())) next.push_back(t);
        if (next.size() == remaining.size()) break;  // no progress: give up on the rest
        remaining = next;
    }
    return ends;
}

// A busy machine (other graders, a class graded in parallel) must not cost points: each test
// the wall clock ended runs once more alone. Where it then ends in time, the clock was at
// fault, and the tests skipped after it ("timed out earlier") run again, together, once. A
// test that times out alone too truly hangs: its result stands, with the machine's load named,
// and so do the rest, so that a hang costs its lab its time limit about twice, not once a test.
void retryWallClockEnds(int lab, const WallClockEnds& ends, const Arguments& a, const std::string& self,
                        Results& done) {
    bool clockAtFault = false;
    for (const GradedTestInfo& t : ends.timedOut) {
        Results alone;
        runTests(lab, {t}, a, self, alone);
        TestResult& r = alone[t.fullName()];
        if (r.passed || r.wallClock == WallClock::None) {
            done[t.fullName()] = r;
            clockAtFault = true;
            continue;
        }
        done[t.fullName()].message += "\n(the same when run again alone; " + machineLoad() + ")";
        return;
    }
    if (clockAtFault && !ends.afterTimeOut.empty()) runTests(lab, ends.afterTimeOut, a, self, done);
}

// `nothingSubmitted`: the submission has none of the lab's student files, so the lab is not
// run and every test says what to upload.
LabResult gradeLab(int lab, const Arguments& a, const std::string& self, bool nothingSubmitted) {
    LabResult result{lab, labName(lab), {}};
    std::vector<GradedTestInfo> remaining = testsToRun(lab, a);
    if (nothingSubmitted) {
        std::string files;
        for (const std::string& f : sandbox::studentFilesOfLab(result.labName)) files += "\n  " + f;
        for (const auto& t : remaining)
            result.tests.push_back(TestResult{t, false, "not graded: the submission has no file of " + result.labName + "; submit" + files, {}});
        return result;
    }
    std::map<std::string, TestResult> done;
    retryWallClockEnds(lab, runTests(lab, remaining, a, self, done, &result.renderer), a, self, done);
    for (const GradedTestInfo& t : testsToRun(lab, a)) {
        TestResult r = done.count(t.fullName()) ? done[t.fullName()] : TestResult{t, false, "not run", {}};
        r.test = t;
        result.tests.push_back(r);
    }
    return result;
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out) throw sandbox::FileError(path + ": cannot write");
}

// The renderer RENDERER.txt names beside a handout's reference images; "" when it is not there.
std::string shippedReferenceRenderer() {
    const std::string file = referenceImageFolder() + "/" + kRendererFileName;
    return sandbox::fileExists(file) ? rendererOfReferenceText(sandbox::readTextFile(file)) : "";
}

// dropped-user: what student code must not read is made unreadable to its users.
void protectGraderFiles(const Arguments& a, const std::string& self) {
    const std::string root = sandbox::sourceRoot();
    grading::protectSecrets({root + "/shaders/solutions", root + "/labs/solutions", root + "/tests", root + "/.git",
                             fs::path(self).parent_path().parent_path().string(), fs::absolute(a.out).string()});
}

// The run's scratch folder: every child's is made in it, and it goes when the run ends.
class RunScratch {
public:
    RunScratch() : path_(makeScratchFolder()) { setenv(kRunScratchVariable, path_.c_str(), 1); }
    ~RunScratch() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }

private:
    std::string path_;
};

int runParent(const Arguments& a, const std::string& self) {
    const auto start = std::chrono::steady_clock::now();
    const RunScratch scratch;
    fs::create_directories(a.out + "/images");
    const Containment level = containment();
    jailUid(Role::GlWorker);  // leases this run's users; the children inherit them
    protectGraderFiles(a, self);
    std::vector<LabResult> labs;
    RunSummary run;
    run.nothingSubmitted = !a.submission.empty();
    for (int lab : a.labs) {
        // Several labs take a while: say which one is being graded (stderr: the table is stdout).
        if (a.labs.size() > 1)
            std::cerr << "grading " << labName(lab) << " (" << labs.size() + 1 << "/" << a.labs.size() << ")\n";
        const std::vector<std::string> files = sandbox::studentFilesOfLab(labName(lab));
        const std::vector<std::string> missing = a.submission.empty() ? std::vector<std::string>() : missingFiles(a.submission, files);
        const bool nothingOfLab = !a.submission.empty() && missing.size() == files.size();
        labs.push_back(gradeLab(lab, a, self, nothingOfLab));
        run.missing.insert(run.missing.end(), missing.begin(), missing.end());
        run.nothingSubmitted = run.nothingSubmitted && nothingOfLab;
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.containment = containmentName(level);
    run.containmentText = describeContainment(level);
    run.outDir = a.out;
    if (!a.notes.empty()) {
        // The notes name the submission's files: a submission text, cut as one.
        std::ifstream in(a.notes);
        std::istringstream notes(cutSubmissionText(std::string(std::istreambuf_iterator<char>(in), {})));
        for (std::string line; std::getline(notes, line);)
            if (!line.empty()) run.notes.push_back(line);
    }
    endJailedProcesses();
    // The instructor's reference is rendered now, by the children's own GL; a handout's was not.
    const bool referenceRenderedNow = haveReferenceSolutions();
    std::string drew;
    for (const LabResult& lab : labs)
        if (drew.empty()) drew = lab.renderer;
    const std::string reference = referenceRenderedNow ? drew : shippedReferenceRenderer();
    for (LabResult& lab : labs) noteDriverDifference(lab, lab.renderer, reference);
    printTable(std::cout, labs, a.brief);
    const std::string output = runOutput(labs, run);
    if (output.find('\n') != std::string::npos)
        std::cout << "\n" << terminalText(output.substr(output.find('\n') + 1)) << "\n";
    std::cout << "\ncontainment: " << run.containmentText << "\n";
    std::cout << terminalText(rendererLine(drew, reference, referenceRenderedNow)) << "\n";
    writeFile(a.out + "/results.json", gradescopeJson(labs, run));
    writeFile(a.out + "/prairielearn.json", prairielearnJson(labs, run));
    writeFile(a.out + "/classroom.json", classroomJson(labs, run));
    writeFile(a.out + "/junit.xml", junitXml(labs));
    writeFile(a.out + "/report.html", htmlReport(labs));
    std::cout << "\nwrote " << a.out << "/results.json (Gradescope), prairielearn.json, classroom.json, junit.xml, "
              << "report.html (" << std::fixed << std::setprecision(1) << run.seconds << " s)\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        for (const std::string& test : diagnosesWithoutPublicTest())
            throw std::logic_error("a diagnosis names " + test + ", which is not a public graded test");
        const Arguments a = parseArguments(argc, argv);
        if (a.child) return runChild(argc, argv, a);
        return runParent(a, fs::canonical("/proc/self/exe").string());
    } catch (const sandbox::Error& e) {
        std::cerr << "grader: " << terminalText(e.what()) << "\n";
        return int(e.code());
    } catch (const std::exception& e) {
        std::cerr << "grader: " << terminalText(e.what()) << "\n";
        return kExitGraderFailed;
    }
}
