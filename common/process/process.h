#pragma once
// Runs a program in a child process with a time limit and captures what it prints.
// The grader runs student code this way, so a crash or a hang costs only that run.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sandbox {

struct ProcessResult {
    int exitCode = -1;      // valid when exited
    bool exited = false;
    int signal = 0;         // the signal that killed it, if any
    bool timedOut = false;  // killed by us after the time limit
    bool outputCut = false; // it printed more than maxOutputBytes; the rest was dropped
    double cpuSeconds = 0;  // the CPU time it and the children it waited for used
    std::string out, err;   // stdout, stderr
    // "exit 0", "crashed (signal 11)", "timed out after 10 s", for messages.
    std::string describe(double timeoutSeconds) const;
};

// A printing flood must not fill the caller's memory: what is kept of stdout and of stderr.
inline constexpr std::size_t kDefaultMaxOutputBytes = std::size_t(1) << 20;

struct ProcessOptions {
    double timeoutSeconds = 60.0;
    std::map<std::string, std::string> setEnv;  // added to / replacing the parent's environment
    std::vector<std::string> unsetEnv;
    bool clearEnv = false;                      // start from an empty environment (then setEnv)
    std::size_t maxOutputBytes = kDefaultMaxOutputBytes;
    // The program reports a signal that ended its own child as exit code 128 + N (a shell,
    // bubblewrap): read such a code as that signal.
    bool exitCodeCarriesSignal = false;
    // A session of its own (setsid), not only a process group: no controlling terminal.
    bool newSession = false;
    // Runs in the child between fork and exec (limits, a dropped user, a seccomp filter), after
    // every descriptor but 0-2 is closed: only async-signal-safe calls; a descriptor it opens
    // without O_CLOEXEC is the program's. Returns false to fail the start; `why` is then printed.
    std::function<bool(const char*& why)> inChild;
    // Kills the child and everything it started (a time-out, or its end); default: its group.
    std::function<void(pid_t)> killTree;
};

// argv[0] is the program's path. Never throws for the child's failures; throws
// std::runtime_error only when the child cannot be started at all.
ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// A child that keeps running: its stdin and stdout are pipes of the caller's (a worker that
// answers requests); stderr is drained into a bounded buffer by readErr(). end() kills its
// tree and reaps it; the destructor does the same.
class ChildProcess {
public:
    ChildProcess(const std::vector<std::string>& argv, const ProcessOptions& options);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    int in() const { return in_; }    // write requests here
    int out() const { return out_; }  // read answers here
    // What it printed on stderr so far (bounded), read without blocking.
    const std::string& readErr();
    // Kills it and its tree, and waits for it: the result says how it had ended.
    ProcessResult end();
    // Closes its stdin and gives it `seconds` to exit by itself (a worker finishing its
    // writes), then end().
    ProcessResult finish(double seconds);
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    int in_ = -1, out_ = -1, err_ = -1;
    std::string errText_;
    std::size_t maxOutputBytes_;
    bool exitCodeCarriesSignal_;
    std::function<void(pid_t)> killTree_;
    bool ended_ = false;
    ProcessResult result_;
};

}  // namespace sandbox
