// Tests of tessellation by need (common/scene/tessellation.h): how many segments a sphere gets
// for its size on the screen, and that size. No GL: the meshes themselves are drawn in the
// labs' tests.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/tessellation.h"

namespace {

namespace scene = sandbox::scene;

constexpr int kMax = 128;
constexpr float kRadiusTolerance = 1e-3f;  // relative

float sagitta(int segments) { return 1.0f - std::cos(glm::pi<float>() / float(segments)); }

TEST(Tessellation, SegmentsKeepTheOutlineAndTheSurfaceWithinTheirErrors) {
    for (float pixels : {1.0f, 10.0f, 46.0f, 86.0f, 185.0f, 259.0f, 600.0f, 5000.0f}) {
        const int n = scene::sphereSegmentsFor(pixels, kMax);
        EXPECT_EQ(n % scene::kSphereSegmentStep, 0) << pixels;
        EXPECT_LE(n, kMax) << pixels;
        if (n == kMax) continue;
        EXPECT_LE(sagitta(n), scene::kSurfaceErrorFraction) << pixels;
        EXPECT_LE(pixels * sagitta(n), scene::kOutlineErrorPixels) << pixels;
        // the fewest: one step fewer breaks one of the two
        const int fewer = n - scene::kSphereSegmentStep;
        EXPECT_TRUE(sagitta(fewer) > scene::kSurfaceErrorFraction || pixels * sagitta(fewer) > scene::kOutlineErrorPixels)
            << pixels;
    }
}

TEST(Tessellation, LargerOnTheScreenNeverFewerSegments) {
    int last = 0;
    for (float pixels = 1.0f; pixels < 2000.0f; pixels *= 1.1f) {
        const int n = scene::sphereSegmentsFor(pixels, kMax);
        EXPECT_GE(n, last) << pixels;
        last = n;
    }
}

TEST(Tessellation, UnboundedSizesGetTheMost) {
    EXPECT_EQ(scene::sphereSegmentsFor(std::numeric_limits<float>::infinity(), kMax), kMax);
    EXPECT_EQ(scene::sphereSegmentsFor(std::numeric_limits<float>::quiet_NaN(), kMax),
              scene::sphereSegmentsFor(0.0f, kMax));
}

TEST(Tessellation, OnScreenRadiusOfASphereStraightAhead) {
    // The silhouette of a sphere of radius r at distance d ahead is a circle of angular radius
    // asin(r / d); a viewport h pixels high spans fovY.
    constexpr float kFovY = glm::radians(45.0f), kDistance = 3.5f, kRadius = 1.0f;
    constexpr int kHeight = 720;
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, kDistance), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(kFovY, 16.0f / 9.0f, 0.1f, 100.0f);
    const float expected = 0.5f * kHeight * std::tan(std::asin(kRadius / kDistance)) / std::tan(0.5f * kFovY);
    EXPECT_NEAR(scene::onScreenRadius(glm::vec3(0), kRadius, view, projection, kHeight), expected,
                kRadiusTolerance * expected);
    EXPECT_EQ(scene::onScreenRadius(glm::vec3(0, 0, kDistance), kRadius, view, projection, kHeight),
              std::numeric_limits<float>::infinity());
}

}  // namespace
