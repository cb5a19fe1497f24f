#include "image/compare.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace sandbox {
namespace {

constexpr int kMaxChannelValue = 255;
// Heat-map ramp: 0 black -> 1/3 red -> 2/3 yellow -> 1 white. Bad pixels start at red so
// even a difference just over the tolerance is plainly visible on black.
constexpr float kRampRed = 1.0f / 3.0f;
constexpr float kRampYellow = 2.0f / 3.0f;

int channelsCompared(const CompareOptions& options) {
    return options.compareAlpha ? 4 : 3;
}

// Largest channel difference between two pixels.
int pixelDifference(glm::u8vec4 a, glm::u8vec4 b, int channels) {
    int largest = 0;
    for (int c = 0; c < channels; ++c) largest = std::max(largest, std::abs(int(a[c]) - int(b[c])));
    return largest;
}

// Does any pixel of `image` within options.edgeShift of (x, y) match `colour`?
bool neighbourhoodMatches(const Image& image, int x, int y, glm::u8vec4 colour,
                          const CompareOptions& options) {
    const int channels = channelsCompared(options);
    for (int ny = y - options.edgeShift; ny <= y + options.edgeShift; ++ny)
        for (int nx = x - options.edgeShift; nx <= x + options.edgeShift; ++nx)
            if (image.contains(nx, ny) &&
                pixelDifference(image.at(nx, ny), colour, channels) <= options.channelTolerance)
                return true;
    return false;
}

// t in 0..1 -> black, red, yellow, white.
glm::u8vec4 heatColour(float t) {
    auto ramp = [t](float from, float to) {
        return static_cast<std::uint8_t>(
            kMaxChannelValue * std::clamp((t - from) / (to - from), 0.0f, 1.0f));
    };
    return {ramp(0.0f, kRampRed), ramp(kRampRed, kRampYellow), ramp(kRampYellow, 1.0f),
            kMaxChannelValue};
}

// Colour of a bad pixel whose channels differ by up to `difference`.
glm::u8vec4 badPixelColour(int difference) {
    const float severity = float(difference) / kMaxChannelValue;
    return heatColour(kRampRed + (1.0f - kRampRed) * severity);
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

CompareResult sizeMismatchResult(const Image& expected, const Image& actual) {
    CompareResult result;
    result.width = std::max(expected.width, actual.width);
    result.height = std::max(expected.height, actual.height);
    result.badPixels = result.width * result.height;
    result.maxChannelDiff = kMaxChannelValue;
    result.meanAbsDiff = kMaxChannelValue;
    result.sizeMismatch = true;
    result.message = "size mismatch: expected " + sizeText(expected) + ", actual " + sizeText(actual);
    result.diff = Image(result.width, result.height, badPixelColour(kMaxChannelValue));
    return result;
}

}  // namespace

CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options) {
    if (expected.width != actual.width || expected.height != actual.height)
        return sizeMismatchResult(expected, actual);

    const int channels = channelsCompared(options);
    CompareResult result;
    result.width = expected.width;
    result.height = expected.height;
    result.diff = Image(expected.width, expected.height);  // opaque black = passed
    double sumAbsDiff = 0;

    for (int y = 0; y < expected.height; ++y) {
        for (int x = 0; x < expected.width; ++x) {
            const glm::u8vec4 e = expected.at(x, y);
            const glm::u8vec4 a = actual.at(x, y);
            const int difference = pixelDifference(e, a, channels);
            result.maxChannelDiff = std::max(result.maxChannelDiff, difference);
            for (int c = 0; c < channels; ++c) sumAbsDiff += std::abs(int(e[c]) - int(a[c]));

            // Within tolerance at the same spot: good, no need to search the neighbourhood.
            if (difference <= options.channelTolerance) continue;
            const bool bad = !neighbourhoodMatches(expected, x, y, a, options) ||
                             !neighbourhoodMatches(actual, x, y, e, options);
            if (bad) {
                ++result.badPixels;
                result.diff.set(x, y, badPixelColour(difference));
            }
        }
    }

    const double channelCount = double(expected.width) * expected.height * channels;
    result.meanAbsDiff = channelCount > 0 ? sumAbsDiff / channelCount : 0.0;
    result.message = std::to_string(result.badPixels) + " bad pixels of " +
                     std::to_string(result.width * result.height) +
                     " (max channel difference " + std::to_string(result.maxChannelDiff) +
                     ", tolerance " + std::to_string(options.channelTolerance) +
                     ", edge shift " + std::to_string(options.edgeShift) + ")";
    return result;
}

int maxAbsDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("maxAbsDifference: sizes differ (" + sizeText(a) + " vs " +
                                    sizeText(b) + ")");
    int largest = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return largest;
}

}  // namespace sandbox
