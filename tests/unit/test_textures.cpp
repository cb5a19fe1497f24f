// Procedural images and the CPU side of the cube-map and lat-long conventions. The
// oracles here are written from the documented conventions (texture/texture.h) and GL's
// cube-map table, not from the library's own helpers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "core/error.h"
#include "cube_views.h"
#include "texture/procedural.h"
#include "texture/texture.h"

using sandbox::Image;
using sandbox::testing::kCubeFaceViews;

namespace {

const glm::u8vec4 kA{250, 10, 10, 255};
const glm::u8vec4 kB{10, 10, 250, 255};

// ---- oracle: GL 3.3 core specification, table 3.21 (cube map face selection) ----
//   major axis  face  sc    tc    ma
//   +rx         0     -rz   -ry   rx
//   -rx         1     +rz   -ry   rx
//   +ry         2     +rx   +rz   ry
//   -ry         3     +rx   -rz   ry
//   +rz         4     +rx   -ry   rz
//   -rz         5     -rx   -ry   rz
//   s = (sc / |ma| + 1) / 2,  t = (tc / |ma| + 1) / 2
struct CubeLookup {
    int face;
    float s, t;
};
CubeLookup glCubeLookup(glm::vec3 r) {
    const glm::vec3 a = glm::abs(r);
    int face;
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        ma = a.x;
        if (r.x > 0) std::tie(face, sc, tc) = std::make_tuple(0, -r.z, -r.y);
        else         std::tie(face, sc, tc) = std::make_tuple(1, +r.z, -r.y);
    } else if (a.y >= a.z) {
        ma = a.y;
        if (r.y > 0) std::tie(face, sc, tc) = std::make_tuple(2, +r.x, +r.z);
        else         std::tie(face, sc, tc) = std::make_tuple(3, +r.x, -r.z);
    } else {
        ma = a.z;
        if (r.z > 0) std::tie(face, sc, tc) = std::make_tuple(4, +r.x, -r.y);
        else         std::tie(face, sc, tc) = std::make_tuple(5, -r.x, -r.y);
    }
    return {face, (sc / ma + 1) / 2, (tc / ma + 1) / 2};
}

// The face Image pixel holding (s, t), from texture.h: s = (x + 0.5) / N, t = 1 - (y + 0.5) / N.
glm::ivec2 facePixel(float s, float t, int n) {
    return {std::min(int(s * n), n - 1), std::min(int((1 - t) * n), n - 1)};
}

// Lat-long convention from texture.h: u = 0.5 is -Z, 0.75 is +X; v = 0 down, 1 up.
glm::vec3 latLongToDirection(float u, float v) {
    const float azimuth = (u - 0.5f) * 2 * glm::pi<float>();
    const float elevation = (v - 0.5f) * glm::pi<float>();
    return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
            -std::cos(elevation) * std::cos(azimuth)};
}

int channelGap(glm::u8vec4 a, glm::u8vec4 b) {
    int gap = 0;
    for (int c = 0; c < 4; ++c) gap = std::max(gap, std::abs(int(a[c]) - int(b[c])));
    return gap;
}

}  // namespace

// ---- checker ----

TEST(Procedural, CheckerParity) {
    const int size = 64, squares = 8, side = size / squares;
    const Image image = sandbox::makeChecker(size, squares, kA, kB);
    ASSERT_EQ(image.width, size);
    ASSERT_EQ(image.height, size);
    // Hand-picked corners: bottom-left square is A, its right and upper neighbours B.
    EXPECT_EQ(image.at(0, 0), kA);
    EXPECT_EQ(image.at(side, 0), kB);
    EXPECT_EQ(image.at(0, side), kB);
    EXPECT_EQ(image.at(side, side), kA);
    EXPECT_EQ(image.at(size - 1, 0), kB);         // square (7, 0)
    EXPECT_EQ(image.at(size - 1, size - 1), kA);  // square (7, 7)
    // Every square's centre and corners alternate like a chess board.
    for (int j = 0; j < squares; ++j)
        for (int i = 0; i < squares; ++i) {
            const glm::u8vec4 expected = (i % 2 == j % 2) ? kA : kB;
            for (glm::ivec2 p : {glm::ivec2(i * side + side / 2, j * side + side / 2),
                                 glm::ivec2(i * side, j * side),
                                 glm::ivec2(i * side + side - 1, j * side + side - 1)})
                EXPECT_EQ(image.at(p.x, p.y), expected) << "square " << i << ", " << j;
        }
}

