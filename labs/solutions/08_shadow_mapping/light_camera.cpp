// Lab 08 — the reference solution of light_camera.cpp.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "light_camera.h"

namespace {

std::array<glm::vec3, 8> corners(glm::vec3 lo, glm::vec3 hi) {
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    return c;
}

glm::vec3 upFor(glm::vec3 forward) {
    return std::abs(glm::dot(glm::normalize(forward), glm::vec3(0, 0, 1))) > kUpSwitch ? glm::vec3(0, 1, 0)
                                                                                       : glm::vec3(0, 0, -1);
}

}  // namespace

LightCamera directionalLightCamera(glm::vec3 towardsLight, glm::vec3 sceneMin, glm::vec3 sceneMax) {
    const glm::vec3 centre = 0.5f * (sceneMin + sceneMax);
    const float radius = 0.5f * glm::length(sceneMax - sceneMin);
    const glm::vec3 dir = glm::normalize(towardsLight);
    const glm::mat4 view = glm::lookAt(centre + dir * radius, centre, upFor(-dir));
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& c : corners(sceneMin, sceneMax)) {
        const glm::vec3 p(view * glm::vec4(c, 1.0f));
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    return {view, glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z)};
}

LightCamera spotLightCamera(glm::vec3 position, glm::vec3 sceneMin, glm::vec3 sceneMax) {
    const glm::vec3 centre = 0.5f * (sceneMin + sceneMax);
    const glm::mat4 view = glm::lookAt(position, centre, upFor(centre - position));
    float slope = 0.0f, nearest = INFINITY, farthest = 0.0f;
    for (const glm::vec3& c : corners(sceneMin, sceneMax)) {
        const glm::vec3 p(view * glm::vec4(c, 1.0f));
        slope = std::max({slope, std::abs(p.x / p.z), std::abs(p.y / p.z)});
        nearest = std::min(nearest, -p.z), farthest = std::max(farthest, -p.z);
    }
    return {view, glm::perspective(2.0f * std::atan(slope), 1.0f, kSpotNearShare * nearest, farthest)};
}
