#include "process/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace sandbox {
namespace {

constexpr int kPollMs = 20;
constexpr size_t kReadChunk = 65536;
constexpr int kExitCannotStart = 127;

// Reads what is available on fd into text, keeping at most `limit` bytes; returns false at
// end of file.
bool drain(int fd, std::string& text, std::size_t limit, bool& cut) {
    char buffer[kReadChunk];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n > 0) {
        const std::size_t keep = text.size() < limit ? std::min(limit - text.size(), std::size_t(n)) : 0;
        text.append(buffer, keep);
        if (keep < std::size_t(n)) cut = true;
    }
    return n > 0 || (n < 0 && (errno == EINTR || errno == EAGAIN));
}

void killGroup(pid_t pid) { kill(-pid, SIGKILL); }

// Every descriptor from `first` up is closed in the child: nothing of the caller's (a report,
// a pipe to another child, a lock) crosses into a program it starts, whatever its flags.
void closeFrom(int first) {
    if (syscall(SYS_close_range, unsigned(first), ~0U, 0U) == 0) return;
    const long last = sysconf(_SC_OPEN_MAX);  // kernels before 5.9
    for (long fd = first; fd < last; ++fd) close(int(fd));
}

struct Pipe {
    int read = -1, write = -1;
    Pipe() {
        int fds[2];
        if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("runProcess: pipe failed");
        read = fds[0];
        write = fds[1];
    }
};

// Everything the child needs, prepared before fork: after fork only async-signal-safe calls.
struct Exec {
    std::vector<std::string> argv, env;
    std::vector<char*> argvPointers, envPointers;
    Exec(const std::vector<std::string>& args, const ProcessOptions& options) : argv(args) {
        std::map<std::string, std::string> vars;
        if (!options.clearEnv)
            for (char** e = environ; *e; ++e) {
                const std::string entry = *e;
                const size_t eq = entry.find('=');
                if (eq != std::string::npos) vars[entry.substr(0, eq)] = entry.substr(eq + 1);
            }
        for (const auto& [name, value] : options.setEnv) vars[name] = value;
        for (const auto& name : options.unsetEnv) vars.erase(name);
        for (const auto& [name, value] : vars) env.push_back(name + "=" + value);
        for (auto& a : argv) argvPointers.push_back(a.data());
        argvPointers.push_back(nullptr);
        for (auto& e : env) envPointers.push_back(e.data());
        envPointers.push_back(nullptr);
    }
};

void childFail(const char* what, const char* detail) {
    (void)!write(STDERR_FILENO, what, std::strlen(what));
    if (detail) {
        (void)!write(STDERR_FILENO, ": ", 2);
        (void)!write(STDERR_FILENO, detail, std::strlen(detail));
    }
    (void)!write(STDERR_FILENO, "\n", 1);
    _exit(kExitCannotStart);
}

// Forks the child with its stdin from `in` (or /dev/null), stdout and stderr into the pipes.
pid_t start(const std::vector<std::string>& argv, const ProcessOptions& options, int in, const Pipe& out,
            const Pipe& err) {
    if (argv.empty()) throw std::runtime_error("runProcess: no program given");
    Exec exec(argv, options);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("runProcess: fork failed");
    if (pid != 0) return pid;
    // Its own group, so a time-out kills its children too; a session of its own also leaves
    // the caller's terminal behind (no TIOCSTI into the instructor's shell).
    if (options.newSession) setsid();
    else setpgid(0, 0);
    if (in < 0) in = open("/dev/null", O_RDONLY);
    dup2(in, STDIN_FILENO);
    dup2(out.write, STDOUT_FILENO);
    dup2(err.write, STDERR_FILENO);
    closeFrom(STDERR_FILENO + 1);
    const char* why = nullptr;
    if (options.inChild && !options.inChild(why)) childFail("cannot start the program", why);
    execve(exec.argvPointers[0], exec.argvPointers.data(), exec.envPointers.data());
    childFail(exec.argvPointers[0], std::strerror(errno));
    return -1;
}

// Exit codes 128 + N, N a signal number, as a shell reports a child killed by signal N.
constexpr int kSignalExitBase = 128;
constexpr int kLastSignal = 64;

