#include "image/hdr.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>

#include <ImfArray.h>
#include <ImfRgbaFile.h>
// Debian's libstb.so already contains the implementations: include the declarations only.
#include <stb/stb_image.h>

#include "core/error.h"
#include "core/paths.h"

namespace sandbox {
namespace {

constexpr float kMaxChannel = 255.0f;

std::string lowerExtension(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
    std::string ext = path.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

ImageF readRadiance(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    float* data = stbi_loadf(path.c_str(), &width, &height, &channels, ImageF::kChannels);
    if (!data) {
        const char* reason = stbi_failure_reason();
        throw FileError("cannot read image '" + path + "': " + (reason ? reason : "unknown error"));
    }
    ImageF image(width, height);
    // Files are top row first; ImageF is bottom row first.
    const size_t row = size_t(width) * ImageF::kChannels;
    for (int y = 0; y < height; ++y)
        std::copy(data + size_t(height - 1 - y) * row, data + size_t(height - y) * row,
                  image.pixels.begin() + std::ptrdiff_t(size_t(y) * row));
    stbi_image_free(data);
    return image;
}

ImageF readOpenExr(const std::string& path) {
    try {
        Imf::RgbaInputFile file(path.c_str());
        const Imath::Box2i window = file.dataWindow();
        const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
        Imf::Array2D<Imf::Rgba> pixels(height, width);
        file.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * width, 1, size_t(width));
        file.readPixels(window.min.y, window.max.y);
        ImageF image(width, height);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const Imf::Rgba& p = pixels[height - 1 - y][x];  // EXR rows run top to bottom
                image.set(x, y, {float(p.r), float(p.g), float(p.b), float(p.a)});
            }
        return image;
    } catch (const std::exception& e) {
        throw FileError("cannot read OpenEXR image '" + path + "': " + e.what());
    }
}

std::uint8_t encode(float c, float scale, float gamma) {
    c = std::isfinite(c) ? std::max(0.0f, c * scale) : 0.0f;
    const float mapped = std::pow(c / (1.0f + c), 1.0f / gamma);
    return std::uint8_t(std::lround(std::clamp(mapped, 0.0f, 1.0f) * kMaxChannel));
}

}  // namespace

bool isHighDynamicRangeFile(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == "hdr" || ext == "exr";
}

ImageF readHighDynamicRange(const std::string& path) {
    if (!fileExists(path)) throw FileError(path + ": cannot open file");
    const std::string ext = lowerExtension(path);
    if (ext == "hdr") return readRadiance(path);
    if (ext == "exr") return readOpenExr(path);
    throw FileError(path + ": not a high-dynamic-range image (.hdr or .exr)");
}

Image toneMapped(const ImageF& image, float exposureStops, float gamma) {
    const float scale = std::exp2(exposureStops);
    Image out(image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4 c = image.at(x, y);
            const float alpha = std::isfinite(c.a) ? std::clamp(c.a, 0.0f, 1.0f) : 1.0f;
            out.set(x, y, {encode(c.r, scale, gamma), encode(c.g, scale, gamma), encode(c.b, scale, gamma),
                           std::uint8_t(std::lround(alpha * kMaxChannel))});
        }
    return out;
}

}  // namespace sandbox
