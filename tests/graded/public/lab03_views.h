#pragma once
// Lab 03's renders as its public and hidden graded tests both read them: the views rendered
// with the property settings, the pixels inside the sphere, and 8-bit levels.
#include <algorithm>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/app.h"
#include "harness.h"
#include "image/image.h"
#include "render_pixels.h"

namespace lab03 {

using sandbox::Image;

constexpr const char* kLab = "03_ambient";
constexpr int kViewSize = 128;  // one-sphere views

// The property renders: ka unlike kd and a coloured Ia, so that mixing them up shows.
const glm::vec3 kPropertyKa{0.4f, 0.8f, 0.6f};
const glm::vec3 kPropertyIa{0.5f, 0.4f, 0.3f};
inline std::string assignment(const char* name, const glm::vec3& v) {
    return std::string(name) + "=" + grading::str(v.x) + "," + grading::str(v.y) + "," + grading::str(v.z);
}
inline sandbox::RenderSettings propertySettings() {
    return {kViewSize, kViewSize, {assignment("ka", kPropertyKa), assignment("Ia", kPropertyIa)}};
}
inline Image propertyView(const std::string& view) {
    return grading::renderView(kLab, view, grading::Shaders::Student, propertySettings());
}

// The pixels of a one-sphere view whose whole 3x3 neighbourhood shows the sphere.
inline std::vector<graded::SpherePixel> sphereInterior(const Image& view) {
    return graded::SphereView(view.width, view.height, graded::SphereView::RayFrom::NearPlane).interior();
}

constexpr int kMaxLevel = 255;
inline bool within(const glm::ivec3& a, const glm::ivec3& b, int levels) {
    const glm::ivec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z}) <= levels;
}

}  // namespace lab03
