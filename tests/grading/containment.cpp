#include "containment.h"

#include "landlock.h"
#include "syscall_filter.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace grading {
namespace {

constexpr const char* kBubblewrap = "/usr/bin/bwrap";
constexpr const char* kTrue = "/usr/bin/true";
constexpr double kProbeSeconds = 10.0;
// The jails' users: kFirstJailUid + slot * kRoles + role, a slot per grading process, leased
// with a lock file in a folder only root can write (so two graders never share a user).
constexpr unsigned kFirstJailUid = 61000;
constexpr int kUidSlots = 400;
constexpr int kRoles = 2;
constexpr const char* kLeaseFolder = "/run/sandbox-grading";
constexpr const char* kSlotVariable = "SANDBOX_JAIL_SLOT";
constexpr const char* kCheckedVariable = "SANDBOX_CONTAINMENT_CHECKED";
// Killing a user's processes: rounds of kill(-1) as that user until none is left.
constexpr int kSweepRounds = 200;
constexpr useconds_t kSweepPauseMicros = 1000;
constexpr int kKillerFound = 0, kKillerFoundNone = 1, kKillerFailed = 2;  // the killer's exit codes
constexpr const char* kChildPath = "/usr/bin:/bin";
// Folders every user may write. Without namespaces and Landlock the jail shares them: what its
// users leave anywhere below them is removed after each run.
constexpr const char* kSharedFolders[] = {"/tmp", "/var/tmp", "/dev/shm", "/run/lock", "/var/lock", "/var/crash"};
// A slot's lease is also an abstract socket of this name + the slot: a chroot or a container
// with a /run of its own shares the machine's network namespace, so two graders there never
// lease the same users.
constexpr const char* kLeaseSocketPrefix = "gl-shading-sandbox-jail-slot-";
// Each tmpfs of a bubblewrap jail (its /tmp, /dev/shm): what all its files may hold together.
constexpr std::uint64_t kJailTmpfsBytes = 256 * kMiB;
// bubblewrap reads the seccomp filter from this descriptor of its own (--seccomp).
constexpr int kFilterFd = 3;

bool isRoot() { return geteuid() == 0; }

std::vector<struct ProcEntry> processesOf(unsigned uid);
bool slotInUse(int slot);

// Binds the slot's abstract socket, kept open (close-on-exec) while this process lives.
bool leaseSocket(int slot) {
    const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return true;  // no sockets here: the lock file alone
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    const std::string name = kLeaseSocketPrefix + std::to_string(slot);
    std::memcpy(address.sun_path + 1, name.data(), name.size());  // sun_path[0] = 0: abstract
    const socklen_t size = socklen_t(offsetof(sockaddr_un, sun_path) + 1 + name.size());
    if (bind(fd, reinterpret_cast<const sockaddr*>(&address), size) == 0) return true;
    close(fd);
    return false;
}

int leasedSlot() {
    static const int slot = [] {
        if (const char* inherited = std::getenv(kSlotVariable); inherited && *inherited) return std::atoi(inherited);
        mkdir(kLeaseFolder, 0700);
        struct stat st{};
        if (lstat(kLeaseFolder, &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != 0 || (st.st_mode & 077))
            throw std::runtime_error(std::string(kLeaseFolder) + ": not a folder of root's only; cannot lease a user for student code");
        for (int i = 0; i < kUidSlots; ++i) {
            const std::string lock = std::string(kLeaseFolder) + "/" + std::to_string(i);
            const int fd = open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0600);
            // Held until this process ends: the lock, the socket, and no process of its users
            // alive (a grader that shares this machine's processes but neither its /run nor
            // its network namespace).
            if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) == 0 && leaseSocket(i) && !slotInUse(i)) {
                setenv(kSlotVariable, std::to_string(i).c_str(), 1);
                return i;
            }
            if (fd >= 0) close(fd);
        }
        throw std::runtime_error("every one of the " + std::to_string(kUidSlots) + " users for student code is in use");
    }();
    return slot;
}

unsigned slotUid(int slot, Role role) { return kFirstJailUid + unsigned(slot * kRoles + int(role)); }

unsigned uidFor(Containment level, Role role) {
    if (!isRoot() || level == Containment::None || level == Containment::LimitsOnly) return 0;
    return slotUid(leasedSlot(), role);
}

// A process of /proc: its real uid, its state and its parent.
struct ProcEntry {
    pid_t pid = 0, parent = 0;
    unsigned uid = 0;
    char state = '?';
};

