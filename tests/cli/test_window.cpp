// The window back-end under a virtual X server: the same picture as headless rendering.
#include <gtest/gtest.h>

#include "core/paths.h"
#include "image/compare.h"
#include "image/image.h"
#include "lab_runner.h"

using namespace sandbox;

namespace {
constexpr const char* kXvfbRun = "/usr/bin/xvfb-run";
constexpr int kWindowFrames = 3;
}  // namespace

TEST(Window, GlfwUnderXvfbDrawsWhatHeadlessDraws) {
    ASSERT_TRUE(fileExists(kXvfbRun)) << "xvfb-run is missing: run scripts/install-deps";
    sandbox::testing::TempDir dir;
    const std::vector<std::string> common = {"--view", "color", "--size", "160x120"};

    std::vector<std::string> window = {kXvfbRun, "-a", sandbox::testing::labPath("00_hello"), "--gl", "glfw",
                                       "--frames", std::to_string(kWindowFrames), "--out", dir / "window.png"};
    window.insert(window.end(), common.begin(), common.end());
    ProcessOptions options;
    options.timeoutSeconds = sandbox::testing::kLabTimeoutSeconds;
    const ProcessResult w = runProcess(window, options);
    ASSERT_EQ(w.exitCode, 0) << w.describe(options.timeoutSeconds) << "\n" << w.err;

    std::vector<std::string> headless = {"--headless", "--out", dir / "headless.png"};
    headless.insert(headless.end(), common.begin(), common.end());
    const ProcessResult h = sandbox::testing::runLabProcess("00_hello", headless);
    ASSERT_EQ(h.exitCode, 0) << h.err;

    const CompareResult c = compareImages(readPng(dir / "headless.png"), readPng(dir / "window.png"));
    EXPECT_TRUE(c.passed()) << c.badPixels << " pixels differ, worst by " << c.maxChannelDiff;
}
