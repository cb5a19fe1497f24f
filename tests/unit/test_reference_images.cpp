// Which shipped reference image the window shows for a view (app/reference_images.h): the
// largest one named <view>_<W>x<H>_f<N>.png, never one rendered with --set values or of
// another view whose name starts the same.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <cstdint>
#include <cstdio>
#include <string>

#include "app/reference_images.h"
#include "temp_dir.h"

namespace {

// SANDBOX_ROOT points at a folder for the test's lifetime.
class RootAt {
public:
    explicit RootAt(const std::string& root) {
        if (const char* old = std::getenv("SANDBOX_ROOT")) old_ = old;
        setenv("SANDBOX_ROOT", root.c_str(), 1);
    }
    ~RootAt() { old_.empty() ? unsetenv("SANDBOX_ROOT") : setenv("SANDBOX_ROOT", old_.c_str(), 1); }

private:
    std::string old_;
};

constexpr const char* kImages = "tests/graded/reference-images/01_diffuse/";

TEST(ShippedReference, TheLargestOfTheViewWithDefaultSettings) {
    sandbox::testing::TempDir dir;
    const RootAt root(dir.path().string());
    for (const char* name : {"shaded_320x240_f1.png", "shaded_640x480_f2.png", "shaded_1024x1024_f1_0badf00d.png",
                             "shaded_big_f1.png", "shaded_800x600_f1.png.bak", "shaded_extra_2000x2000_f1.png",
                             "shaded_0x10_f1.png"})
        dir.write(kImages + std::string(name), "not read");
    const auto found = sandbox::shippedReference("01_diffuse", "shaded");
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(std::filesystem::path(found->path).filename(), "shaded_640x480_f2.png");
    EXPECT_EQ(found->settings.width, 640);
    EXPECT_EQ(found->settings.height, 480);
    EXPECT_EQ(found->settings.frames, 2);
    EXPECT_TRUE(found->settings.sets.empty());
    // The name it was written under, as the grader names it.
    EXPECT_EQ(sandbox::referenceImageName("01_diffuse", "shaded", found->settings), "01_diffuse/shaded_640x480_f2.png");
}

TEST(ShippedReference, NoneForAViewWithoutOneOrALabWithout) {
    sandbox::testing::TempDir dir;
    const RootAt root(dir.path().string());
    dir.write(kImages + std::string("shaded_320x240_f1.png"), "not read");
    EXPECT_FALSE(sandbox::shippedReference("01_diffuse", "falloff").has_value());
    EXPECT_FALSE(sandbox::shippedReference("01_diffuse", "shade").has_value());
    EXPECT_FALSE(sandbox::shippedReference("02_specular", "shaded").has_value());
}

TEST(ReferenceImageName, SetValuesAddTheirFnv1aHash) {
    sandbox::RenderSettings settings;
    settings.width = 64;
    settings.height = 32;
    settings.sets = {"kd=1"};
    // FNV-1a of "kd=1\n", computed by its definition here.
    std::uint32_t hash = 2166136261u;
    for (const char c : std::string("kd=1\n")) hash = (hash ^ std::uint8_t(c)) * 16777619u;
    char hex[16];
    std::snprintf(hex, sizeof hex, "%08x", hash);
    EXPECT_EQ(sandbox::referenceImageName("01_diffuse", "shaded", settings),
              std::string("01_diffuse/shaded_64x32_f1_") + hex + ".png");
}

}  // namespace