// ---- bricks ----

TEST(Procedural, BricksMortarLowBricksHigh) {
    const int size = 128;
    const sandbox::BrickPattern pattern;  // 8 rows, 4 per row: cells of 32 x 16
    const int cellW = size / pattern.bricksPerRow, cellH = size / pattern.rows;
    const Image image = sandbox::makeBricksHeight(size, pattern);

    auto height = [&](int x, int y) {
        const glm::u8vec4 c = image.at(x, y);
        EXPECT_EQ(c.r, c.g);
        EXPECT_EQ(c.r, c.b);
        EXPECT_EQ(c.a, 255);
        return int(c.r);
    };
    const int brickCentreX = pattern.mortarWidth + (cellW - pattern.mortarWidth) / 2;
    const int brickCentreY = pattern.mortarWidth + (cellH - pattern.mortarWidth) / 2;
    EXPECT_EQ(height(0, 0), sandbox::kBrickMortarHeight);              // bottom-left mortar
    EXPECT_EQ(height(brickCentreX, 0), sandbox::kBrickMortarHeight);   // horizontal joint
    EXPECT_EQ(height(0, brickCentreY), sandbox::kBrickMortarHeight);   // vertical joint
    EXPECT_EQ(height(brickCentreX, brickCentreY), sandbox::kBrickTopHeight);
    // The second course is offset by half a brick: its vertical joint is at cellW / 2,
    // which is the middle of a brick in the first course.
    const int secondCourseY = cellH + brickCentreY;
    EXPECT_EQ(height(cellW / 2, secondCourseY), sandbox::kBrickMortarHeight);
    EXPECT_EQ(height(cellW / 2, brickCentreY), sandbox::kBrickTopHeight);
    // The bevel: just inside the mortar the brick is part way up.
    const int bevelHeight = height(pattern.mortarWidth, brickCentreY);
    EXPECT_GT(bevelHeight, sandbox::kBrickMortarHeight);
    EXPECT_LT(bevelHeight, sandbox::kBrickTopHeight);
}

// ---- labelled cube faces ----

TEST(Procedural, LabelledCubeFacesHaveDistinctColoursAndLabels) {
    const int n = 64;
    const auto faces = sandbox::makeLabelledCubeFaces(n);
    std::set<std::tuple<int, int, int>> colours;
    for (int f = 0; f < 6; ++f) {
        ASSERT_EQ(faces[f].width, n);
        ASSERT_EQ(faces[f].height, n);
        const glm::u8vec4 c = sandbox::kCubeFaceColours[f];
        colours.insert({c.r, c.g, c.b});
        int labelPixels = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) labelPixels += faces[f].at(x, y) == sandbox::kCubeLabelColour;
        EXPECT_GT(labelPixels, n * n / 50) << "face " << f << " has no visible label";
        EXPECT_LT(labelPixels, n * n / 4) << "face " << f << " is mostly label";
    }
    EXPECT_EQ(colours.size(), 6u);
    // "+X" and "-X" labels differ (the '+' has a vertical stroke), not just the colours.
    auto labelMask = [&](const Image& face) {
        std::vector<bool> mask;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) mask.push_back(face.at(x, y) == sandbox::kCubeLabelColour);
        return mask;
    };
    EXPECT_NE(labelMask(faces[0]), labelMask(faces[1]));
}

