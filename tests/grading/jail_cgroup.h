#pragma once
// A memory control group per jail, where this process may make one below its own (cgroup v1's
// memory controller, or v2 where its cgroup delegates memory): RLIMIT_AS bounds each process,
// this bounds all of a jail's processes together, and lists exactly the jail's processes for
// its clean-up. Where none can be made (a container's read-only /sys/fs/cgroup), make()
// returns nothing and the jail has the per-process limits only; the containment line says so.
#include <cstdint>
#include <memory>
#include <string>

namespace grading {

class JailCgroup {
public:
    // A new group with this memory limit, or nullptr where this process cannot make one.
    static std::shared_ptr<JailCgroup> make(std::uint64_t memoryBytes);
    // Whether make() works here (tried once).
    static bool available();
    ~JailCgroup();
    JailCgroup(const JailCgroup&) = delete;
    JailCgroup& operator=(const JailCgroup&) = delete;

    // The file the child writes "0" into, between fork and exec, to join the group.
    const std::string& joinFile() const { return join_; }
    // SIGKILL to every process in the group.
    void killAll() const;
    // Whether the kernel killed a process of the group for going over its limit.
    bool overLimit() const;
    std::uint64_t limitBytes() const { return limit_; }

private:
    JailCgroup(std::string path, std::uint64_t limit, bool v2);
    std::string path_, join_;
    std::uint64_t limit_;
    bool v2_;
};

}  // namespace grading
