#include "texture/conventions.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace sandbox {
namespace {

constexpr float kMaxChannelValue = 255.0f;

}  // namespace

glm::vec3 latLongDirection(glm::vec2 uv) {
    const float azimuth = (uv.x - 0.5f) * glm::two_pi<float>();  // 0 at -Z, +pi/2 at +X
    const float elevation = (uv.y - 0.5f) * glm::pi<float>();    // 0 at the horizon
    return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
            -std::cos(elevation) * std::cos(azimuth)};
}

glm::vec2 directionToLatLong(glm::vec3 direction) {
    const glm::vec3 d = glm::normalize(direction);
    const float azimuth = std::atan2(d.x, -d.z);
    const float elevation = std::asin(std::clamp(d.y, -1.0f, 1.0f));
    return {azimuth / glm::two_pi<float>() + 0.5f, elevation / glm::pi<float>() + 0.5f};
}

glm::vec4 sampleLatLong(const Image& latLong, glm::vec3 direction) {
    const glm::vec2 uv = directionToLatLong(direction);
    // Texel centres sit at (i + 0.5) / size: shift by half a texel before splitting.
    const float px = uv.x * latLong.width - 0.5f;
    const float py = uv.y * latLong.height - 0.5f;
    const int x0 = static_cast<int>(std::floor(px));
    const int y0 = static_cast<int>(std::floor(py));
    const float fx = px - x0, fy = py - y0;

    auto texel = [&](int x, int y) {
        x = ((x % latLong.width) + latLong.width) % latLong.width;  // azimuth wraps around
        y = std::clamp(y, 0, latLong.height - 1);                   // the poles do not
        return glm::vec4(latLong.at(x, y)) / kMaxChannelValue;
    };
    const glm::vec4 bottom = glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx);
    const glm::vec4 top = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx);
    return glm::mix(bottom, top, fy);
}

}  // namespace sandbox
