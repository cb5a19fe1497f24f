#pragma once
// Runs a lab program as a student would, with the back-end of this ctest run ($SANDBOX_GL).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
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

// Writes `text` to `path` and returns the path (a file for a lab to read).
inline std::string writeText(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

// The lab stopped with exit 1 and a message that names `file` and says `why`.
inline void expectFileFailure(const ProcessResult& r, const std::string& file, const std::string& why) {
    EXPECT_TRUE(r.exited) << r.describe(kLabTimeoutSeconds);
    EXPECT_EQ(r.exitCode, int(ExitCode::Failure)) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << "stderr was: " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << "stderr was: " << r.err;
}

}  // namespace sandbox::testing
