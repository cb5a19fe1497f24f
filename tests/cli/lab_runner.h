#pragma once
// Runs a lab program as a student would, with the back-end of this ctest run ($SANDBOX_GL).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "process/process.h"

namespace sandbox::testing {

constexpr double kLabTimeoutSeconds = 120.0;

inline std::string labPath(const std::string& lab) { return std::string(SANDBOX_LAB_DIR) + "/" + lab; }

inline ProcessResult runLabProcess(const std::string& lab, std::vector<std::string> args,
                                   ProcessOptions options = {}) {
    args.insert(args.begin(), labPath(lab));
    options.timeoutSeconds = kLabTimeoutSeconds;
    options.unsetEnv.push_back("DISPLAY");  // headless even on a desktop
    options.unsetEnv.push_back("WAYLAND_DISPLAY");
    return runProcess(args, options);
}

// A fresh folder under the system temp folder, removed at the end of the test.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("sandbox-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    std::string str() const { return path_.string(); }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

}  // namespace sandbox::testing