std::vector<ProcEntry> processesOf(unsigned uid) {
    std::vector<ProcEntry> found;
    DIR* proc = opendir("/proc");
    if (!proc) return found;
    while (dirent* e = readdir(proc)) {
        if (e->d_name[0] < '1' || e->d_name[0] > '9') continue;
        std::ifstream status(std::string("/proc/") + e->d_name + "/status");
        ProcEntry p;
        p.pid = pid_t(std::atoi(e->d_name));
        for (std::string line; std::getline(status, line);) {
            if (line.rfind("State:", 0) == 0) p.state = line.size() > 7 ? line[7] : '?';
            if (line.rfind("PPid:", 0) == 0) p.parent = pid_t(std::atoi(line.c_str() + 5));
            if (line.rfind("Uid:", 0) == 0) p.uid = unsigned(std::strtoul(line.c_str() + 4, nullptr, 10));
        }
        if (p.uid == uid) found.push_back(p);
    }
    closedir(proc);
    return found;
}

bool slotInUse(int slot) {
    for (Role role : {Role::GlWorker, Role::StudentCpp})
        for (const ProcEntry& p : processesOf(slotUid(slot, role)))
            if (p.state != 'Z') return true;
    return false;
}

// Every process of `uid`, whatever group, session or namespace it moved to: kill(-1) sent as
// that user reaches all of them, and nothing else. Orphans come to this process (a child
// subreaper, see grader_main.cpp), which reaps them; a zombie elsewhere is already dead.
void killUser(unsigned uid) {
    for (int round = 0; round < kSweepRounds; ++round) {
        const pid_t killer = fork();
        if (killer == 0) {
            if (syscall(SYS_setresuid, uid, uid, uid) != 0) _exit(kKillerFailed);
            _exit(kill(-1, SIGKILL) == 0 ? kKillerFound : kKillerFoundNone);
        }
        int status = 0;
        if (killer > 0) waitpid(killer, &status, 0);
        // ESRCH: the user has no process at all (the usual end), so /proc need not be read.
        if (killer > 0 && WIFEXITED(status) && WEXITSTATUS(status) == kKillerFoundNone) return;
        bool alive = false;
        for (const ProcEntry& p : processesOf(uid)) {
            if (p.state == 'Z' && p.parent == getpid()) waitpid(p.pid, nullptr, WNOHANG);
            else if (p.state != 'Z') alive = true;
        }
        if (!alive) return;
        usleep(kSweepPauseMicros);
    }
}

// What a jail user left in the folders every user may write (without namespaces the jail
// shares them): the next run's student code must not find it.
void removeFilesOf(unsigned uid) {
    for (const char* shared : kSharedFolders) {
        std::error_code ec;
        if (fs::is_symlink(shared, ec)) continue;  // /var/lock -> /run/lock: swept there
        std::vector<fs::path> found;
        fs::recursive_directory_iterator walk(shared, fs::directory_options::skip_permission_denied, ec), end;
        for (; !ec && walk != end; walk.increment(ec)) {
            struct stat st{};
            if (lstat(walk->path().c_str(), &st) != 0 || st.st_uid != uid) continue;
            found.push_back(walk->path());
            if (S_ISDIR(st.st_mode)) walk.disable_recursion_pending();  // removed whole
        }
        for (const fs::path& p : found) fs::remove_all(p, ec);
    }
}

// The system folders every jail sees read-only: /usr and /etc, and /bin, /lib... as they are
// here (links into /usr on a merged-/usr system, folders elsewhere).
void addSystemFolders(std::vector<std::string>& args) {
    args.insert(args.end(), {"--ro-bind", "/usr", "/usr", "--ro-bind", "/etc", "/etc"});
    for (const char* dir : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
        std::error_code ec;
        if (fs::is_symlink(dir, ec)) args.insert(args.end(), {"--symlink", fs::read_symlink(dir, ec).string(), dir});
        else if (fs::is_directory(dir, ec)) args.insert(args.end(), {"--ro-bind", dir, dir});
    }
}

