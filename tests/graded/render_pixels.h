#pragma once
// Reading the labs' renders pixel by pixel (which point of the sphere a pixel shows, its colour, its name), for every lab's graded tests.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"
#include "scene/camera_uniforms.h"
#include "scene/sphere_scene.h"

namespace graded {

// A pixel of a one-sphere view that shows the sphere, with the analytic point and normal.
struct SpherePixel {
    int x, y;  // row 0 at the bottom
    glm::vec3 p, n;
};

// A one-sphere view: scene::kSphere seen from the default camera (scene::sphereCamera()) with
// the fitted projection of a width x height viewport; a ray through each pixel's centre.
class SphereView {
public:
    // Where the ray through a pixel starts: the same ray either way, but its float rounding,
    // and so the point it finds, differs in the last bits.
    enum class RayFrom { Eye, NearPlane };

    SphereView(int width, int height, RayFrom from)
        : width_(width),
          height_(height),
          from_(from),
          toWorld_(glm::inverse(sandbox::scene::fittedProjection(sandbox::scene::kLens, float(width) / float(height)) *
                                sandbox::scene::sphereCamera().view())) {}

    // Where the ray through the centre of pixel (x, y) meets the sphere.
    std::optional<SpherePixel> at(int x, int y) const {
        const sandbox::scene::Sphere& sphere = sandbox::scene::kSphere;
        const glm::vec2 ndc{2.0f * (x + 0.5f) / width_ - 1.0f, 2.0f * (y + 0.5f) / height_ - 1.0f};
        const glm::vec4 farPoint = toWorld_ * glm::vec4(ndc, 1.0f, 1.0f);
        glm::vec3 origin = sandbox::scene::kSphereEye;
        if (from_ == RayFrom::NearPlane) {
            const glm::vec4 nearPoint = toWorld_ * glm::vec4(ndc, -1.0f, 1.0f);
            origin = glm::vec3(nearPoint) / nearPoint.w;
        }
        const glm::vec3 dir = glm::normalize(glm::vec3(farPoint) / farPoint.w - origin);
        const glm::vec3 oc = origin - sphere.centre;
        const float b = glm::dot(oc, dir), disc = b * b - (glm::dot(oc, oc) - sphere.radius * sphere.radius);
        if (disc < 0.0f) return std::nullopt;
        const glm::vec3 p = origin + (-b - std::sqrt(disc)) * dir;
        return SpherePixel{x, y, p, glm::normalize(p - sphere.centre)};
    }

    // The pixels whose whole 3x3 neighbourhood shows the sphere (an edge may be a pixel over).
    std::vector<SpherePixel> interior() const {
        std::vector<SpherePixel> inside;
        for (int y = 1; y + 1 < height_; ++y)
            for (int x = 1; x + 1 < width_; ++x) {
                bool all = true;
                for (int dy = -1; dy <= 1 && all; ++dy)
                    for (int dx = -1; dx <= 1 && all; ++dx) all = at(x + dx, y + dy).has_value();
                if (all) inside.push_back(*at(x, y));
            }
        return inside;
    }

private:
    int width_, height_;
    RayFrom from_;
    glm::mat4 toWorld_;
};

// Where the ray through the centre of pixel (x, y) of a width x height viewport crosses the
// plane y = 0, if it does: toWorld is the inverse of the viewport's projection * view (world space).
inline std::optional<glm::vec3> pixelRayOnGround(const glm::mat4& toWorld, int width, int height, int x, int y) {
    const glm::vec2 ndc{2.0f * (float(x) + 0.5f) / float(width) - 1.0f, 2.0f * (float(y) + 0.5f) / float(height) - 1.0f};
    const glm::vec4 nearPoint = toWorld * glm::vec4(ndc, -1.0f, 1.0f);
    const glm::vec4 farPoint = toWorld * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 from = glm::vec3(nearPoint) / nearPoint.w, to = glm::vec3(farPoint) / farPoint.w;
    if (from.y * to.y > 0.0f) return std::nullopt;  // the ray does not cross y = 0
    return from + (to - from) * (from.y / (from.y - to.y));
}

// A pixel's 8-bit colour.
inline glm::ivec3 rgb(const sandbox::Image& image, int x, int y) { return glm::ivec3(glm::u8vec3(image.at(x, y))); }
inline std::string str(const glm::ivec3& c) {
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}
// "pixel (x, y) from the top left" of a pixel (row 0 at the bottom) of an image `height` high.
inline std::string pixelName(const glm::vec2& pixel, int height) {
    return "pixel (" + std::to_string(int(std::lround(pixel.x))) + ", " +
           std::to_string(int(std::lround(height - 1 - pixel.y))) + ") from the top left";
}
inline std::string pixelName(int x, int y, int height) { return pixelName(glm::vec2(x, y), height); }

}  // namespace graded
