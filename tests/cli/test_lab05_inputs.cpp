// Lab 05's --set model and --set texture: any OBJ with uvs and normals and any image stb reads
// render; a missing or broken file, an OBJ without uvs or normals, an unreadable image each stop
// the lab with a message naming the file.
#include <gtest/gtest.h>

#include "core/error.h"
#include "image/image.h"
#include "lab_runner.h"

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;
using sandbox::testing::expectFileFailure;
using sandbox::testing::writeText;

namespace {

constexpr const char* kLab = "05_texture_mapping";
constexpr int kImageSize = 64;
constexpr glm::u8vec4 kRed{255, 0, 0, 255};

// One triangle facing +z, with uvs and normals, or without the attributes a test leaves out.
std::string triangleObj(bool uvs, bool normals) {
    std::string obj = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\n";
    if (uvs) obj += "vt 0 0\nvt 1 0\nvt 0.5 1\n";
    if (normals) obj += "vn 0 0 1\n";
    if (uvs && normals) return obj + "f 1/1/1 2/2/1 3/3/1\n";
    if (uvs) return obj + "f 1/1 2/2 3/3\n";
    if (normals) return obj + "f 1//1 2//1 3//1\n";
    return obj + "f 1 2 3\n";
}

ProcessResult renderTextured(const TempDir& dir, const std::string& model, const std::string& texture) {
    std::vector<std::string> args = {"--headless", "--solution", "--view", "textured", "--out", dir / "out.png",
                                     "--size", "96x64"};
    if (!model.empty()) args.insert(args.end(), {"--set", "model=" + model});
    if (!texture.empty()) args.insert(args.end(), {"--set", "texture=" + texture});
    return runLabProcess(kLab, args);
}

}  // namespace

TEST(Lab05Inputs, AnyObjWithUvsAndAnyImageRender) {
    TempDir dir;
    const std::string model = writeText(dir / "triangle.obj", triangleObj(true, true));
    const std::string texture = dir / "red.png";
    writePng(texture, Image(kImageSize, kImageSize, kRed));
    const ProcessResult r = renderTextured(dir, model, texture);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The right panel's centre shows the red texture, lit: red, no green or blue.
    const Image out = readPng(dir / "out.png");  // bottom row first
    const glm::u8vec4 centre = out.at(out.width * 3 / 4, out.height / 2);
    EXPECT_GT(centre.r, 0) << "the model's triangle is not drawn with the texture";
    EXPECT_EQ(centre.g, 0);
    EXPECT_EQ(centre.b, 0);
}

TEST(Lab05Inputs, BadFilesNameTheFileAndWhy) {
    TempDir dir;
    expectFileFailure(renderTextured(dir, dir / "missing.obj", ""), "missing.obj", "cannot open file");
    expectFileFailure(renderTextured(dir, writeText(dir / "plain.obj", triangleObj(false, true)), ""), "plain.obj",
                  "has no texture coordinates");
    expectFileFailure(renderTextured(dir, writeText(dir / "flat.obj", triangleObj(true, false)), ""), "flat.obj",
                  "has no normals");
    expectFileFailure(renderTextured(dir, writeText(dir / "broken.obj", "v 0 0 zero\n"), ""), "broken.obj:1:", "");
    expectFileFailure(renderTextured(dir, "", writeText(dir / "not_an_image.png", "hello")), "not_an_image.png",
                  "unknown image type");
    expectFileFailure(renderTextured(dir, "", dir / "missing.png"), "missing.png", "");
}
