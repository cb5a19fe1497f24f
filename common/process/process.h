#pragma once
// Runs a program in a child process with a time limit and captures what it prints.
// The grader runs student code this way, so a crash or a hang costs only that run.
#include <map>
#include <string>
#include <vector>

namespace sandbox {

struct ProcessResult {
    int exitCode = -1;      // valid when exited
    bool exited = false;
    int signal = 0;         // the signal that killed it, if any
    bool timedOut = false;  // killed by us after the time limit
    std::string out, err;   // stdout, stderr
    // "exit 0", "crashed (signal 11)", "timed out after 10 s", for messages.
    std::string describe(double timeoutSeconds) const;
};

struct ProcessOptions {
    double timeoutSeconds = 60.0;
    std::map<std::string, std::string> setEnv;  // added to / replacing the parent's environment
    std::vector<std::string> unsetEnv;
};

// argv[0] is the program's path. Never throws for the child's failures; throws
// std::runtime_error only when the child cannot be started at all.
ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace sandbox
