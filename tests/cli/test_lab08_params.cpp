// Lab 08's --set parameters: a value outside what a parameter may be stops the lab with a
// usage error (exit 2) that names the parameter and what it may be, never a wrong picture; the
// spot light and a small map render.
#include <gtest/gtest.h>

#include "core/error.h"
#include "image/image.h"
#include "lab_runner.h"

// A namespace of its own: the test programs compile their files in batches (a unity build,
// tests/CMakeLists.txt), where file-local names would meet.
namespace cli_lab08_params {

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;

namespace {

constexpr const char* kLab = "08_shadow_mapping";

ProcessResult render(const TempDir& dir, const std::vector<std::string>& sets, const std::string& view = "with_shadows") {
    std::vector<std::string> args = {"--headless", "--solution", "--view", view, "--out", dir / "out.png", "--size", "96x64"};
    for (const std::string& set : sets) args.insert(args.end(), {"--set", set});
    return runLabProcess(kLab, args);
}

void expectUsageError(const ProcessResult& r, const std::string& parameter, const std::string& why) {
    EXPECT_TRUE(r.exited) << r.describe(sandbox::testing::kLabTimeoutSeconds);
    EXPECT_EQ(r.exitCode, int(ExitCode::Usage)) << r.err;
    EXPECT_NE(r.err.find("--set " + parameter), std::string::npos) << "stderr was: " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << "stderr was: " << r.err;
}

}  // namespace

TEST(Lab08Params, BadValuesNameTheParameter) {
    TempDir dir;
    expectUsageError(render(dir, {"light_type=sun"}), "light_type", "directional or spot");
    expectUsageError(render(dir, {"light_dir=0,-1,0"}), "light_dir", "upwards");
    expectUsageError(render(dir, {"light_dir=0"}), "light_dir", "not be zero");
    expectUsageError(render(dir, {"map_size=0"}), "map_size", "1..");
    expectUsageError(render(dir, {"bias_mode=big"}), "bias_mode", "none, constant or slope");
    expectUsageError(render(dir, {"bias=-1"}), "bias", "0 or more");
    expectUsageError(render(dir, {"light_size=-0.5"}), "light_size", "0 or more");
    expectUsageError(render(dir, {"light=0,1,0"}, "soft"), "light", "outside the scene's bounding sphere");
}

TEST(Lab08Params, TheSpotLightAndASmallMapRender) {
    TempDir dir;
    const ProcessResult spot = render(dir, {"light_type=spot", "map_size=64"});
    ASSERT_EQ(spot.exitCode, 0) << spot.err;
    const ProcessResult traced = render(dir, {"light_size=0"}, "ray_traced");
    ASSERT_EQ(traced.exitCode, 0) << traced.err;
    EXPECT_EQ(readPng(dir / "out.png").width, 96);
}

}  // namespace cli_lab08_params
