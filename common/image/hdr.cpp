#include "image/hdr.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <vector>

#include <ImfArray.h>
#include <ImfRgbaFile.h>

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

// Radiance RGBE, decoded here rather than with stbi_loadf: Debian testing's libstb.so
// (0.0~git20250907) decodes uncompressed scanlines (every file under 8 pixels wide) wrongly,
// leaving rows after the first as uninitialised memory. The values are stb's:
// channel * 2^(exponent - 136), black where the exponent byte is 0; alpha is 1.
struct RadianceReader {
    const std::string& path;
    std::ifstream in;

    [[noreturn]] void fail(const std::string& why) const {
        throw FileError("cannot read image '" + path + "': " + why);
    }
    std::uint8_t byte() {
        const int c = in.get();
        if (c == std::char_traits<char>::eof()) fail("the pixels end early");
        return std::uint8_t(c);
    }
    std::string line() {
        std::string text;
        if (!std::getline(in, text)) fail("the header ends early");
        return text;
    }
};

void storeRgbe(const std::uint8_t rgbe[4], float* out) {
    const float scale = rgbe[3] ? std::ldexp(1.0f, int(rgbe[3]) - (128 + 8)) : 0.0f;
    for (int c = 0; c < 3; ++c) out[c] = float(rgbe[c]) * scale;
    out[3] = 1.0f;
}

ImageF readRadiance(const std::string& path) {
    RadianceReader file{path, std::ifstream(path, std::ios::binary)};
    if (!file.in) file.fail("cannot open file");
    const std::string magic = file.line();
    if (magic != "#?RADIANCE" && magic != "#?RGBE") file.fail("not a Radiance .hdr file");
    bool rgbe = false;
    for (std::string text = file.line(); !text.empty(); text = file.line())
        if (text == "FORMAT=32-bit_rle_rgbe") rgbe = true;
    if (!rgbe) file.fail("unsupported format (only 32-bit_rle_rgbe)");
    int width = 0, height = 0;
    char end = 0;
    const std::string size = file.line();
    if (std::sscanf(size.c_str(), "-Y %d +X %d%c", &height, &width, &end) != 2 || width <= 0 || height <= 0 ||
        width > (1 << 24) || height > (1 << 24))
        file.fail("unsupported image size line '" + size + "' (only -Y height +X width)");

    // Decoded top row first, as the file stores it; ImageF is bottom row first.
    ImageF image(width, height);
    const size_t row = size_t(width) * ImageF::kChannels;
    std::vector<std::uint8_t> scanline(size_t(width) * 4);
    bool flat = width < 8 || width > 0x7fff;  // run-length encoding needs 8..32767 pixels
    for (int yFromTop = 0; yFromTop < height; ++yFromTop) {
        float* out = image.pixels.data() + size_t(height - 1 - yFromTop) * row;
        int x = 0;
        if (!flat) {
            std::uint8_t head[4];
            for (std::uint8_t& b : head) b = file.byte();
            if (head[0] == 2 && head[1] == 2 && !(head[2] & 0x80)) {
                if (((head[2] << 8) | head[3]) != width) file.fail("a scanline of the wrong width");
                for (int c = 0; c < 4; ++c)
                    for (int i = 0; i < width;) {
                        int count = file.byte();
                        const bool run = count > 128;
                        if (run) count -= 128;
                        if (count == 0 || count > width - i) file.fail("bad run-length data");
                        const std::uint8_t value = run ? file.byte() : 0;
                        for (; count > 0; --count, ++i) scanline[size_t(i) * 4 + c] = run ? value : file.byte();
                    }
                for (int i = 0; i < width; ++i) storeRgbe(&scanline[size_t(i) * 4], out + size_t(i) * 4);
                continue;
            }
            flat = true;  // no run-length marker: the head was this row's first pixel, and the file is flat
            storeRgbe(head, out);
            x = 1;
        }
        for (; x < width; ++x) {
            std::uint8_t pixel[4];
            for (std::uint8_t& b : pixel) b = file.byte();
            storeRgbe(pixel, out + size_t(x) * 4);
        }
    }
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
