// Every bad input gets a one-line message naming the argument or file, and its exit code.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "lab_runner.h"

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;

namespace {

constexpr int kUsage = int(ExitCode::Usage), kShader = int(ExitCode::Shader), kNoContext = int(ExitCode::NoContext);

void expectFailure(const ProcessResult& r, int code, const std::string& text) {
    EXPECT_TRUE(r.exited) << r.describe(sandbox::testing::kLabTimeoutSeconds);
    EXPECT_EQ(r.exitCode, code) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << "stderr was: " << r.err;
}

void writeFile(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << text;
}

}  // namespace

TEST(CommandLine, BadOptionsAreUsageErrors) {
    expectFailure(runLabProcess("00_hello", {"--frobnicate"}), kUsage, "--frobnicate: unknown option");
    expectFailure(runLabProcess("00_hello", {"--size", "0x10"}), kUsage, "--size 0x10");
    expectFailure(runLabProcess("00_hello", {"--size", "-3x10"}), kUsage, "--size -3x10");
    expectFailure(runLabProcess("00_hello", {"--size", "big"}), kUsage, "--size big");
    expectFailure(runLabProcess("00_hello", {"--gl", "vulkan"}), kUsage, "--gl vulkan");
    expectFailure(runLabProcess("00_hello", {"--set", "nope=1"}), kUsage, "unknown parameter 'nope'");
    expectFailure(runLabProcess("00_hello", {"--set", "angle=left"}), kUsage, "--set angle=left");
    expectFailure(runLabProcess("00_hello", {"--view", "sideways"}), kUsage, "--view sideways: unknown view");
    expectFailure(runLabProcess("00_hello", {"--shaders", "/no/such/folder"}), kUsage, "--shaders /no/such/folder");
}

TEST(CommandLine, SizeBeyondTheGLLimitIsAUsageError) {
    expectFailure(runLabProcess("00_hello", {"--headless", "--size", "100000x100"}), kUsage,
                  "maximum renderbuffer size");
}

TEST(CommandLine, HelpListViewsAndInfo) {
    ProcessResult help = runLabProcess("00_hello", {"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--list-views"), std::string::npos);
    EXPECT_NE(help.out.find("angle"), std::string::npos);
    ProcessResult views = runLabProcess("00_hello", {"--list-views"});
    EXPECT_EQ(views.exitCode, 0);
    for (const char* v : {"color", "no_depth", "depth"}) EXPECT_NE(views.out.find(v), std::string::npos);
    ProcessResult info = runLabProcess("00_hello", {"--info"});
    EXPECT_EQ(info.exitCode, 0) << info.err;
    for (const char* field : {"GL_VERSION", "GL_RENDERER", "back-end"})
        EXPECT_NE(info.out.find(field), std::string::npos) << info.out;
}

TEST(CommandLine, WindowWithoutDisplayNamesTheOthers) {
    expectFailure(runLabProcess("00_hello", {"--gl", "glfw"}), kNoContext, "glfw");
    ProcessResult r = runLabProcess("00_hello", {"--gl", "glfw"});
    EXPECT_NE(r.err.find("egl"), std::string::npos);
    EXPECT_NE(r.err.find("osmesa"), std::string::npos);
}

TEST(CommandLine, MissingOSMesaNamesEgl) {
    ProcessOptions env;
    env.setEnv["SANDBOX_OSMESA_LIBRARY"] = "/no/such/libOSMesa.so.8";
    ProcessResult r = runLabProcess("00_hello", {"--gl", "osmesa"}, env);
    expectFailure(r, kNoContext, "libOSMesa not found");
    EXPECT_NE(r.err.find("--gl egl"), std::string::npos);
}

TEST(CommandLine, MissingShaderFileNamesThePath) {
    TempDir emptyRoot;
    ProcessOptions env;
    env.setEnv["SANDBOX_ROOT"] = emptyRoot.str();
    expectFailure(runLabProcess("00_hello", {"--headless", "--out-dir", emptyRoot / "out"}, env), kShader,
                  "00_hello/scene.vert");
}

TEST(CommandLine, ShaderCompileErrorNamesFileAndLine) {
    TempDir dir;
    // Line 3 holds the error; the lab finds this file first through --shaders.
    writeFile(dir / "00_hello/colour.frag",
              "#version 330 core\nout vec4 fragColour;\nvoid main() { fragColour = vec4(1.0) }\n");
    ProcessResult r = runLabProcess("00_hello", {"--headless", "--shaders", dir.str(), "--out-dir", dir / "out"});
    expectFailure(r, kShader, "colour.frag:3:");
}
