// Image storage, PNG files (and their orientation) and the tolerant image comparison.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>

#include "core/error.h"
#include "image/compare.h"
#include "image/image.h"
#include "png_file.h"
#include "temp_dir.h"
#include "thrown_message.h"

using sandbox::CompareOptions;
using sandbox::CompareResult;
using sandbox::FileError;
using sandbox::Image;
using sandbox::testing::TempDir;
using sandbox::testing::TopDownPng;

namespace {

const glm::u8vec4 kRed{255, 0, 0, 255};
const glm::u8vec4 kBlue{0, 0, 255, 255};
const glm::u8vec4 kWhite{255, 255, 255, 255};
const glm::u8vec4 kBlack{0, 0, 0, 255};

// A picture with several colours and an alpha ramp, so any mix-up shows.
Image makeGradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.set(x, y, glm::u8vec4(x * 255 / (w - 1), y * 255 / (h - 1), (x * y) % 256, 128 + x % 128));
    return image;
}

// Left of column `edge` is `left`, the rest `right`.
Image makeVerticalEdge(int w, int h, int edge, glm::u8vec4 left, glm::u8vec4 right) {
    Image image(w, h, right);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < edge; ++x) image.set(x, y, left);
    return image;
}

// The FileError's message; a test failure when `action` throws none.
template <typename F>
std::string fileErrorMessage(F&& action) {
    const std::string message = sandbox::testing::thrownMessage<FileError>(std::forward<F>(action));
    if (message.empty()) ADD_FAILURE() << "no FileError thrown";
    return message;
}

}  // namespace

// ---- Image ----

TEST(Image, ConstructorFillsAndSetChangesOnePixel) {
    Image image(3, 2, kBlue);
    EXPECT_EQ(image.pixels.size(), 3u * 2u * 4u);
    image.set(2, 1, kRed);
    EXPECT_EQ(image.at(2, 1), kRed);
    EXPECT_EQ(image.at(0, 0), kBlue);
    // Row 0 first, 4 bytes per pixel: (2, 1) starts at (1 * 3 + 2) * 4.
    EXPECT_EQ(image.pixels[(1 * 3 + 2) * 4 + 0], 255);
    EXPECT_THROW(image.at(3, 0), std::out_of_range);
}

TEST(Image, FloatImageKeepsValuesOutsideZeroToOne) {
    sandbox::ImageF image(2, 2, glm::vec4(0.25f));
    image.set(1, 0, glm::vec4(-1.0f, 2.5f, 0.0f, 1.0f));
    EXPECT_EQ(image.at(1, 0), glm::vec4(-1.0f, 2.5f, 0.0f, 1.0f));
    EXPECT_EQ(image.at(0, 1), glm::vec4(0.25f));
}

// ---- PNG files ----

TEST(Png, RoundTripKeepsEveryPixel) {
    const TempDir folder;
    const std::string file = folder / "nested/folder/gradient.png";  // folders made by writePng
    const Image original = makeGradient(17, 9);
    sandbox::writePng(file, original);
    EXPECT_EQ(sandbox::readPng(file), original);
}

TEST(Png, TopOfImageIsFirstRowOfFile) {
    const int w = 8, h = 6;
    Image image(w, h, kBlack);
    image.set(0, h - 1, kRed);  // top-left: highest y, lowest x (rows are bottom-up)
    const TempDir folder;
    const std::string file = folder / "marker.png";
    sandbox::writePng(file, image);

    // Decode with stb directly: rows come top row first, which is how every viewer shows it.
    const TopDownPng png(file);
    ASSERT_TRUE(png.loaded()) << png.error();
    ASSERT_EQ(png.width(), w);
    ASSERT_EQ(png.height(), h);
    EXPECT_EQ(png.at(0, 0), kRed) << "marker must be in the file's first (top) row";
    EXPECT_EQ(png.at(0, h - 1), kBlack);
    EXPECT_EQ(png.at(w - 1, 0), kBlack);
}

