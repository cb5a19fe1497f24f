#pragma once
// Why: orientation tests must decode PNG files independently of the library's readPng.
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>
#include <stb/stb_image.h>  // implementation lives in Debian's libstb.so

namespace sandbox::testing {

// A PNG file decoded by stb as RGBA, rows top row first: the way every viewer shows it.
class TopDownPng {
public:
    explicit TopDownPng(const std::string& path) {
        int channels = 0;
        data_ = stbi_load(path.c_str(), &width_, &height_, &channels, 4);
        if (!data_) {
            const char* reason = stbi_failure_reason();
            error_ = reason ? reason : "unknown stb error";
        }
    }
    ~TopDownPng() { stbi_image_free(data_); }
    TopDownPng(const TopDownPng&) = delete;
    TopDownPng& operator=(const TopDownPng&) = delete;

    bool loaded() const { return data_ != nullptr; }
    const std::string& error() const { return error_; }  // stb's reason when not loaded
    int width() const { return width_; }
    int height() const { return height_; }

    // The pixel in `column` of the row `rowFromTop` (0 = the file's first, top row).
    glm::u8vec4 at(int column, int rowFromTop) const {
        if (!data_ || column < 0 || column >= width_ || rowFromTop < 0 || rowFromTop >= height_)
            throw std::out_of_range("TopDownPng::at(" + std::to_string(column) + ", " +
                                    std::to_string(rowFromTop) + ") outside the decoded file");
        const stbi_uc* p = data_ + (rowFromTop * width_ + column) * 4;
        return glm::u8vec4(p[0], p[1], p[2], p[3]);
    }

private:
    stbi_uc* data_ = nullptr;
    int width_ = 0, height_ = 0;
    std::string error_;
};

}  // namespace sandbox::testing
