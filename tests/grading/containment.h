#pragma once
// Student code runs contained. Every student program — the GL worker that compiles and runs a
// student's shaders, the compiler that builds a student's C++, and the probe program it makes
// — runs through jail(): as a user of its own (not the grader's), with no network, a private
// temporary folder, none of the grader's files in view, and limits on CPU time, memory,
// processes, file size and open files (no core files), its whole process tree killed when it
// ends. How much of that the machine allows is the containment level, chosen once:
//
//   namespaces    bubblewrap: new user, PID, network, IPC and mount namespaces; only the
//                 folders the jail names are visible, a /tmp and /dev/shm of a bounded size,
//                 the rest read-only; when the jail's first process ends, the kernel kills
//                 every process it started. As root, also a user of its own.
//   dropped-user  no namespaces (inside Docker, as on Gradescope and PrairieLearn): a user of
//                 its own (root only), the limits, Landlock where the kernel has it (reads of
//                 the system's folders and the jail's own, writes of its own folders only),
//                 the grader's secrets made unreadable (protectSecrets), every process of that
//                 user killed and every file it left in the shared folders removed at the end.
// Every level but none: the seccomp allow-list (syscall_filter.h), no descriptor of the
// grader's (every one but 0-2 closed at exec), a session of its own (no terminal).
//   limits-only   neither (not root, no namespaces: a student's own machine): limits, seccomp.
// The jails' users are leased per grading run, unique on the machine (a lock in
// /run/sandbox-grading, an abstract socket, and no live process of theirs), so one grader's
// clean-up never kills another's student code.
//   none          nothing; only when SANDBOX_CONTAINMENT=none asks (a developer's comparison).
//
// SANDBOX_CONTAINMENT=namespaces|dropped-user|limits-only|none forces a level (a test of the
// fallback on a machine that has namespaces); a level the machine cannot give is an error.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "jail_cgroup.h"
#include "process/process.h"

namespace grading {

enum class Containment { Namespaces, DroppedUser, LimitsOnly, None };

// The level of this process: $SANDBOX_CONTAINMENT, else the strongest that works here.
// Throws std::runtime_error when $SANDBOX_CONTAINMENT names one that cannot work.
Containment containment();
const char* containmentName(Containment level);
// One sentence for the results: the level and what it means.
std::string describeContainment(Containment level);

// Each role runs as a user of its own, so that one cannot read another's files (the GL
// worker's folder holds the grader's program and earlier labs' reference shaders).
enum class Role { GlWorker, StudentCpp };

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;
struct Limits {
    double cpuSeconds = 60.0;
    std::uint64_t memoryBytes = 4096 * kMiB;  // address space
    std::uint64_t processes = 64;             // processes and threads of the jail's user
    std::uint64_t fileBytes = 64 * kMiB;      // the largest file it may write
    std::uint64_t openFiles = 256;
    // All its processes together (a cgroup, jail_cgroup.h), no swap. A compile or a probe needs
    // a few hundred MiB.
    std::uint64_t jailMemoryBytes = 1536 * kMiB;
};

struct Jail {
    Role role = Role::StudentCpp;
    std::vector<std::string> readOnly;  // files or folders it may read (at the same paths)
    std::vector<std::string> writable;  // folders it may write, made its user's (mode 700)
    std::string workDir;                // where it starts: one of the above
    Limits limits;
    std::map<std::string, std::string> env;  // besides PATH, HOME, TMPDIR and LANG
};

struct Jailed {
    std::vector<std::string> argv;
    sandbox::ProcessOptions options;
    Limits limits;
    std::shared_ptr<JailCgroup> cgroup;  // null where none can be made; shared with options' killTree
};
// What runs `argv` in `jail` through sandbox::runProcess or sandbox::ChildProcess: the
// argument list (bubblewrap's before the program's, when namespaces) and `options` completed
// (a clean environment, the limits, the user and the filter in the child, the tree kill).
Jailed jail(const std::vector<std::string>& argv, const Jail& jail, sandbox::ProcessOptions options = {});

// How a jailed program ended, for "your function ..." or "the compiler ...": a limit by its
// name ("used its 2.4 s of CPU time", "timed out after 30 s"), never "crashed (signal 9)" when
// a limit or something outside the program killed it.
std::string describeJailedEnd(const sandbox::ProcessResult& result, const Jailed& jailed, double wallSeconds);
// A SIGKILL that neither its CPU limit nor our time-out explains: the machine (out of memory)
// or another program stopped it, not its own fault; running it again is fair.
bool killedFromOutside(const sandbox::ProcessResult& result, const Jailed& jailed);

// The uid a role runs as in this process (0 when there is no user of its own). The users are
// leased per grading run: the grader's parent leases them and its children inherit the lease
// through $SANDBOX_JAIL_SLOT, so the parent can kill what any child's jails left behind.
unsigned jailUid(Role role);
// Kills every process of this run's jail users (root only; elsewhere the namespaces' end does).
void endJailedProcesses();

// dropped-user only: makes each path (a folder or file of the grader's: solutions, tests, the
// build, the output) unreadable to the jails' users (mode 700). Elsewhere it does nothing.
void protectSecrets(const std::vector<std::string>& paths);

}  // namespace grading
