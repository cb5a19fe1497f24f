#include "image/image.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

// Debian's libstb.so already contains the implementations: include the declarations only.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "core/error.h"

namespace sandbox {

Image flippedVertically(const Image& image) {
    Image flipped = image;
    const std::size_t rowBytes = static_cast<std::size_t>(image.width) * Image::kChannels;
    for (int y = 0; y < image.height; ++y) {
        const auto source = image.pixels.begin() + static_cast<std::ptrdiff_t>(y * rowBytes);
        const int targetRow = image.height - 1 - y;
        std::copy(source, source + static_cast<std::ptrdiff_t>(rowBytes),
                  flipped.pixels.begin() + static_cast<std::ptrdiff_t>(targetRow * rowBytes));
    }
    return flipped;
}

void writePng(const std::string& path, const Image& image) {
    if (image.empty()) throw FileError("cannot write '" + path + "': the image is empty");

    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) {
        std::error_code error;
        std::filesystem::create_directories(parent, error);
        if (error)
            throw FileError("cannot create folder '" + parent.string() + "' for '" + path +
                            "': " + error.message());
    }

    // PNG stores the top row first; our row 0 is the bottom one. stb flips as it writes,
    // which spares a copy of the image.
    const int rowBytes = image.width * Image::kChannels;
    stbi_flip_vertically_on_write(1);
    const int written =
        stbi_write_png(path.c_str(), image.width, image.height, Image::kChannels, image.pixels.data(), rowBytes);
    stbi_flip_vertically_on_write(0);
    if (!written) throw FileError("cannot write PNG '" + path + "'");
}

Image readPng(const std::string& path) {
    int width = 0, height = 0, channelsInFile = 0;
    // The last argument asks stb to convert whatever the file holds to RGBA.
    stbi_uc* data = stbi_load(path.c_str(), &width, &height, &channelsInFile, Image::kChannels);
    if (!data) {
        const char* reason = stbi_failure_reason();
        throw FileError("cannot read image '" + path + "': " + (reason ? reason : "unknown error"));
    }
    Image topDown(width, height);
    std::copy(data, data + topDown.pixels.size(), topDown.pixels.begin());
    stbi_image_free(data);
    return flippedVertically(topDown);  // files are top row first; Image is bottom row first
}

}  // namespace sandbox
