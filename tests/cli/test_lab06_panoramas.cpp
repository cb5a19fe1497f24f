// Lab 06's --set env: a panorama file of any kind it names (an 8-bit image as it is, a .hdr or
// .exr tone mapped with --set exposure) lights the mirrors; a missing or broken file stops the
// lab with a message naming it.
#include <gtest/gtest.h>

#include <fstream>

#include <ImfRgbaFile.h>

#include "core/error.h"
#include "image/image.h"
#include "lab_runner.h"

// A namespace of its own: the test programs compile their files in batches (a unity build,
// tests/CMakeLists.txt), where file-local names would meet.
namespace cli_lab06_panoramas {

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;

namespace {

constexpr const char* kLab = "06_environment_mapping";
constexpr int kFailure = int(ExitCode::Failure);
constexpr int kMapWidth = 64, kMapHeight = 32;

ProcessResult renderSkybox(const TempDir& dir, const std::vector<std::string>& sets) {
    std::vector<std::string> args = {"--headless", "--solution", "--view", "skybox", "--size", "64x48",
                                     "--out", dir / "out.png"};
    for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
    return runLabProcess(kLab, args);
}

// The skybox's centre pixel: the panorama straight ahead (the camera looks towards -Z).
glm::u8vec4 centre(const TempDir& dir) {
    const Image out = readPng(dir / "out.png");
    return out.at(out.width / 2, out.height / 2);
}

void writeExr(const std::string& path, float value) {
    std::vector<Imf::Rgba> pixels(size_t(kMapWidth) * kMapHeight, Imf::Rgba(value, 0.0f, 0.0f, 1.0f));
    Imf::RgbaOutputFile file(path.c_str(), kMapWidth, kMapHeight, Imf::WRITE_RGBA);
    file.setFrameBuffer(pixels.data(), 1, kMapWidth);
    file.writePixels(kMapHeight);
}

}  // namespace

TEST(Lab06Panoramas, EveryKindOfFileLightsTheSky) {
    TempDir dir;
    writePng(dir / "green.png", Image(kMapWidth, kMapHeight, {0, 200, 0, 255}));
    ProcessResult r = renderSkybox(dir, {"env=" + dir / "green.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(centre(dir), glm::u8vec4(0, 200, 0, 255));

    // Red of radiance 1 is 1 / (1 + 1) = 0.5 after tone mapping, 0.5^(1/2.2) = 0.73 encoded;
    // one stop brighter, 2 / 3, 0.83.
    writeExr(dir / "red.exr", 1.0f);
    for (const auto& [stops, want] : {std::pair{"0", 186}, std::pair{"1", 212}}) {
        r = renderSkybox(dir, {"env=" + dir / "red.exr", std::string("exposure=") + stops});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NEAR(centre(dir).r, want, 2) << "exposure " << stops;
        EXPECT_EQ(centre(dir).g, 0);
    }
}

TEST(Lab06Panoramas, BadFilesNameTheFile) {
    TempDir dir;
    for (const std::string& name : {std::string("missing.exr"), std::string("missing.png")}) {
        const ProcessResult r = renderSkybox(dir, {"env=" + dir / name});
        EXPECT_EQ(r.exitCode, kFailure) << r.err;
        EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    }
    std::ofstream(dir / "broken.hdr") << "#?RADIANCE\nnot really\n";
    const ProcessResult r = renderSkybox(dir, {"env=" + dir / "broken.hdr"});
    EXPECT_EQ(r.exitCode, kFailure) << r.err;
    EXPECT_NE(r.err.find("broken.hdr"), std::string::npos) << r.err;
}

}  // namespace cli_lab06_panoramas
