#pragma once
// The system calls student code may make: an allow-list (what the compiler, the GL worker on
// llvmpipe and a probe need; everything else fails with EPERM), as a seccomp BPF program.
// Denied among others: io_uring (it opens sockets the socket() rule never sees), every socket
// family but AF_UNIX, bind() and listen() (no server of its own, no abstract name taken),
// namespaces (unshare, setns, clone with CLONE_NEW*), ptrace and
// process_vm_*, inotify and fanotify, System V IPC and POSIX message queues (shared by every
// process of the machine without namespaces), mount, bpf, perf_event_open, keyrings.
#include <linux/filter.h>

#include <vector>

namespace grading {

// Built once; throws std::runtime_error when libseccomp cannot build it. Empty in a grader
// built without libseccomp (syscall_filter_none.cpp): student code then runs with no filter.
const std::vector<sock_filter>& syscallFilter();
// False in a grader built without libseccomp.
bool syscallFilterBuiltIn();

}  // namespace grading
