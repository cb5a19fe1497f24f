#pragma once
// Runs a lab program as a student would, with the back-end of this ctest run ($SANDBOX_GL).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "process/process.h"
#include "temp_dir.h"  // TempDir, which the lab tests write their output into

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

}  // namespace sandbox::testing
