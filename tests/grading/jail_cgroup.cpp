#include "jail_cgroup.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace grading {
namespace {

constexpr const char* kCgroupRoot = "/sys/fs/cgroup";
constexpr const char* kGroupPrefix = "sandbox-jail-";
// rmdir fails while the kernel still tears the group's last processes down.
constexpr int kRemoveTries = 200;
constexpr useconds_t kRemovePauseMicros = 1000;

bool writeFile(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    out.flush();
    return bool(out);
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The value of `key` in a "key value" file (memory.events, memory.oom_control), 0 if none.
std::uint64_t keyedValue(const std::string& path, const std::string& key) {
    std::istringstream in(readFile(path));
    std::string name;
    std::uint64_t value = 0;
    while (in >> name >> value)
        if (name == key) return value;
    return 0;
}

// The folder of this process's memory cgroup and whether it is v2: "" where there is none
// this process may make groups in.
std::pair<std::string, bool> ownMemoryGroup() {
    std::ifstream self("/proc/self/cgroup");
    for (std::string line; std::getline(self, line);) {
        const std::size_t a = line.find(':'), b = line.find(':', a + 1);
        if (a == std::string::npos || b == std::string::npos) continue;
        const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
        std::istringstream list(controllers);
        for (std::string c; std::getline(list, c, ',');)
            if (c == "memory") {
                const std::string dir = std::string(kCgroupRoot) + "/memory" + path;
                if (fs::exists(dir + "/memory.limit_in_bytes")) return {dir, false};
            }
        if (controllers.empty()) {  // v2: memory must be delegated to its children already
            const std::string dir = std::string(kCgroupRoot) + path;
            const std::string delegated = readFile(dir + "/cgroup.subtree_control");
            if (delegated.find("memory") != std::string::npos) return {dir, true};
        }
    }
    return {"", false};
}

}  // namespace

JailCgroup::JailCgroup(std::string path, std::uint64_t limit, bool v2)
    : path_(std::move(path)), join_(path_ + "/cgroup.procs"), limit_(limit), v2_(v2) {}

std::shared_ptr<JailCgroup> JailCgroup::make(std::uint64_t memoryBytes) {
    static const std::pair<std::string, bool> own = ownMemoryGroup();
    if (own.first.empty() || geteuid() != 0) return nullptr;
    static std::atomic<unsigned> count{0};
    const std::string path = own.first + "/" + kGroupPrefix + std::to_string(getpid()) + "-" + std::to_string(count++);
    if (mkdir(path.c_str(), 0700) != 0) return nullptr;
    std::shared_ptr<JailCgroup> group(new JailCgroup(path, memoryBytes, own.second));
    const std::string bytes = std::to_string(memoryBytes);
    // No swap either: over the limit is over it (v1's memsw must come after its limit).
    const bool limited = own.second ? writeFile(path + "/memory.max", bytes) &&
                                          (!fs::exists(path + "/memory.swap.max") || writeFile(path + "/memory.swap.max", "0"))
                                    : writeFile(path + "/memory.limit_in_bytes", bytes) &&
                                          (!fs::exists(path + "/memory.memsw.limit_in_bytes") ||
                                           writeFile(path + "/memory.memsw.limit_in_bytes", bytes));
    return limited ? group : nullptr;  // a group without its limit is removed again
}

bool JailCgroup::available() {
    static const bool works = make(std::uint64_t(1) << 30) != nullptr;
    return works;
}

void JailCgroup::killAll() const {
    std::istringstream pids(readFile(join_));
    for (pid_t pid; pids >> pid;) kill(pid, SIGKILL);
}

bool JailCgroup::overLimit() const {
    return v2_ ? keyedValue(path_ + "/memory.events", "oom_kill") > 0
               : keyedValue(path_ + "/memory.oom_control", "oom_kill") > 0;
}

JailCgroup::~JailCgroup() {
    for (int i = 0; i < kRemoveTries && rmdir(path_.c_str()) != 0 && errno == EBUSY; ++i) {
        killAll();
        usleep(kRemovePauseMicros);
    }
}

}  // namespace grading