TEST(Png, MissingFileThrowsFileErrorNamingIt) {
    const TempDir folder;
    const std::string path = folder / "does_not_exist.png";
    const std::string message = fileErrorMessage([&] { sandbox::readPng(path); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(Png, CorruptFileThrowsFileErrorNamingIt) {
    const TempDir folder;
    const std::string path = folder / "garbage.png";
    std::ofstream(path, std::ios::binary) << "this is not an image \x01\x02\x03\xff";
    const std::string message = fileErrorMessage([&] { sandbox::readPng(path); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(Png, UnwritablePathThrowsFileErrorNamingIt) {
    const TempDir folder;
    const std::string blocker = folder / "a_file";
    std::ofstream(blocker) << "x";
    const std::string path = folder / "a_file/image.png";  // parent is a file
    const std::string message = fileErrorMessage([&] { sandbox::writePng(path, Image(2, 2)); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
}

// ---- compareImages ----

TEST(Compare, IdenticalImagesPass) {
    const Image image = makeGradient(32, 16);
    const CompareResult r = sandbox::compareImages(image, image);
    EXPECT_TRUE(r.passed()) << r.message;
    EXPECT_EQ(r.badPixels, 0);
    EXPECT_EQ(r.maxChannelDiff, 0);
    EXPECT_EQ(r.meanAbsDiff, 0.0);
    EXPECT_EQ(r.width, 32);
    EXPECT_EQ(r.height, 16);
}

TEST(Compare, EdgeShiftedByOnePixelPasses) {
    const Image expected = makeVerticalEdge(20, 10, 10, kRed, kBlue);
    const Image actual = makeVerticalEdge(20, 10, 11, kRed, kBlue);
    const CompareResult r = sandbox::compareImages(expected, actual);
    EXPECT_TRUE(r.passed()) << r.message;
    EXPECT_EQ(r.maxChannelDiff, 255) << "the plain difference still sees the moved column";
    // And symmetrically.
    EXPECT_TRUE(sandbox::compareImages(actual, expected).passed());
}

TEST(Compare, EdgeShiftedByThreePixelsFails) {
    const Image expected = makeVerticalEdge(20, 10, 10, kRed, kBlue);
    const Image actual = makeVerticalEdge(20, 10, 13, kRed, kBlue);
    const CompareResult r = sandbox::compareImages(expected, actual);
    EXPECT_FALSE(r.passed());
    // Columns 10, 11, 12 differ. Column 10's red has red one pixel left in `expected`, but
    // its expected blue has no blue within a pixel in `actual`; so every column is bad.
    EXPECT_EQ(r.badPixels, 3 * 10);
    for (int x = 10; x <= 12; ++x) EXPECT_NE(r.diff.at(x, 5), kBlack) << "column " << x;
}

TEST(Compare, SinglePixelOfDifferentColourFails) {
    const Image expected(16, 16, kBlue);
    Image actual = expected;
    actual.set(5, 7, kRed);
    const CompareResult r = sandbox::compareImages(expected, actual);
    EXPECT_FALSE(r.passed());
    EXPECT_EQ(r.badPixels, 1);
    EXPECT_EQ(r.maxChannelDiff, 255);
}

TEST(Compare, ThinLineMissingFromActualFails) {
    // Only the expected -> actual direction can catch this: the line's neighbours match.
    Image expected(16, 16, kBlue);
    for (int y = 0; y < 16; ++y) expected.set(8, y, kWhite);
    const Image actual(16, 16, kBlue);
    const CompareResult r = sandbox::compareImages(expected, actual);
    EXPECT_EQ(r.badPixels, 16);
    EXPECT_EQ(sandbox::compareImages(actual, expected).badPixels, 16);
}

TEST(Compare, ToleranceBoundary) {
    const CompareOptions options;  // defaults: tolerance 3
    const glm::u8vec4 base{100, 100, 100, 255};
    const Image expected(8, 8, base);

    Image atTolerance = expected;
    atTolerance.set(3, 3, base + glm::u8vec4(options.channelTolerance, 0, 0, 0));
    EXPECT_TRUE(sandbox::compareImages(expected, atTolerance, options).passed());

    Image overTolerance = expected;
    overTolerance.set(3, 3, base - glm::u8vec4(0, 0, options.channelTolerance + 1, 0));
    const CompareResult r = sandbox::compareImages(expected, overTolerance, options);
    EXPECT_EQ(r.badPixels, 1);
    EXPECT_EQ(r.maxChannelDiff, options.channelTolerance + 1);
}

TEST(Compare, AlphaCountsUnlessTurnedOff) {
    const Image expected(4, 4, glm::u8vec4(10, 20, 30, 255));
    const Image actual(4, 4, glm::u8vec4(10, 20, 30, 0));
    EXPECT_EQ(sandbox::compareImages(expected, actual).badPixels, 16);
    CompareOptions rgbOnly;
    rgbOnly.compareAlpha = false;
    EXPECT_TRUE(sandbox::compareImages(expected, actual, rgbOnly).passed());
}

TEST(Compare, MeanAbsDiffIsPlainPerChannelMean) {
    const Image expected(2, 1, glm::u8vec4(0, 0, 0, 0));
    Image actual = expected;
    actual.set(0, 0, glm::u8vec4(8, 0, 0, 0));  // 8 over 2 pixels * 4 channels
    EXPECT_DOUBLE_EQ(sandbox::compareImages(expected, actual).meanAbsDiff, 1.0);
}

TEST(Compare, SizeMismatchFailsWithoutThrowing) {
    const Image expected(8, 4);
    const Image actual(4, 8);
    CompareResult r;
    ASSERT_NO_THROW(r = sandbox::compareImages(expected, actual));
    EXPECT_FALSE(r.passed());
    EXPECT_TRUE(r.sizeMismatch);
    EXPECT_EQ(r.badPixels, r.width * r.height);
    EXPECT_EQ(r.diff.width, r.width);
    EXPECT_NE(r.message.find("8x4"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("4x8"), std::string::npos) << r.message;
}

TEST(Compare, DiffImageIsNonBlackExactlyWhereBad) {
    Image expected = makeVerticalEdge(24, 12, 12, kRed, kBlue);
    Image actual = makeVerticalEdge(24, 12, 13, kRed, kBlue);  // tolerated shift
    actual.set(3, 3, kWhite);                                 // bad
    actual.set(20, 8, kBlue + glm::u8vec4(0, 2, 0, 0));       // within tolerance
    actual.set(6, 10, glm::u8vec4(255, 0, 0, 255) - glm::u8vec4(10, 0, 0, 0));  // just bad
    const CompareResult r = sandbox::compareImages(expected, actual);
    EXPECT_EQ(r.badPixels, 2);
    ASSERT_EQ(r.diff.width, 24);
    ASSERT_EQ(r.diff.height, 12);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 24; ++x) {
            const bool shouldBeBad = (x == 3 && y == 3) || (x == 6 && y == 10);
            const glm::u8vec4 d = r.diff.at(x, y);
            const bool black = d.r == 0 && d.g == 0 && d.b == 0;
            EXPECT_EQ(!black, shouldBeBad) << "diff at (" << x << ", " << y << ")";
        }
    // A larger difference is brighter: white-vs-red outranks the 10-level miss.
    const glm::u8vec4 big = r.diff.at(3, 3), small = r.diff.at(6, 10);
    EXPECT_GT(int(big.r) + big.g + big.b, int(small.r) + small.g + small.b);
}

TEST(Compare, MaxAbsDifference) {
    const Image a(4, 4, glm::u8vec4(10, 10, 10, 255));
    Image b = a;
    b.set(1, 2, glm::u8vec4(10, 11, 10, 255));
    EXPECT_EQ(sandbox::maxAbsDifference(a, a), 0);
    EXPECT_EQ(sandbox::maxAbsDifference(a, b), 1);
    b.set(0, 0, glm::u8vec4(10, 10, 10, 200));
    EXPECT_EQ(sandbox::maxAbsDifference(a, b), 55);
    EXPECT_THROW(sandbox::maxAbsDifference(a, Image(4, 5)), std::invalid_argument);
}
