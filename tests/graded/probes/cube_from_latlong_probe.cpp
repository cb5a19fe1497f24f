// Lab 06's probe: built with the student's labs/06_environment_mapping/cube_from_latlong.cpp
// (and the framework's GL-free texture/conventions.cpp) into a program of its own
// (tests/grading/student_cpp.h), it calls cubeFaceDirection on every query and
// cubeFacesFromLatLong on every panorama, and writes what came back, whatever its size or values.
//   input:   directions K, then K lines "face s t" (s, t hex floats);
//            panoramas P, then per panorama "latlong W H N" (N: the face size) and W*H pixels
//            "rrggbbaa" (hex), bottom row first
//   output:  directions K, then K lines "x y z" (hex floats: exact; NaN and Inf as nan, inf);
//            panoramas P, then per panorama six faces, each "face W H pixels" and its W*H
//            pixels as above, or "face W H broken" when its pixels do not number W*H
#include <cinttypes>
#include <cstdio>
#include <string_view>

#include "cube_from_latlong.h"
#include "probe_io.h"
#include "probe_main.h"

namespace {

using probe::readCount;
using probe::readFloat;

// Panoramas as big as this are no test of ours: a larger size is bad input.
constexpr int kMaxPanoramaSide = 4096;

bool readPixel(std::FILE* in, glm::u8vec4& pixel) {
    std::uint32_t rgba = 0;
    if (std::fscanf(in, "%8" SCNx32, &rgba) != 1) return false;
    pixel = glm::u8vec4(rgba >> 24, (rgba >> 16) & 0xff, (rgba >> 8) & 0xff, rgba & 0xff);
    return true;
}

void writeImage(std::FILE* out, const sandbox::Image& image) {
    const bool consistent = image.width >= 0 && image.height >= 0 &&
                            image.pixels.size() == std::size_t(image.width) * std::size_t(image.height) * 4;
    std::fprintf(out, "face %d %d %s", image.width, image.height, consistent ? "pixels" : "broken");
    if (!consistent) {
        std::fprintf(out, "\n");
        return;
    }
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        const std::uint8_t* p = &image.pixels[i];
        std::fprintf(out, "%s%02x%02x%02x%02x", i % (std::size_t(image.width) * 4) == 0 ? "\n" : " ", p[0], p[1], p[2],
                     p[3]);
    }
    std::fprintf(out, "\n");
}

}  // namespace

int main(int argc, char** argv) {
    return probe::runProbe(argc, argv, [](std::FILE* in, std::FILE* out) {
        std::size_t count = 0;
        if (!readCount(in, "directions", count)) return false;
        std::fprintf(out, "directions %zu\n", count);
        for (std::size_t i = 0; i < count; ++i) {
            int face = 0;
            float s = 0.0f, t = 0.0f;
            if (std::fscanf(in, "%d", &face) != 1 || !readFloat(in, s) || !readFloat(in, t)) return false;
            const glm::vec3 d = cubeFaceDirection(face, s, t);
            std::fprintf(out, "%a %a %a\n", double(d.x), double(d.y), double(d.z));
        }
        if (!readCount(in, "panoramas", count)) return false;
        std::fprintf(out, "panoramas %zu\n", count);
        for (std::size_t i = 0; i < count; ++i) {
            char word[16];
            int width = 0, height = 0, faceSize = 0;
            if (std::fscanf(in, "%15s %d %d %d", word, &width, &height, &faceSize) != 4 ||
                std::string_view(word) != "latlong" || width < 0 || height < 0 || width > kMaxPanoramaSide ||
                height > kMaxPanoramaSide)
                return false;
            sandbox::Image latLong(width, height);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    glm::u8vec4 pixel;
                    if (!readPixel(in, pixel)) return false;
                    latLong.set(x, y, pixel);
                }
            for (const sandbox::Image& face : cubeFacesFromLatLong(latLong, faceSize)) writeImage(out, face);
        }
        return true;
    });
}
