#include "landlock.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace grading {
namespace {

constexpr const char* kLandlockVariable = "SANDBOX_LANDLOCK";

// The kernel's ABI (include/uapi/linux/landlock.h), written out: the build machine's headers
// may be older than the kernel that runs the grader.
#ifndef SYS_landlock_create_ruleset
constexpr long kCreateRuleset = 444, kAddRule = 445, kRestrictSelf = 446;
#else
constexpr long kCreateRuleset = SYS_landlock_create_ruleset, kAddRule = SYS_landlock_add_rule,
               kRestrictSelf = SYS_landlock_restrict_self;
#endif
constexpr unsigned kCreateRulesetVersion = 1;
constexpr int kRulePathBeneath = 1;
struct RulesetAttr {
    std::uint64_t handledFs, handledNet, scoped;
};
struct __attribute__((packed)) PathBeneathAttr {
    std::uint64_t allowed;
    std::int32_t parentFd;
};
enum : std::uint64_t {
    kExecute = 1 << 0, kWriteFile = 1 << 1, kReadFile = 1 << 2, kReadDir = 1 << 3, kRemoveDir = 1 << 4,
    kRemoveFile = 1 << 5, kMakeChar = 1 << 6, kMakeDir = 1 << 7, kMakeReg = 1 << 8, kMakeSock = 1 << 9,
    kMakeFifo = 1 << 10, kMakeBlock = 1 << 11, kMakeSym = 1 << 12, kRefer = 1 << 13, kTruncate = 1 << 14,
    kIoctlDev = 1 << 15,
};
constexpr std::uint64_t kNetBindTcp = 1 << 0, kNetConnectTcp = 1 << 1;
constexpr std::uint64_t kScopeAbstractUnix = 1 << 0, kScopeSignal = 1 << 1;
// ABI versions that added what the jail denies: REFER, TRUNCATE, TCP, IOCTL_DEV, scopes.
constexpr int kAbiRefer = 2, kAbiTruncate = 3, kAbiNet = 4, kAbiIoctl = 5, kAbiScope = 6;

// Rights that apply to a file (the others only to folders).
constexpr std::uint64_t kFileRights = kExecute | kWriteFile | kReadFile | kTruncate | kIoctlDev;

std::uint64_t handledFs(int abi) {
    std::uint64_t rights = kExecute | kWriteFile | kReadFile | kReadDir | kRemoveDir | kRemoveFile | kMakeChar |
                           kMakeDir | kMakeReg | kMakeSock | kMakeFifo | kMakeBlock | kMakeSym;
    if (abi >= kAbiRefer) rights |= kRefer;
    if (abi >= kAbiTruncate) rights |= kTruncate;
    if (abi >= kAbiIoctl) rights |= kIoctlDev;
    return rights;
}

// What every jail reads: the system (its programs, libraries, headers, configuration, the
// CPU's description in /sys that Mesa and glibc read); and the devices it writes.
constexpr const char* kSystemFolders[] = {"/usr", "/etc", "/bin", "/sbin", "/lib", "/lib32", "/lib64",
                                          "/libx32", "/opt", "/sys/devices/system/cpu"};
constexpr const char* kDevices[] = {"/dev/null", "/dev/zero", "/dev/full", "/dev/random", "/dev/urandom",
                                    "/dev/dri"};

bool addPath(int ruleset, const char* path, std::uint64_t rights, std::uint64_t handled) {
    const int fd = int(syscall(SYS_openat, AT_FDCWD, path, O_PATH | O_CLOEXEC));
    if (fd < 0) return true;  // not on this machine: nothing to allow
    struct stat st{};
    if (fstat(fd, &st) == 0 && !S_ISDIR(st.st_mode)) rights &= kFileRights;
    const PathBeneathAttr rule{rights & handled, fd};
    const bool ok = syscall(kAddRule, ruleset, kRulePathBeneath, &rule, 0) == 0;
    close(fd);
    return ok;
}

bool restrictSelf(int abi, const LandlockRules& rules, const char*& why);

// A container's seccomp profile may let the version query through and deny the rest: a child
// process tries the whole of it before any jail counts on it.
bool restrictsHere(int abi) {
    const LandlockRules rules{{"/usr"}, {}};
    const pid_t child = fork();
    if (child == 0) {
        const char* why = nullptr;
        _exit(restrictSelf(abi, rules, why) ? 0 : 1);
    }
    int status = 0;
    return child > 0 && waitpid(child, &status, 0) == child && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int landlockAbi() {
    static const int abi = [] {
        if (const char* use = std::getenv(kLandlockVariable); use && std::string(use) == "off") return 0;
        const long v = syscall(kCreateRuleset, nullptr, 0, kCreateRulesetVersion);
        return v > 0 && restrictsHere(int(v)) ? int(v) : 0;
    }();
    return abi;
}

LandlockRules landlockRules(const std::vector<std::string>& readOnly, const std::vector<std::string>& writable) {
    LandlockRules rules;
    for (const char* folder : kSystemFolders) {
        std::error_code ec;
        // /bin -> usr/bin: the link's target is covered by /usr.
        if (fs::exists(folder, ec) && !fs::is_symlink(folder, ec)) rules.readable.push_back(folder);
    }
    rules.readable.insert(rules.readable.end(), readOnly.begin(), readOnly.end());
    for (const char* device : kDevices) rules.writable.push_back(device);
    rules.writable.insert(rules.writable.end(), writable.begin(), writable.end());
    return rules;
}

bool landlockRestrictSelf(const LandlockRules& rules, const char*& why) {
    const int abi = landlockAbi();
    return abi == 0 || restrictSelf(abi, rules, why);
}

namespace {

bool restrictSelf(int abi, const LandlockRules& rules, const char*& why) {
    const RulesetAttr attr{handledFs(abi), abi >= kAbiNet ? kNetBindTcp | kNetConnectTcp : 0,
                           abi >= kAbiScope ? kScopeAbstractUnix | kScopeSignal : 0};
    // The attribute's size tells the kernel which of its fields this ABI knows.
    const std::size_t size = abi >= kAbiScope ? sizeof attr : abi >= kAbiNet ? 2 * sizeof(std::uint64_t)
                                                                           : sizeof(std::uint64_t);
    const int ruleset = int(syscall(kCreateRuleset, &attr, size, 0));
    if (ruleset < 0) return (why = "landlock_create_ruleset"), false;
    bool ok = true;
    for (const std::string& p : rules.readable) ok = ok && addPath(ruleset, p.c_str(), kExecute | kReadFile | kReadDir, attr.handledFs);
    for (const std::string& p : rules.writable) ok = ok && addPath(ruleset, p.c_str(), attr.handledFs, attr.handledFs);
    ok = ok && prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 && syscall(kRestrictSelf, ruleset, 0) == 0;
    close(ruleset);
    if (!ok) why = "landlock";
    return ok;
}

}  // namespace

}  // namespace grading