std::vector<std::string> bubblewrapArguments(const Jail& j) {
    std::vector<std::string> args = {kBubblewrap, "--unshare-all", "--die-with-parent", "--new-session",
                                     "--cap-drop", "ALL"};
    addSystemFolders(args);
    // A bounded /tmp and /dev/shm; the rest of /dev and the jail's root read-only, so that
    // nothing it writes outside its folders takes memory without a bound.
    const std::string tmpfsBytes = std::to_string(kJailTmpfsBytes);
    args.insert(args.end(), {"--proc", "/proc", "--dev", "/dev", "--size", tmpfsBytes, "--tmpfs", "/tmp",
                             "--size", tmpfsBytes, "--tmpfs", "/dev/shm", "--remount-ro", "/dev"});
    for (const std::string& p : j.readOnly) args.insert(args.end(), {"--ro-bind", p, p});
    for (const std::string& p : j.writable) args.insert(args.end(), {"--bind", p, p});
    args.insert(args.end(), {"--remount-ro", "/"});
    if (!syscallFilter().empty()) args.insert(args.end(), {"--seccomp", std::to_string(kFilterFd)});
    if (!j.workDir.empty()) args.insert(args.end(), {"--chdir", j.workDir});
    args.push_back("--");
    return args;
}

// In the child: the filter at kFilterFd, a file of its own for bubblewrap's --seccomp.
bool passFilter(const std::vector<sock_filter>& program, const char*& why) {
    const int fd = memfd_create("sandbox-seccomp", 0);
    const ssize_t size = ssize_t(program.size() * sizeof(sock_filter));
    if (fd < 0 || write(fd, program.data(), std::size_t(size)) != size || lseek(fd, 0, SEEK_SET) != 0 ||
        (fd != kFilterFd && (dup2(fd, kFilterFd) != kFilterFd || close(fd) != 0)))
        return (why = "cannot hand the seccomp filter to bubblewrap"), false;
    return true;
}

Jailed jailAt(Containment level, const std::vector<std::string>& argv, const Jail& j, sandbox::ProcessOptions options) {
    Jailed result{argv, std::move(options), j.limits, nullptr};
    if (level == Containment::None) return result;
    result.cgroup = JailCgroup::make(j.limits.jailMemoryBytes);
    const std::string joinCgroup = result.cgroup ? result.cgroup->joinFile() : "";
    const unsigned uid = uidFor(level, j.role);
    for (const std::string& dir : j.writable) {
        if (uid && chown(dir.c_str(), uid, uid) != 0)
            throw std::runtime_error(dir + ": cannot give this folder to the student code's user: " + std::strerror(errno));
        chmod(dir.c_str(), 0700);
    }
    const bool namespaces = level == Containment::Namespaces;
    if (namespaces) {
        std::vector<std::string> args = bubblewrapArguments(j);
        args.insert(args.end(), argv.begin(), argv.end());
        result.argv = args;
        result.options.exitCodeCarriesSignal = true;  // bubblewrap reports its child's signal so
    }
    sandbox::ProcessOptions& o = result.options;
    o.clearEnv = true;
    const std::string home = namespaces || j.workDir.empty() ? "/tmp" : j.workDir;
    o.setEnv.insert(j.env.begin(), j.env.end());
    o.setEnv["PATH"] = kChildPath;
    o.setEnv["HOME"] = home;
    o.setEnv["TMPDIR"] = home;
    o.setEnv["LANG"] = "C.UTF-8";
    o.unsetEnv.clear();

    // Without a user of its own, the process limit counts the caller's other processes too.
    const Limits limits = j.limits;
    const std::uint64_t processes = limits.processes + (uid ? 0 : processesOf(getuid()).size());
    const std::vector<sock_filter>* program = &syscallFilter();
    const std::string workDir = namespaces ? "" : j.workDir;
    // Without namespaces Landlock is the jail's view of the file system, where the kernel has it.
    const bool landlock = !namespaces && landlockAbi() > 0;
    const LandlockRules rules = landlock ? landlockRules(j.readOnly, j.writable) : LandlockRules{};
    o.newSession = true;
    o.inChild = [limits, processes, uid, program, workDir, namespaces, landlock, rules, joinCgroup](const char*& why) {
        const auto failed = [&why](const char* step) {
            why = step;
            return false;
        };
        if (!joinCgroup.empty()) {  // "0": this process, and every process it starts
            const int fd = open(joinCgroup.c_str(), O_WRONLY | O_CLOEXEC);
            const bool joined = fd >= 0 && write(fd, "0", 1) == 1;
            if (fd >= 0) close(fd);
            if (!joined) return failed("cannot join the jail's cgroup");
        }
        if (!workDir.empty() && chdir(workDir.c_str()) != 0) return failed("chdir");
        const rlim_t cpu = rlim_t(limits.cpuSeconds + 1.0);
        const std::pair<int, rlim_t> caps[] = {{RLIMIT_CPU, cpu},
                                               {RLIMIT_AS, rlim_t(limits.memoryBytes)},
                                               {RLIMIT_NPROC, rlim_t(processes)},
                                               {RLIMIT_FSIZE, rlim_t(limits.fileBytes)},
                                               {RLIMIT_NOFILE, rlim_t(limits.openFiles)},
                                               {RLIMIT_CORE, 0}};
        for (const auto& [resource, value] : caps) {
            const rlimit r{value, value};
            if (setrlimit(resource, &r) != 0) return failed("setrlimit");
        }
        if (landlock && !landlockRestrictSelf(rules, why)) return false;
        // Raw system calls: this thread is the only one after fork, and glibc's setuid()
        // would wait for the others.
        if (uid && (syscall(SYS_setgroups, 0, nullptr) != 0 || syscall(SYS_setresgid, uid, uid, uid) != 0 ||
                    syscall(SYS_setresuid, uid, uid, uid) != 0))
            return failed("cannot become the student code's user");
        if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0)
            return failed("prctl");
        if (program->empty()) return true;  // a grader built without libseccomp
        if (namespaces) return passFilter(*program, why);  // bubblewrap sets it on the program
        sock_fprog fprog{static_cast<unsigned short>(program->size()), const_cast<sock_filter*>(program->data())};
        if (prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &fprog) != 0) return failed("seccomp");
        return true;
    };
    // With namespaces the kernel ends the jail's PID namespace with bubblewrap; without, every
    // process of the jail's user is hunted down.
    const bool sweep = uid && !namespaces;
    const std::shared_ptr<JailCgroup> group = result.cgroup;
    o.killTree = [uid, sweep, group](pid_t pid) {
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
        if (group) group->killAll();  // exactly the jail's processes
        if (sweep) killUser(uid);
    };
    return result;
}

