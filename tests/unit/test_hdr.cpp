// High-dynamic-range panoramas: .hdr and .exr files read the right way up with their values,
// and the tone mapping's formula, against files written here with stb and OpenEXR.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <ImfRgbaFile.h>
#include <stb/stb_image_write.h>

#include "core/error.h"
#include "image/hdr.h"
#include "temp_dir.h"

using sandbox::ImageF;
using sandbox::testing::TempDir;

namespace {

constexpr int kWidth = 3, kHeight = 2;
// Far above 1, as a sun in a panorama is: 8-bit files cannot hold it.
constexpr float kBright = 1500.0f;

// Top row first, as the files store it: the top-left pixel is bright, the rest dimmer.
glm::vec3 fileColour(int x, int yFromTop) {
    if (x == 0 && yFromTop == 0) return glm::vec3(kBright, 0.5f * kBright, 0.25f);
    return glm::vec3(0.125f * float(x + 1), 0.25f * float(yFromTop + 1), 0.5f);
}

void expectBottomRowFirst(const ImageF& image, float relative) {
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec3 want = fileColour(x, kHeight - 1 - y);
            const glm::vec4 got = image.at(x, y);
            // Relative to the pixel's brightest channel: RGBE shares one exponent among the three.
            const float scale = std::max(want.r, std::max(want.g, want.b));
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], relative * scale) << x << "," << y << " channel " << c;
            EXPECT_FLOAT_EQ(got.a, 1.0f);
        }
}

}  // namespace

TEST(HighDynamicRange, RadianceFileIsReadBottomRowFirst) {
    TempDir dir;
    std::vector<float> rgb;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int c = 0; c < 3; ++c) rgb.push_back(fileColour(x, y)[c]);
    const std::string path = dir / "sky.HDR";
    ASSERT_TRUE(stbi_write_hdr(path.c_str(), kWidth, kHeight, 3, rgb.data()));
    EXPECT_TRUE(sandbox::isHighDynamicRangeFile(path));
    expectBottomRowFirst(sandbox::readHighDynamicRange(path), 0.01f);  // RGBE keeps 8 bits of mantissa
}

TEST(HighDynamicRange, OpenExrFileIsReadBottomRowFirst) {
    TempDir dir;
    const std::string path = dir / "sky.exr";
    std::vector<Imf::Rgba> pixels;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec3 c = fileColour(x, y);
            pixels.emplace_back(c.r, c.g, c.b, 1.0f);
        }
    {
        Imf::RgbaOutputFile file(path.c_str(), kWidth, kHeight, Imf::WRITE_RGBA);
        file.setFrameBuffer(pixels.data(), 1, kWidth);
        file.writePixels(kHeight);
    }
    expectBottomRowFirst(sandbox::readHighDynamicRange(path), 0.001f);  // half floats
}

TEST(HighDynamicRange, BadFilesNameTheFile) {
    TempDir dir;
    const std::string broken = dir / "broken.exr";
    std::ofstream(broken) << "not an exr";
    for (const std::string& path : {broken, dir / "missing.hdr", dir / "photo.png"}) {
        try {
            sandbox::readHighDynamicRange(path);
            ADD_FAILURE() << path << " was read";
        } catch (const sandbox::FileError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    EXPECT_FALSE(sandbox::isHighDynamicRangeFile(dir / "photo.png"));
    EXPECT_FALSE(sandbox::isHighDynamicRangeFile("folder.hdr/photo"));
}

TEST(HighDynamicRange, ToneMappingIsReinhardThenGamma) {
    ImageF image(4, 1);
    const float values[4] = {0.0f, 1.0f, 3.0f, -2.0f};
    for (int x = 0; x < 4; ++x) image.set(x, 0, {values[x], values[x], values[x], 1.0f});
    image.set(0, 0, {NAN, INFINITY, 0.0f, 1.0f});
    constexpr float kStops = 1.0f, kGamma = 2.2f;
    const sandbox::Image out = sandbox::toneMapped(image, kStops, kGamma);
    for (int x = 1; x < 3; ++x) {
        const float c = values[x] * 2.0f;  // one stop brighter
        const int want = int(std::lround(std::pow(c / (1.0f + c), 1.0f / kGamma) * 255.0f));
        EXPECT_EQ(out.at(x, 0).r, want) << "value " << values[x];
    }
    EXPECT_EQ(out.at(3, 0).r, 0) << "negative light";
    EXPECT_EQ(out.at(0, 0).r, 0) << "NaN";
    EXPECT_EQ(out.at(0, 0).g, 0) << "Inf";
    EXPECT_EQ(out.at(0, 0).a, 255);
}
