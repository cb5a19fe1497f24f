// Lab 06's distortion view in numbers ("容易出现变形, 特别是上面和下面的部分"): how many texels of
// each encoding cover one steradian. The lat-long map's grow without bound towards the poles;
// the cube map's stay within 3 sqrt 3 (~5.2) of each other over a face. Each texel's solid angle
// is that of the spherical quadrilateral of its four corners' directions (texture.h's lat-long
// convention; GL's cube table, cube_views.h), not a formula of the encodings' Jacobians.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "cube_views.h"
#include "texture/texture.h"

namespace {

// The sizes lab 06 uses (scene.h: kPanoramaWidth x kPanoramaHeight, kFaceSize).
constexpr int kLatLongWidth = 1024, kLatLongHeight = 512;
constexpr int kFaceSize = 256;
// A cube corner's texel covers 1 / (3 sqrt 3) of a face centre's solid angle.
const double kCubeLimit = 3.0 * std::sqrt(3.0);
// ... which the corner texel of a kFaceSize face, its centre 1/512 from the corner, nearly reaches.
constexpr double kLeastCubeRatio = 5.0;
// The texels next to the poles cover about cos(89.8 degrees) of an equator texel's solid angle.
constexpr double kLeastPolarGrowth = 100.0;

// Solid angle of the spherical triangle (a, b, c), unit vectors (Van Oosterom and Strackee).
double triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const double numerator = std::abs(glm::dot(a, glm::cross(b, c)));
    const double denominator = 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
    return 2.0 * std::atan2(numerator, denominator);
}
// ... of a quadrilateral, corners in order around it (any direction lengths).
double quad(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d) {
    a = glm::normalize(a), b = glm::normalize(b), c = glm::normalize(c), d = glm::normalize(d);
    return triangle(a, b, c) + triangle(a, c, d);
}

// The solid angle of lat-long texel row y (every texel of a row is alike).
double latLongTexel(int y) {
    const auto at = [](double x, double row) {
        return glm::dvec3(sandbox::latLongDirection({float(x / kLatLongWidth), float(row / kLatLongHeight)}));
    };
    return quad(at(0, y), at(1, y), at(1, y + 1), at(0, y + 1));
}

}  // namespace

TEST(EnvironmentEncodings, LatLongTexelsCrowdTowardsThePoles) {
    const int equator = kLatLongHeight / 2;
    double previous = 0.0;
    for (int y = equator; y < kLatLongHeight; ++y) {  // from the horizon up (the lower half is its mirror)
        const double perSteradian = 1.0 / latLongTexel(y);
        EXPECT_GT(perSteradian, previous) << "row " << y << ": no more texels per steradian than the row below";
        previous = perSteradian;
    }
    const double growth = latLongTexel(equator) / latLongTexel(kLatLongHeight - 1);
    EXPECT_GT(growth, kLeastPolarGrowth) << "the top row's texels per steradian over the horizon's";
    EXPECT_NEAR(latLongTexel(0), latLongTexel(kLatLongHeight - 1), 1e-3 * latLongTexel(0)) << "the poles alike";
}

TEST(EnvironmentEncodings, CubeTexelsStayWithinAFactorOfFive) {
    for (int face = 0; face < 6; ++face) {
        double least = INFINITY, most = 0.0;
        const auto at = [&](int x, int y) {
            return glm::dvec3(sandbox::testing::glFaceDirection(face, float(x) / kFaceSize, float(y) / kFaceSize));
        };
        for (int y = 0; y < kFaceSize; ++y)
            for (int x = 0; x < kFaceSize; ++x) {
                const double omega = quad(at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1));
                least = std::min(least, omega), most = std::max(most, omega);
            }
        const double ratio = most / least;
        EXPECT_LE(ratio, kCubeLimit) << "face " << face;
        EXPECT_GT(ratio, kLeastCubeRatio) << "face " << face << ": a corner's texel is ~5 times smaller than the centre's";
    }
}