bool bubblewrapWorks() {
    if (access(kBubblewrap, X_OK) != 0) return false;
    Jail j;
    sandbox::ProcessOptions options;
    options.timeoutSeconds = kProbeSeconds;
    try {
        const Jailed probe = jailAt(Containment::Namespaces, {kTrue}, j, options);
        const sandbox::ProcessResult r = sandbox::runProcess(probe.argv, probe.options);
        return r.exited && r.exitCode == 0;
    } catch (const std::exception&) {
        return false;
    }
}

Containment parseLevel(const std::string& name) {
    for (Containment c : {Containment::Namespaces, Containment::DroppedUser, Containment::LimitsOnly, Containment::None})
        if (name == containmentName(c)) return c;
    throw std::runtime_error("SANDBOX_CONTAINMENT=" + name +
                             ": expected namespaces, dropped-user, limits-only or none");
}

Containment chooseLevel() {
    const char* forced = std::getenv("SANDBOX_CONTAINMENT");
    if (forced && *forced) {
        const Containment level = parseLevel(forced);
        if (const char* checked = std::getenv(kCheckedVariable); checked && forced == std::string(checked))
            return level;  // the grader's parent found that it works
        if (level == Containment::Namespaces && !bubblewrapWorks())
            throw std::runtime_error("SANDBOX_CONTAINMENT=namespaces: bubblewrap (" + std::string(kBubblewrap) +
                                     ") cannot make namespaces on this machine");
        if (level == Containment::DroppedUser && !isRoot())
            throw std::runtime_error("SANDBOX_CONTAINMENT=dropped-user: only root can run code as another user");
        return level;
    }
    if (bubblewrapWorks()) return Containment::Namespaces;
    return isRoot() ? Containment::DroppedUser : Containment::LimitsOnly;
}

}  // namespace

Containment containment() {
    static const Containment level = [] {
        const Containment chosen = chooseLevel();
        setenv("SANDBOX_CONTAINMENT", containmentName(chosen), 1);  // children need not probe again
        setenv(kCheckedVariable, containmentName(chosen), 1);
        return chosen;
    }();
    return level;
}

const char* containmentName(Containment level) {
    switch (level) {
        case Containment::Namespaces: return "namespaces";
        case Containment::DroppedUser: return "dropped-user";
        case Containment::LimitsOnly: return "limits-only";
        case Containment::None: return "none";
    }
    return "?";
}

