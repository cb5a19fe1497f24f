#include "app/check_runner.h"

#include <chrono>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "process/process.h"

namespace sandbox {
namespace {

constexpr double kPollSeconds = 0.5;       // how often the student files are looked at
constexpr double kCheckTimeoutSeconds = 600.0;  // a whole lab's check; each test has its own limit
constexpr size_t kMessageChars = 160;  // bytes

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string firstLine(const std::string& text) {
    size_t start = text.find_first_not_of('\n');
    if (start == std::string::npos) return "";
    return text.substr(start, text.find('\n', start) - start);
}

// The panel's line: control characters (a submission's text may hold escapes) shown as '?',
// and at most `bytes` bytes, never cut inside a UTF-8 character.
std::string shownLine(const std::string& text, size_t bytes) {
    std::string line;
    for (const char c : text) line += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    if (line.size() <= bytes) return line;
    size_t end = bytes;
    while (end > 0 && (static_cast<unsigned char>(line[end]) & 0xC0) == 0x80) --end;  // a continuation byte
    return line.substr(0, end);
}

}  // namespace

std::string CheckSummary::describe() const {
    if (!problem.empty()) return "check: " + problem;
    std::string line = "check: " + std::to_string(score) + "/" + std::to_string(maxScore);
    return line + (firstFailing.empty() ? ", every check passes" : ", first failing: " + firstFailing);
}

CheckSummary summarizeCheck(const std::string& resultsJson) {
    CheckSummary s;
    const nlohmann::json results = nlohmann::json::parse(resultsJson, nullptr, false);
    if (!results.is_object() || !results.contains("tests") || !results["tests"].is_array()) {
        s.problem = "the check wrote no results";
        return s;
    }
    s.score = results.value("score", 0);
    s.maxScore = results.value("max_score", 0);
    for (const auto& t : results["tests"]) {
        if (!t.is_object() || t.value("status", "") == "passed") continue;
        std::string name = t.value("name", "");
        name = name.substr(name.find(": ") == std::string::npos ? 0 : name.find(": ") + 2);
        s.firstFailing = shownLine(name + ": " + firstLine(t.value("output", "")), kMessageChars);
        break;
    }
    return s;
}

CheckRunner::CheckRunner(std::string lab, std::vector<std::string> files, std::string grader)
    : lab_(std::move(lab)), grader_(std::move(grader)), files_(std::move(files)) {
    status_ = fileExists(grader_) ? "check: not run yet"
                                  : "check: ./sandbox check " + lab_.substr(0, 2) + " builds the checker once";
}

CheckRunner::~CheckRunner() {
    if (worker_.joinable()) worker_.join();
}

CheckRunner::Stamps CheckRunner::stamps() const {
    Stamps s;
    for (const std::string& f : files_) {
        std::error_code ec;
        s.push_back(std::filesystem::last_write_time(sourceRoot() + "/" + f, ec));
    }
    return s;
}

void CheckRunner::update() {
    if (running_ || !fileExists(grader_) || now() - lastPoll_ < kPollSeconds) return;
    lastPoll_ = now();
    Stamps current = stamps();
    if (everStarted_ && current == checked_) return;
    checked_ = std::move(current);
    everStarted_ = true;
    if (worker_.joinable()) worker_.join();
    running_ = true;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        status_ = "check: checking " + lab_ + " ...";
    }
    worker_ = std::thread([this] { run(); });
}

void CheckRunner::run() {
    const std::string out = sourceRoot() + "/out/check/" + lab_;
    CheckSummary summary;
    try {
        ProcessOptions options;
        options.timeoutSeconds = kCheckTimeoutSeconds;
        const ProcessResult p = runProcess(
            {grader_, "--lab", std::to_string(std::stoi(lab_.substr(0, 2))), "--public", "--brief", "--out", out},
            options);
        std::ifstream in(out + "/results.json");
        summary = p.exited && p.exitCode == 0 && in
                      ? summarizeCheck(std::string(std::istreambuf_iterator<char>(in), {}))
                      : CheckSummary{0, 0, "", "the check did not run (" + p.describe(kCheckTimeoutSeconds) + ")"};
    } catch (const std::exception& e) {
        summary.problem = std::string("the check did not start: ") + e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    status_ = summary.describe();
    finished_ = lab_ + " " + status_;
    running_ = false;
}

std::string CheckRunner::status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
}

std::string CheckRunner::takeFinished() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string line;
    line.swap(finished_);
    return line;
}

}  // namespace sandbox
