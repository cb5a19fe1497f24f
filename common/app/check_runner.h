#pragma once
// The lab's public check (./sandbox check N) run from the window in the background, so that
// the panel shows its result and runs it again when one of the lab's student files is saved.
// It runs the grader built beside the lab (bin/grader, which ./sandbox check builds) with
// --public, as ./sandbox check does, and reads the results.json it writes.
#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sandbox {

// What a check found: points, and the first failing test with its message's first line.
struct CheckSummary {
    int score = 0, maxScore = 0;
    std::string firstFailing;  // "NoLightFromBehind: Diffuse 漫反射: light from behind ..."; "" when all pass
    std::string problem;       // why there is no result ("" when there is one)
    std::string describe() const;  // one line, for the panel and the terminal
};

// Gradescope's results.json as the grader writes it -> the summary (`problem` set when the
// text is not such a file).
CheckSummary summarizeCheck(const std::string& resultsJson);

class CheckRunner {
public:
    // `lab` as "01_diffuse", `files` its student files (root-relative), `grader` the program.
    CheckRunner(std::string lab, std::vector<std::string> files, std::string grader);
    ~CheckRunner();  // waits for a check still running (the grader limits its own time)
    CheckRunner(const CheckRunner&) = delete;
    CheckRunner& operator=(const CheckRunner&) = delete;

    // Starts a check when a student file changed since the last one (or none ran yet) and no
    // check is running; call it every frame (it looks at the files at most every kPollSeconds).
    void update();
    // The panel's line: "checking ...", the last result, or why there is none.
    std::string status() const;
    // A result not yet taken: the line for the terminal, once; "" otherwise.
    std::string takeFinished();

private:
    using Stamps = std::vector<std::filesystem::file_time_type>;
    Stamps stamps() const;
    void run();

    std::string lab_, grader_;
    std::vector<std::string> files_;
    Stamps checked_;
    bool everStarted_ = false;
    double lastPoll_ = -1.0;
    std::thread worker_;
    std::atomic<bool> running_{false};
    mutable std::mutex mutex_;
    std::string status_, finished_;
};

}  // namespace sandbox