// The marker sits top-left as seen from inside the cube in a right-handed world
// (procedural.h): the viewer's right is forward x up. Each face is found, and its pixel
// located, by GL's own table, so a wrong mirror, flip or face order fails here.
TEST(Procedural, LabelledCubeMarkerIsTopLeftSeenFromInside) {
    const int n = 64;
    const auto faces = sandbox::makeLabelledCubeFaces(n);
    static_assert(kCubeFaceViews.size() == 6);
    const float corner = 0.75f;  // the marker's centre, in view coordinates -1..1
    for (int f = 0; f < 6; ++f) {
        const sandbox::testing::CubeFaceView& view = kCubeFaceViews[f];
        auto colourSeen = [&](float across, float upwards) {
            const CubeLookup hit = glCubeLookup(view.forward + across * view.right() + upwards * view.up);
            EXPECT_EQ(hit.face, f);
            const glm::ivec2 p = facePixel(hit.s, hit.t, n);
            return faces[hit.face].at(p.x, p.y);
        };
        const glm::u8vec4 background = sandbox::kCubeFaceColours[f];
        EXPECT_EQ(colourSeen(-corner, +corner), sandbox::kCubeLabelColour) << "face " << f << " top-left";
        EXPECT_EQ(colourSeen(+corner, +corner), background) << "face " << f << " top-right";
        EXPECT_EQ(colourSeen(-corner, -corner), background) << "face " << f << " bottom-left";
        EXPECT_EQ(colourSeen(+corner, -corner), background) << "face " << f << " bottom-right";
    }
}

// ---- sky ----

TEST(Procedural, SkyHasGroundGradientAndSun) {
    const int w = 256, h = 128;
    const Image sky = sandbox::makeSkyEquirect(w, h);
    auto atUV = [&](float u, float v) { return sky.at(int(u * w), int(v * h)); };

    EXPECT_EQ(atUV(0.3f, 0.25f), sandbox::kSkyGroundColour);
    EXPECT_EQ(atUV(0.9f, 0.01f), sandbox::kSkyGroundColour);
    // Near the zenith and just above the horizon (the sun is elsewhere).
    EXPECT_LE(channelGap(sky.at(10, h - 1), sandbox::kSkyZenithColour), 2);
    EXPECT_LE(channelGap(sky.at(10, h / 2), sandbox::kSkyHorizonColour), 4);
    // The sun: azimuth clockwise from -Z (u = 0.5) in u, elevation in v.
    const float sunU = 0.5f + sandbox::kSkySunAzimuthDegrees / 360.0f;
    const float sunV = 0.5f + sandbox::kSkySunElevationDegrees / 180.0f;
    EXPECT_EQ(atUV(sunU, sunV), sandbox::kSkySunColour);
    EXPECT_NE(atUV(sunU + 0.25f, sunV), sandbox::kSkySunColour);
    // Azimuth 45 degrees clockwise from -Z is between -Z and +X.
    const glm::vec3 sunDirection = latLongToDirection(sunU, sunV);
    EXPECT_GT(sunDirection.x, 0.0f);
    EXPECT_LT(sunDirection.z, 0.0f);
}

// ---- the lat-long convention ----

TEST(Equirectangular, LibraryConventionHelpersAgreeWithTheDocumentation) {
    EXPECT_LT(glm::length(sandbox::latLongDirection({0.5f, 0.5f}) - glm::vec3(0, 0, -1)), 1e-5f);
    EXPECT_LT(glm::length(sandbox::latLongDirection({0.75f, 0.5f}) - glm::vec3(1, 0, 0)), 1e-5f);
    EXPECT_LT(glm::length(sandbox::latLongDirection({0.25f, 0.5f}) - glm::vec3(-1, 0, 0)), 1e-5f);
    EXPECT_LT(glm::length(sandbox::latLongDirection({0.3f, 1.0f}) - glm::vec3(0, 1, 0)), 1e-5f);
    const glm::vec2 uv = sandbox::directionToLatLong(glm::vec3(0.3f, -0.4f, 0.5f));
    EXPECT_LT(glm::length(sandbox::latLongDirection(uv) - glm::normalize(glm::vec3(0.3f, -0.4f, 0.5f))), 1e-5f);
}

