#include "syscall_filter.h"

#include <sched.h>
#include <seccomp.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>

namespace grading {
namespace {

// Files, memory, threads, signals, time, processes of its own: what a C++ program, GCC's
// driver, cc1plus, as and ld, and Mesa's llvmpipe (its JIT and worker threads) call.
constexpr const char* kAllowed[] = {
    // files and descriptors
    "read", "write", "readv", "writev", "pread64", "pwrite64", "preadv", "pwritev", "preadv2", "pwritev2",
    "open", "openat", "openat2", "creat", "close", "close_range", "lseek", "_llseek", "dup", "dup2", "dup3",
    "fcntl", "fcntl64", "ioctl", "flock", "fsync", "fdatasync", "sync_file_range", "fadvise64", "fallocate",
    "truncate", "ftruncate", "stat", "fstat", "lstat", "newfstatat", "statx", "fstatat64", "statfs", "fstatfs",
    "access", "faccessat", "faccessat2", "getdents", "getdents64", "getcwd", "chdir", "fchdir", "mkdir",
    "mkdirat", "rmdir", "rename", "renameat", "renameat2", "link", "linkat", "unlink", "unlinkat", "symlink",
    "symlinkat", "readlink", "readlinkat", "chmod", "fchmod", "fchmodat", "umask", "utime", "utimes",
    "utimensat", "futimesat", "getxattr", "lgetxattr", "fgetxattr", "listxattr", "llistxattr", "flistxattr",
    "pipe", "pipe2", "sendfile", "copy_file_range", "splice", "tee", "readahead", "memfd_create",
    "poll", "ppoll", "select", "pselect6", "epoll_create", "epoll_create1", "epoll_ctl", "epoll_wait",
    "epoll_pwait", "epoll_pwait2", "eventfd", "eventfd2", "signalfd", "signalfd4", "timerfd_create",
    "timerfd_settime", "timerfd_gettime",
    // memory
    "brk", "mmap", "mmap2", "munmap", "mremap", "mprotect", "madvise", "msync", "mincore", "mlock", "mlock2",
    "munlock", "membarrier", "get_mempolicy",
    // threads and processes of its own
    "fork", "vfork", "execve", "execveat", "exit", "exit_group", "wait4", "waitid", "futex", "futex_waitv",
    "set_robust_list", "get_robust_list", "set_tid_address", "rseq", "arch_prctl", "prctl", "sched_yield",
    "sched_getaffinity", "sched_setaffinity", "sched_getparam", "sched_setparam", "sched_getscheduler",
    "sched_setscheduler", "sched_get_priority_max", "sched_get_priority_min", "sched_getattr", "sched_setattr",
    "sched_rr_get_interval", "getpriority", "setpriority", "getcpu", "getpid", "gettid", "getppid", "getpgrp",
    "getpgid", "setpgid", "getsid", "setsid", "getuid", "geteuid", "getgid", "getegid", "getgroups",
    "getresuid", "getresgid", "capget", "getrlimit", "setrlimit", "prlimit64", "ugetrlimit", "getrusage",
    "times", "sysinfo", "uname", "getrandom", "restart_syscall",
    // signals (kill reaches only its own user's processes)
    "rt_sigaction", "rt_sigprocmask", "rt_sigreturn", "rt_sigsuspend", "rt_sigtimedwait", "rt_sigpending",
    "rt_sigqueueinfo", "rt_tgsigqueueinfo", "sigaltstack", "kill", "tkill", "tgkill", "pause", "alarm",
    "getitimer", "setitimer", "timer_create", "timer_settime", "timer_gettime", "timer_getoverrun",
    "timer_delete",
    // time
    "nanosleep", "clock_nanosleep", "clock_gettime", "clock_getres", "gettimeofday", "time",
    // sockets, AF_UNIX only (socket and socketpair are checked below), and no server: bind()
    // could take the abstract names other graders lease their jail users by
    "connect", "shutdown", "sendto", "recvfrom", "sendmsg", "recvmsg", "sendmmsg", "recvmmsg", "getsockname",
    "getpeername", "setsockopt", "getsockopt",
};

// clone() may start threads and processes, never in new namespaces.
constexpr scmp_datum_t kNamespaceFlags = CLONE_NEWNS | CLONE_NEWUTS | CLONE_NEWIPC | CLONE_NEWUSER |
                                         CLONE_NEWPID | CLONE_NEWNET | CLONE_NEWCGROUP;

std::vector<sock_filter> build() {
    scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ERRNO(EPERM));
    if (!ctx) throw std::runtime_error("seccomp_init failed");
    bool ok = true;
    for (const char* name : kAllowed) {
        const int call = seccomp_syscall_resolve_name(name);
        if (call != __NR_SCMP_ERROR) ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ALLOW, call, 0) == 0;
    }
    ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ALLOW, SCMP_SYS(clone), 1,
                                SCMP_A0(SCMP_CMP_MASKED_EQ, kNamespaceFlags, 0)) == 0;
    // clone3's flags are behind a pointer: "not here" makes glibc fall back to clone().
    ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0) == 0;
    for (int call : {SCMP_SYS(socket), SCMP_SYS(socketpair)})
        ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ALLOW, call, 1, SCMP_A0(SCMP_CMP_EQ, scmp_datum_t(AF_UNIX))) == 0;
    const int fd = memfd_create("sandbox-seccomp", MFD_CLOEXEC);
    ok = ok && fd >= 0 && seccomp_export_bpf(ctx, fd) == 0;
    seccomp_release(ctx);
    std::vector<sock_filter> program;
    if (ok) {
        const off_t size = lseek(fd, 0, SEEK_END);
        program.resize(std::size_t(size) / sizeof(sock_filter));
        ok = pread(fd, program.data(), std::size_t(size), 0) == size;
    }
    if (fd >= 0) close(fd);
    if (!ok || program.empty()) throw std::runtime_error("cannot build the seccomp filter for student code");
    return program;
}

}  // namespace

const std::vector<sock_filter>& syscallFilter() {
    static const std::vector<sock_filter> program = build();
    return program;
}

bool syscallFilterBuiltIn() { return true; }

}  // namespace grading
