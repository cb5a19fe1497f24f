#pragma once
// Landlock (Linux 5.13 and later, no privilege needed, allowed where Docker allows it): the
// jail's view of the file system without namespaces. A jailed process may read and run the
// system's folders, read what the jail lists read-only, write only its own folders and a few
// devices; the machine's shared /tmp, /var/tmp, /dev/shm, /run/lock, other users' files and
// /proc of other processes are out of reach. From ABI 4 on it may not use TCP; from ABI 6 on
// it may not signal, or reach abstract sockets of, processes outside its jail.
#include <string>
#include <vector>

namespace grading {

// The kernel's Landlock ABI version, 0 where there is none (an old kernel, or a seccomp
// profile of the container that denies it) or where SANDBOX_LANDLOCK=off asks (a test of the
// fallback on a machine that has it).
int landlockAbi();

// What restrictSelf() enforces, prepared before fork.
struct LandlockRules {
    std::vector<std::string> readable;  // read and execute
    std::vector<std::string> writable;  // anything below them
};
// The system's folders and devices every jail needs, and `readOnly` and `writable` besides.
LandlockRules landlockRules(const std::vector<std::string>& readOnly, const std::vector<std::string>& writable);

// In the child between fork and exec (async-signal-safe: raw system calls only): restricts
// this process and everything it starts. False, with `why`, when a step failed.
bool landlockRestrictSelf(const LandlockRules& rules, const char*& why);

}  // namespace grading