double cpuSecondsOf(const rusage& usage) {
    const auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void setResult(ProcessResult& result, int status, bool exitCodeCarriesSignal) {
    if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        if (exitCodeCarriesSignal && code > kSignalExitBase && code <= kSignalExitBase + kLastSignal) {
            result.signal = code - kSignalExitBase;
            return;
        }
        result.exited = true;
        result.exitCode = code;
    } else if (WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
    }
}

}  // namespace

std::string ProcessResult::describe(double timeoutSeconds) const {
    if (timedOut) {
        std::string s = std::to_string(timeoutSeconds);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return "timed out after " + s + " s";
    }
    if (!exited) return "crashed (signal " + std::to_string(signal) + ")";
    return "exit " + std::to_string(exitCode);
}

ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options) {
    Pipe out, err;
    const pid_t pid = start(argv, options, -1, out, err);
    close(out.write);
    close(err.write);
    const auto killTree = options.killTree ? options.killTree : killGroup;

    ProcessResult result;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeoutSeconds);
    pollfd fds[2] = {{out.read, POLLIN, 0}, {err.read, POLLIN, 0}};
    int open = 2;
    while (open > 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            result.timedOut = true;
            break;
        }
        if (poll(fds, 2, kPollMs) <= 0) continue;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            if (!drain(fds[i].fd, i == 0 ? result.out : result.err, options.maxOutputBytes, result.outputCut)) {
                close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            }
        }
    }
    // The pipes can close before the child exits (it may close them itself); wait within the limit.
    int status = 0;
    rusage usage{};
    while (!result.timedOut) {
        const pid_t done = wait4(pid, &status, WNOHANG, &usage);
        if (done == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            result.timedOut = true;
            break;
        }
        usleep(kPollMs * 1000);
    }
    killTree(pid);  // what it left behind, too
    if (result.timedOut) wait4(pid, &status, 0, &usage);
    result.cpuSeconds = cpuSecondsOf(usage);
    for (const pollfd& f : fds)
        if (f.fd >= 0) close(f.fd);
    if (!result.timedOut) setResult(result, status, options.exitCodeCarriesSignal);
    else if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    return result;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ProcessOptions& options)
    : maxOutputBytes_(options.maxOutputBytes),
      exitCodeCarriesSignal_(options.exitCodeCarriesSignal),
      killTree_(options.killTree ? options.killTree : killGroup) {
    Pipe in, out, err;
    pid_ = start(argv, options, in.read, out, err);
    close(in.read);
    close(out.write);
    close(err.write);
    in_ = in.write;
    out_ = out.read;
    err_ = err.read;
    fcntl(err_, F_SETFL, fcntl(err_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() { end(); }

const std::string& ChildProcess::readErr() {
    bool cut = false;
    for (;;) {
        pollfd p{err_, POLLIN, 0};
        if (err_ < 0 || poll(&p, 1, 0) <= 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) break;
        if (!drain(err_, errText_, maxOutputBytes_, cut)) {
            close(err_);
            err_ = -1;
        }
    }
    return errText_;
}

ProcessResult ChildProcess::finish(double seconds) {
    if (in_ >= 0) close(in_), in_ = -1;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!ended_ && std::chrono::steady_clock::now() < deadline) {
        siginfo_t info{};
        // WNOWAIT only looks: end() reaps it and kills what it left behind.
        if (waitid(P_PID, id_t(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) break;
        readErr();
        usleep(kPollMs * 1000);
    }
    return end();
}

ProcessResult ChildProcess::end() {
    if (ended_) return result_;
    ended_ = true;
    int status = 0;
    rusage usage{};
    const bool gone = wait4(pid_, &status, WNOHANG, &usage) == pid_;
    killTree_(pid_);
    if (!gone) wait4(pid_, &status, 0, &usage);
    result_.cpuSeconds = cpuSecondsOf(usage);
    setResult(result_, status, exitCodeCarriesSignal_);
    readErr();
    result_.err = errText_;
    for (int* fd : {&in_, &out_, &err_})
        if (*fd >= 0) close(*fd), *fd = -1;
    return result_;
}

}  // namespace sandbox