std::string describeContainment(Containment level) {
    const std::string asUser = isRoot() ? " as a user of its own," : "";
    const std::string filter = syscallFilterBuiltIn()
                                   ? "an allow-list of system calls (no io_uring, no network sockets, no namespaces, "
                                     "no ptrace, no inotify)"
                                   : "no syscall filter (this grader was built without libseccomp)";
    const std::string common = "limits on CPU time, memory, processes and file size, " + filter +
                               ", every descriptor of the grader's closed";
    // What no level here bounds: said where the instructor reads the grade.
    const std::string unbounded =
        JailCgroup::available() ? ", the memory of all of a jail's processes together bounded (a cgroup per jail, " +
                                      std::to_string(Limits{}.jailMemoryBytes / kMiB) + " MiB for student C++)"
                                : "; not bounded: the memory of all its processes together (no cgroup can be made here)";
    switch (level) {
        case Containment::Namespaces:
            return "namespaces: student code ran in bubblewrap" + asUser +
                   " with no network, its own /proc, a private /tmp and /dev/shm of " +
                   std::to_string(kJailTmpfsBytes / kMiB) + " MiB each, only its own files in view, " + common +
                   ", and every process it started killed with it" + unbounded;
        case Containment::DroppedUser:
            return "dropped-user: no namespaces here; student code ran as a user of its own with " + common +
                   (landlockAbi() > 0 ? ", Landlock (ABI " + std::to_string(landlockAbi()) +
                                            ") keeping it to its own folders and the system's (no /proc of "
                                            "other processes, no shared /tmp)"
                                      : ", the grader's files unreadable to it (no Landlock here: it saw other "
                                        "processes in /proc, and what it left in /tmp, /var/tmp, /dev/shm and "
                                        "/run/lock was removed after it)") +
                   ", and every process of that user killed after it" + unbounded;
        case Containment::LimitsOnly:
            return std::string("limits-only: neither namespaces nor root here; student code ran with limits and ") +
                   (syscallFilterBuiltIn() ? "the allow-list of system calls" : "no syscall filter (built without libseccomp)") +
                   " only (fine for a student's own check, not for grading a class)";
        case Containment::None:
            return "none: student code ran uncontained (SANDBOX_CONTAINMENT=none)";
    }
    return "";
}

Jailed jail(const std::vector<std::string>& argv, const Jail& j, sandbox::ProcessOptions options) {
    return jailAt(containment(), argv, j, std::move(options));
}

unsigned jailUid(Role role) { return uidFor(containment(), role); }

void endJailedProcesses() {
    // Only a jail without namespaces or Landlock could write the shared folders.
    const bool sweep = containment() == Containment::DroppedUser && landlockAbi() == 0;
    for (Role role : {Role::GlWorker, Role::StudentCpp})
        if (const unsigned uid = jailUid(role)) {
            killUser(uid);
            if (sweep) removeFilesOf(uid);
        }
}

namespace {
// RLIMIT_CPU's soft limit sends SIGXCPU, its hard limit (a second later) SIGKILL; the CPU time
// wait4 reports is then within rounding of the limit.
constexpr double kCpuLimitSlackSeconds = 0.05;
bool overCpuLimit(const sandbox::ProcessResult& r, const Limits& limits) {
    return r.signal == SIGXCPU || (r.signal == SIGKILL && r.cpuSeconds + kCpuLimitSlackSeconds >= limits.cpuSeconds);
}
}  // namespace

std::string describeJailedEnd(const sandbox::ProcessResult& r, const Jailed& jailed, double wallSeconds) {
    const Limits& limits = jailed.limits;
    if (r.timedOut || r.exited) return r.describe(wallSeconds);
    if (jailed.cgroup && jailed.cgroup->overLimit())
        return "used more than the " + std::to_string(jailed.cgroup->limitBytes() / kMiB) +
               " MiB of memory all its processes may hold together and was stopped";
    if (overCpuLimit(r, limits)) {
        std::ostringstream s;
        s << "used its " << limits.cpuSeconds << " s of CPU time and was stopped";
        return s.str();
    }
    if (r.signal == SIGKILL) return "was stopped from outside (signal 9: the machine ran out of memory, or another program killed it), not by a fault of its own";
    return r.describe(wallSeconds);
}

bool killedFromOutside(const sandbox::ProcessResult& r, const Jailed& jailed) {
    return !r.exited && !r.timedOut && r.signal == SIGKILL && !overCpuLimit(r, jailed.limits) &&
           !(jailed.cgroup && jailed.cgroup->overLimit());
}

void protectSecrets(const std::vector<std::string>& paths) {
    if (containment() != Containment::DroppedUser) return;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (fs::exists(p, ec) && chmod(p.c_str(), 0700) != 0)
            throw std::runtime_error(p + ": cannot make it unreadable to student code: " + std::strerror(errno));
    }
}

}  // namespace grading
