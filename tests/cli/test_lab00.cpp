// Lab 00 rendered headlessly, checked pixel by pixel against a ray-cast oracle of its scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "image/image.h"
#include "lab_runner.h"
#include "00_hello/scene.h"

using namespace sandbox;
using sandbox::testing::runLabProcess;
using sandbox::testing::TempDir;

namespace {

constexpr int kWidth = 160, kHeight = 120;  // not square: catches aspect mistakes
constexpr int kProbeStep = 2;               // probe every other pixel in x and y
constexpr float kEdgeMarginPixels = 1.5f;   // probes this close to an edge are skipped
constexpr int kColourTolerance = 1;         // of 255
constexpr int kGreyTolerance = 2;           // of 255: depth is quantised twice

struct Hit {
    int card;
    float viewDistance;  // along the view axis
};

// Which card a ray through pixel position (x, y) (bottom-up, pixel units) meets:
// the nearest one when depthTest, else the last one drawn.
std::optional<Hit> castRay(float x, float y, bool depthTest) {
    const glm::mat4 view = glm::lookAt(hello::kEye, hello::kTarget, glm::vec3(0, 1, 0));
    const glm::mat4 proj =
        glm::perspective(glm::radians(hello::kFovYDegrees), float(kWidth) / kHeight, hello::kNear, hello::kFar);
    const glm::vec4 viewport(0, 0, kWidth, kHeight);
    const glm::vec3 a = glm::unProject(glm::vec3(x, y, 0.0f), view, proj, viewport);  // world space
    const glm::vec3 b = glm::unProject(glm::vec3(x, y, 1.0f), view, proj, viewport);
    std::optional<Hit> result;
    for (int i = 0; i < int(hello::kCards.size()); ++i) {
        const hello::Card& c = hello::kCards[i];
        const float t = (c.centre.z - a.z) / (b.z - a.z);  // cards lie in planes z = const
        const glm::vec3 p = a + t * (b - a);
        if (std::abs(p.x - c.centre.x) > c.halfSize.x || std::abs(p.y - c.centre.y) > c.halfSize.y) continue;
        const float distance = hello::kEye.z - c.centre.z;
        if (!result || !depthTest || distance < result->viewDistance) result = Hit{i, distance};
    }
    return result;
}

// The oracle's answer at a pixel centre, or nothing when an edge is within the margin.
std::optional<std::optional<Hit>> stableRay(int px, int py, bool depthTest) {
    const auto centre = castRay(px + 0.5f, py + 0.5f, depthTest);
    for (float dx : {-kEdgeMarginPixels, kEdgeMarginPixels})
        for (float dy : {-kEdgeMarginPixels, kEdgeMarginPixels}) {
            const auto n = castRay(px + 0.5f + dx, py + 0.5f + dy, depthTest);
            if (n.has_value() != centre.has_value() || (n && n->card != centre->card)) return std::nullopt;
        }
    return centre;
}

glm::ivec3 to8bit(glm::vec3 c) { return glm::ivec3(glm::round(c * 255.0f)); }

int maxChannelDiff(glm::u8vec4 got, glm::ivec3 want) {
    const glm::ivec3 d = glm::abs(glm::ivec3(got) - want);
    return std::max({d.x, d.y, d.z});
}

Image renderView(const TempDir& dir, const std::string& view) {
    const std::string out = dir / (view + ".png");
    const ProcessResult r = runLabProcess(
        "00_hello", {"--headless", "--view", view, "--out", out,
                     "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight)});
    EXPECT_EQ(r.exitCode, 0) << r.describe(sandbox::testing::kLabTimeoutSeconds) << "\n" << r.err;
    return readPng(out);
}

// Checks every stable probe; returns how many probes hit each card (index 3: background).
std::array<int, 4> checkColours(const Image& image, bool depthTest) {
    std::array<int, 4> hits{};
    for (int py = 0; py < kHeight; py += kProbeStep)
        for (int px = 0; px < kWidth; px += kProbeStep) {
            const auto ray = stableRay(px, py, depthTest);
            if (!ray) continue;
            const glm::vec3 want = *ray ? hello::kCards[(*ray)->card].colour : hello::kClearColour;
            ++hits[*ray ? (*ray)->card : 3];
            EXPECT_LE(maxChannelDiff(image.at(px, py), to8bit(want)), kColourTolerance)
                << "pixel (" << px << ", " << py << ") should be " << (*ray ? "card " + std::to_string((*ray)->card) : "background");
        }
    return hits;
}

}  // namespace

TEST(Lab00, ColourViewNearestCardWins) {
    TempDir dir;
    const Image image = renderView(dir, "color");
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    const auto hits = checkColours(image, true);
    for (int count : hits) EXPECT_GT(count, 20) << "the probes must see every card and the background";
}

TEST(Lab00, NoDepthViewLastDrawnWins) {
    TempDir dir;
    const Image image = renderView(dir, "no_depth");
    const auto hits = checkColours(image, false);
    for (int count : hits) EXPECT_GT(count, 20);
    // Where red (nearest) and blue (farthest) overlap, blue must win without the depth test.
    const auto overlap = stableRay(kWidth / 2, kHeight / 2, false);
    ASSERT_TRUE(overlap && *overlap);
    EXPECT_EQ((*overlap)->card, 2);
}

TEST(Lab00, DepthViewIsLinearViewDistance) {
    TempDir dir;
    const Image image = renderView(dir, "depth");
    int probes = 0;
    for (int py = 0; py < kHeight; py += kProbeStep)
        for (int px = 0; px < kWidth; px += kProbeStep) {
            const auto ray = stableRay(px, py, true);
            if (!ray) continue;
            const float grey =
                *ray ? ((*ray)->viewDistance - hello::kNear) / (hello::kFar - hello::kNear) : hello::kDepthClearColour.r;
            EXPECT_LE(maxChannelDiff(image.at(px, py), to8bit(glm::vec3(grey))), kGreyTolerance)
                << "pixel (" << px << ", " << py << ")";
            ++probes;
        }
    EXPECT_GT(probes, 500);
}

TEST(Lab00, EglAndOSMesaAgreeWithin1Of255) {
    TempDir dir;
    for (const std::string view : {"color", "no_depth", "depth"}) {
        Image images[2];
        const char* backends[2] = {"egl", "osmesa"};
        for (int b = 0; b < 2; ++b) {
            const std::string out = dir / (view + "-" + backends[b] + ".png");
            const ProcessResult r = runLabProcess("00_hello", {"--gl", backends[b], "--view", view, "--out", out});
            ASSERT_EQ(r.exitCode, 0) << backends[b] << ": " << r.err;
            images[b] = readPng(out);
        }
        ASSERT_EQ(images[0].width, images[1].width);
        int worst = 0;
        for (size_t i = 0; i < images[0].pixels.size(); ++i)
            worst = std::max(worst, std::abs(int(images[0].pixels[i]) - int(images[1].pixels[i])));
        EXPECT_LE(worst, 1) << view;
    }
}
