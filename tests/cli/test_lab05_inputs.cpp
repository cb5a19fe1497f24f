// Lab 05's --set model and --set texture: any OBJ with uvs and normals and any image stb reads
// render; a missing or broken file, an OBJ without uvs or normals, an unreadable image each stop
// the lab with a message naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "image/image.h"
#include "lab_runner.h"

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;

namespace {

constexpr const char* kLab = "05_texture_mapping";
constexpr int kFailure = int(ExitCode::Failure);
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

std::string write(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

ProcessResult renderTextured(const TempDir& dir, const std::string& model, const std::string& texture) {
    std::vector<std::string> args = {"--headless", "--solution", "--view", "textured", "--out", dir / "out.png",
                                     "--size", "96x64"};
    if (!model.empty()) args.insert(args.end(), {"--set", "model=" + model});
    if (!texture.empty()) args.insert(args.end(), {"--set", "texture=" + texture});
    return runLabProcess(kLab, args);
}

void expectFailure(const ProcessResult& r, const std::string& file, const std::string& why) {
    EXPECT_TRUE(r.exited) << r.describe(sandbox::testing::kLabTimeoutSeconds);
    EXPECT_EQ(r.exitCode, kFailure) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << "stderr was: " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << "stderr was: " << r.err;
}

}  // namespace

TEST(Lab05Inputs, AnyObjWithUvsAndAnyImageRender) {
    TempDir dir;
    const std::string model = write(dir / "triangle.obj", triangleObj(true, true));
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
    expectFailure(renderTextured(dir, dir / "missing.obj", ""), "missing.obj", "cannot open file");
    expectFailure(renderTextured(dir, write(dir / "plain.obj", triangleObj(false, true)), ""), "plain.obj",
                  "has no texture coordinates");
    expectFailure(renderTextured(dir, write(dir / "flat.obj", triangleObj(true, false)), ""), "flat.obj",
                  "has no normals");
    expectFailure(renderTextured(dir, write(dir / "broken.obj", "v 0 0 zero\n"), ""), "broken.obj:1:", "");
    expectFailure(renderTextured(dir, "", write(dir / "not_an_image.png", "hello")), "not_an_image.png",
                  "unknown image type");
    expectFailure(renderTextured(dir, "", dir / "missing.png"), "missing.png", "");
}
