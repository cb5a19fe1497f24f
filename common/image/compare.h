#pragma once
// Comparing a rendered image with a reference, tolerant of what differs between correct
// GL implementations: rounding (a few levels per channel) and rasterisation (an edge one
// pixel over). The idea is dEQP's position-deviation check: a pixel is accepted when a
// matching colour exists somewhere near it in the other image.
#include <string>

#include "image/image.h"

namespace sandbox {

struct CompareOptions {
    // Largest difference per channel (0..255) still counted as a match. Drivers round
    // colour, blending and interpolation differently by a level or two.
    int channelTolerance = 3;
    // How far (in pixels, Chebyshev distance: the (2n+1)x(2n+1) square around a pixel)
    // the matching colour may be. 1 accepts an edge rasterised one pixel over.
    int edgeShift = 1;
    // Compare alpha as well as RGB. Turn off for pictures whose alpha means nothing.
    bool compareAlpha = true;
};

// The share of a view's pixels that may be bad (see compareImages) with the view still
// matching: none. A wrong formula may change only a highlight or a rim, a few pixels, and
// correct files on one driver match to the pixel within the tolerances above.
inline constexpr double kToleratedBadPixelShare = 0.0;

struct CompareResult {
    int width = 0;
    int height = 0;
    int badPixels = 0;       // pixels that failed the neighbourhood match (see compareImages)
    int maxChannelDiff = 0;  // largest |expected - actual| of any channel, same pixel, no shift
    double meanAbsDiff = 0;  // mean of |expected - actual| over all compared channels, no shift
    bool sizeMismatch = false;
    std::string message;     // one line: what happened, for test output and the grader
    // Heat map, same size: black where the pixel passed; bad pixels from red (just over
    // the tolerance) through yellow to white (255 apart), so every bad pixel stands out.
    Image diff;

    bool passed() const {
        return !sizeMismatch && badPixels <= kToleratedBadPixelShare * double(width) * double(height);
    }
};

// A pixel (x, y) is bad when
//   actual(x, y) matches no expected pixel within edgeShift of (x, y), OR
//   expected(x, y) matches no actual pixel within edgeShift of (x, y),
// where "matches" means every compared channel is within channelTolerance. Checking both
// ways makes the result symmetric and catches thin features missing from either image.
// Images of different sizes give a failed result with sizeMismatch set and every pixel
// of the larger extent counted bad; they never throw.
CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options = {});

// The largest difference of any channel (RGBA) at the same pixel: for "two back-ends
// agree within 1/255". Throws std::invalid_argument when the sizes differ.
int maxAbsDifference(const Image& a, const Image& b);

}  // namespace sandbox
