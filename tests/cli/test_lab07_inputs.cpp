// Lab 07's --set model, texture and normal_map: any OBJ with uvs and normals, with its own
// colour texture and tangent-space normal map, renders; a missing or broken file stops the lab
// with a message naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "07_bump_mapping/scene.h"
#include "core/error.h"
#include "image/image.h"
#include "lab_runner.h"

// A namespace of its own: the test programs compile their files in batches (a unity build,
// tests/CMakeLists.txt), where file-local names would meet.
namespace cli_lab07_inputs {

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;
using sandbox::testing::expectFileFailure;
using sandbox::testing::writeText;

namespace {

constexpr const char* kLab = "07_bump_mapping";
constexpr int kImageSize = 16;
constexpr glm::u8vec4 kRed{255, 0, 0, 255};
// A normal map of one colour: n_t = (0.6, 0, 0.8) in TANGENT space (c = n_t / 2 + 1/2), the normal
// tipped towards +u, which on the triangle below is world +x, away from the lab's light (at -x).
constexpr glm::u8vec4 kTippedNormal{204, 128, 230, 255};
constexpr int kPanels = 3;  // the normal map | the model unmapped | normal-mapped

// One triangle facing +z, u along +x, with uvs and normals (or without the attribute left out).
std::string triangleObj(bool uvs) {
    std::string obj = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvn 0 0 1\n";
    if (!uvs) return obj + "f 1//1 2//1 3//1\n";
    return obj + "vt 0 0\nvt 1 0\nvt 0.5 1\nf 1/1/1 2/2/1 3/3/1\n";
}

ProcessResult renderNormalMap(const TempDir& dir, const std::vector<std::string>& sets) {
    std::vector<std::string> args = {"--headless", "--solution", "--view", "normal_map", "--out", dir / "out.png",
                                     "--size", "192x64"};
    for (const std::string& set : sets) args.insert(args.end(), {"--set", set});
    return runLabProcess(kLab, args);
}

// The colour at the centre of panel `i` (of kPanels in a row).
glm::u8vec4 panelCentre(const Image& image, int i) {
    return image.at(image.width * (2 * i + 1) / (2 * kPanels), image.height / 2);
}

}  // namespace

TEST(Lab07Inputs, AnObjWithItsTextureAndNormalMapRenders) {
    TempDir dir;
    const std::string model = writeText(dir / "triangle.obj", triangleObj(true));
    const std::string texture = dir / "red.png", normalMap = dir / "tipped.png";
    writePng(texture, Image(kImageSize, kImageSize, kRed));
    writePng(normalMap, Image(kImageSize, kImageSize, kTippedNormal));
    const ProcessResult r = renderNormalMap(dir, {"model=" + model, "texture=" + texture, "normal_map=" + normalMap});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image out = readPng(dir / "out.png");
    // Left: the normal map as it is.
    EXPECT_EQ(panelCentre(out, 0), kTippedNormal);
    // Middle and right: the red texture, lit; the tipped normal faces away from the light, darker.
    const glm::u8vec4 unmapped = panelCentre(out, 1), mapped = panelCentre(out, 2);
    EXPECT_GT(unmapped.r, 0) << "the model is not drawn with its texture";
    EXPECT_EQ(unmapped.g, 0);
    EXPECT_EQ(mapped.g, 0);
    EXPECT_LT(mapped.r, unmapped.r) << "the normal map tips the normal away from the light: it must be darker";
}

TEST(Lab07Inputs, BadFilesNameTheFileAndWhy) {
    TempDir dir;
    expectFileFailure(renderNormalMap(dir, {"model=" + dir / "missing.obj"}), "missing.obj", "cannot open file");
    expectFileFailure(renderNormalMap(dir, {"model=" + writeText(dir / "plain.obj", triangleObj(false))}), "plain.obj",
                  "has no texture coordinates");
    expectFileFailure(renderNormalMap(dir, {"normal_map=" + writeText(dir / "not_an_image.png", "hello")}), "not_an_image.png",
                  "unknown image type");
    expectFileFailure(renderNormalMap(dir, {"texture=" + dir / "missing.png"}), "missing.png", "");
}

// The displaced sphere's tessellation (scene.h displacedSegmentsFor): 256 segments once a quad
// of them is at least 8 pixels wide at the sphere's centre (2 pi r / 256 >= 8, r >= 325.9 px),
// else 128, which keeps 4 vertices over each course of bricks; never more, whatever the size.
TEST(Lab07Inputs, TheDisplacedSphereIsTessellatedForItsSize) {
    const auto oracle = [](double radiusPixels) { return 2.0 * M_PI * radiusPixels / 256.0 >= 8.0 ? 256 : 128; };
    for (const float r : {0.0f, 10.0f, 175.0f, 325.0f, 327.0f, 1000.0f, 1.0e6f})
        EXPECT_EQ(bump_mapping::displacedSegmentsFor(r), oracle(r)) << "radius " << r << " px";
    EXPECT_EQ(bump_mapping::displacedSegmentsFor(std::numeric_limits<float>::infinity()), 256) << "the eye inside it";
}

}  // namespace cli_lab07_inputs
