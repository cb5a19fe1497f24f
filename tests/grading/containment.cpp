#include "containment.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/filter.h>
#include <seccomp.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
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
constexpr const char* kSharedFolders[] = {"/tmp", "/var/tmp", "/dev/shm"};

bool isRoot() { return geteuid() == 0; }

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
            if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) == 0) {  // held until this process ends
                setenv(kSlotVariable, std::to_string(i).c_str(), 1);
                return i;
            }
            if (fd >= 0) close(fd);
        }
        throw std::runtime_error("every one of the " + std::to_string(kUidSlots) + " users for student code is in use");
    }();
    return slot;
}

unsigned uidFor(Containment level, Role role) {
    if (!isRoot() || level == Containment::None || level == Containment::LimitsOnly) return 0;
    return kFirstJailUid + unsigned(leasedSlot() * kRoles + int(role));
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
        for (const auto& entry : fs::directory_iterator(shared, ec)) {
            struct stat st{};
            if (lstat(entry.path().c_str(), &st) == 0 && st.st_uid == uid) fs::remove_all(entry.path(), ec);
        }
    }
}

// Allow everything but sockets to the network, watching files and reading other processes.
std::vector<sock_filter> buildFilter() {
    scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ALLOW);
    if (!ctx) throw std::runtime_error("seccomp_init failed");
    bool ok = true;
    for (int family : {AF_INET, AF_INET6, AF_PACKET})
        ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ERRNO(EACCES), SCMP_SYS(socket), 1,
                                    SCMP_A0(SCMP_CMP_EQ, scmp_datum_t(family))) == 0;
    for (int call : {SCMP_SYS(inotify_init), SCMP_SYS(inotify_init1), SCMP_SYS(inotify_add_watch),
                     SCMP_SYS(fanotify_init), SCMP_SYS(ptrace), SCMP_SYS(process_vm_readv),
                     SCMP_SYS(process_vm_writev)})
        ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ERRNO(EACCES), call, 0) == 0;
    const int fd = memfd_create("sandbox-seccomp", MFD_CLOEXEC);
    ok = ok && fd >= 0 && seccomp_export_bpf(ctx, fd) == 0;
    seccomp_release(ctx);
    std::vector<sock_filter> program;
    if (ok) {
        const off_t size = lseek(fd, 0, SEEK_END);
        program.resize(size_t(size) / sizeof(sock_filter));
        ok = pread(fd, program.data(), size_t(size), 0) == size;
    }
    if (fd >= 0) close(fd);
    if (!ok || program.empty()) throw std::runtime_error("cannot build the seccomp filter for student code");
    return program;
}

const std::vector<sock_filter>& filter() {
    static const std::vector<sock_filter> program = buildFilter();
    return program;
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
    args.insert(args.end(), {"--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp"});
    for (const std::string& p : j.readOnly) args.insert(args.end(), {"--ro-bind", p, p});
    for (const std::string& p : j.writable) args.insert(args.end(), {"--bind", p, p});
    if (!j.workDir.empty()) args.insert(args.end(), {"--chdir", j.workDir});
    args.push_back("--");
    return args;
}

Jailed jailAt(Containment level, const std::vector<std::string>& argv, const Jail& j, sandbox::ProcessOptions options) {
    Jailed result{argv, std::move(options)};
    if (level == Containment::None) return result;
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
    const std::vector<sock_filter>* program = &filter();
    const std::string workDir = namespaces ? "" : j.workDir;
    o.inChild = [limits, processes, uid, program, workDir](const char*& why) {
        const auto failed = [&why](const char* step) {
            why = step;
            return false;
        };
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
        // Raw system calls: this thread is the only one after fork, and glibc's setuid()
        // would wait for the others.
        if (uid && (syscall(SYS_setgroups, 0, nullptr) != 0 || syscall(SYS_setresgid, uid, uid, uid) != 0 ||
                    syscall(SYS_setresuid, uid, uid, uid) != 0))
            return failed("cannot become the student code's user");
        if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0)
            return failed("prctl");
        sock_fprog fprog{static_cast<unsigned short>(program->size()), const_cast<sock_filter*>(program->data())};
        if (prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &fprog) != 0) return failed("seccomp");
        return true;
    };
    // With namespaces the kernel ends the jail's PID namespace with bubblewrap; without, every
    // process of the jail's user is hunted down.
    const bool sweep = uid && !namespaces;
    o.killTree = [uid, sweep](pid_t pid) {
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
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
    switch (level) {
        case Containment::Namespaces:
            return "namespaces: student code ran in bubblewrap" + asUser +
                   " with no network, a private /tmp, only its own files in view, limits on CPU, memory, "
                   "processes and file size, and every process it started killed with it";
        case Containment::DroppedUser:
            return "dropped-user: no namespaces here; student code ran as a user of its own with limits on CPU, "
                   "memory, processes and file size, a seccomp filter (no network sockets, no inotify, no ptrace), "
                   "the grader's files unreadable to it, and every process of that user killed after it";
        case Containment::LimitsOnly:
            return "limits-only: neither namespaces nor root here; student code ran with limits and a seccomp "
                   "filter only (fine for a student's own check, not for grading a class)";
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
    for (Role role : {Role::GlWorker, Role::StudentCpp})
        if (const unsigned uid = jailUid(role)) {
            killUser(uid);
            removeFilesOf(uid);
        }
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
