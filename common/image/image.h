#pragma once
// CPU images: what the GPU renders is read back into these, saved as PNG and compared.
//
// Pixel convention (both types): RGBA, 4 channels per pixel, rows stored one after the
// other. x grows to the right and y grows UPWARDS: row 0 is the BOTTOM row of the picture.
// That is GL's order (glReadPixels, glTexImage2D's first row = texture coordinate t = 0),
// so read-backs and uploads need no flipping; only files (top row first) are flipped,
// inside writePng/readPng.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

namespace sandbox {

// The storage shared by Image and ImageF. Channel is one colour component, Pixel the glm
// vector of four of them.
template <typename Channel, typename Pixel>
struct RgbaPixels {
    static constexpr int kChannels = 4;

    int width = 0;
    int height = 0;
    std::vector<Channel> pixels;  // width * height * 4, bottom row first

    RgbaPixels() = default;
    RgbaPixels(int w, int h, Pixel fill);

    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
    bool empty() const { return width == 0 || height == 0; }
    // Throws std::out_of_range for a pixel outside the image.
    Pixel at(int x, int y) const;
    void set(int x, int y, Pixel colour);

    bool operator==(const RgbaPixels& o) const {
        return width == o.width && height == o.height && pixels == o.pixels;
    }
    bool operator!=(const RgbaPixels& o) const { return !(*this == o); }

protected:
    std::size_t offset(int x, int y) const;  // index of the pixel's first channel
};

// RGBA8: channels 0..255.
struct Image : RgbaPixels<std::uint8_t, glm::u8vec4> {
    static constexpr glm::u8vec4 kOpaqueBlack{0, 0, 0, 255};
    Image() = default;
    Image(int w, int h, glm::u8vec4 fill = kOpaqueBlack) : RgbaPixels(w, h, fill) {}
};

// RGBA32F: for tests that read back float render targets (values may leave 0..1).
struct ImageF : RgbaPixels<float, glm::vec4> {
    ImageF() = default;
    ImageF(int w, int h, glm::vec4 fill = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) : RgbaPixels(w, h, fill) {}
};

template <typename Channel, typename Pixel>
RgbaPixels<Channel, Pixel>::RgbaPixels(int w, int h, Pixel fill) : width(w), height(h) {
    if (w < 0 || h < 0) throw std::invalid_argument("image size must not be negative");
    pixels.resize(static_cast<std::size_t>(w) * h * kChannels);
    for (std::size_t i = 0; i < pixels.size(); i += kChannels)
        for (int c = 0; c < kChannels; ++c) pixels[i + c] = fill[c];
}

template <typename Channel, typename Pixel>
std::size_t RgbaPixels<Channel, Pixel>::offset(int x, int y) const {
    if (!contains(x, y))
        throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") is outside the " + std::to_string(width) + "x" +
                                std::to_string(height) + " image");
    return (static_cast<std::size_t>(y) * width + x) * kChannels;
}

template <typename Channel, typename Pixel>
Pixel RgbaPixels<Channel, Pixel>::at(int x, int y) const {
    const Channel* p = &pixels[offset(x, y)];
    return Pixel(p[0], p[1], p[2], p[3]);
}

template <typename Channel, typename Pixel>
void RgbaPixels<Channel, Pixel>::set(int x, int y, Pixel colour) {
    Channel* p = &pixels[offset(x, y)];
    for (int c = 0; c < kChannels; ++c) p[c] = colour[c];
}

// The same picture upside down (row 0 <-> last row): converts between the bottom-up
// convention above and the top-down order of image files.
Image flippedVertically(const Image& image);

// Writes an 8-bit RGBA PNG whose top row is the picture's top row (highest y), i.e. the
// file looks like the screen. Creates missing parent folders. Throws FileError naming
// the path when the file cannot be written.
void writePng(const std::string& path, const Image& image);

// Reads any image stb_image understands (PNG, JPEG, BMP, TGA, ...), converted to RGBA8
// and returned bottom-up, so readPng(path) == img after writePng(path, img).
// Throws FileError naming the path and stb's reason for a missing or corrupt file.
Image readPng(const std::string& path);

}  // namespace sandbox
