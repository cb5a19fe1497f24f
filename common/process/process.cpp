#include "process/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace sandbox {
namespace {

constexpr int kPollMs = 20;
constexpr size_t kReadChunk = 4096;

// Reads what is available on fd into text; returns false at end of file.
bool drain(int fd, std::string& text) {
    char buffer[kReadChunk];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n > 0) text.append(buffer, size_t(n));
    return n > 0 || (n < 0 && errno == EINTR);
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
    if (argv.empty()) throw std::runtime_error("runProcess: no program given");
    int outPipe[2], errPipe[2];
    if (pipe(outPipe) != 0 || pipe(errPipe) != 0) throw std::runtime_error("runProcess: pipe failed");

    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("runProcess: fork failed");
    if (pid == 0) {
        setpgid(0, 0);  // its own group, so a time-out kills its children too
        dup2(outPipe[1], STDOUT_FILENO);
        dup2(errPipe[1], STDERR_FILENO);
        close(outPipe[0]);
        close(errPipe[0]);
        for (const auto& [name, value] : options.setEnv) setenv(name.c_str(), value.c_str(), 1);
        for (const auto& name : options.unsetEnv) unsetenv(name.c_str());
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        const std::string message = "cannot run " + argv[0] + ": " + std::strerror(errno) + "\n";
        (void)!write(STDERR_FILENO, message.data(), message.size());
        _exit(127);
    }
    close(outPipe[1]);
    close(errPipe[1]);

    ProcessResult result;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeoutSeconds);
    pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
    int open = 2;
    while (open > 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(-pid, SIGKILL);
            result.timedOut = true;
            break;
        }
        if (poll(fds, 2, kPollMs) <= 0) continue;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            if (!drain(fds[i].fd, i == 0 ? result.out : result.err)) {
                close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            }
        }
    }
    // The pipes can close before the child exits (it may close them itself); wait within the limit.
    int status = 0;
    while (!result.timedOut) {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            kill(-pid, SIGKILL);
            result.timedOut = true;
            break;
        }
        usleep(kPollMs * 1000);
    }
    if (result.timedOut) waitpid(pid, &status, 0);
    for (const pollfd& f : fds)
        if (f.fd >= 0) close(f.fd);
    if (!result.timedOut && WIFEXITED(status)) {
        result.exited = true;
        result.exitCode = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
    }
    return result;
}

}  // namespace sandbox
