#include "ray_cast.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "scene.h"

namespace shadow_mapping {
namespace {

constexpr float kMaxChannel = 255.0f;

// The ray origin + t dir hits the box for some t in (0, 1).
bool segmentHitsBox(const Box& box, const glm::vec3& origin, const glm::vec3& dir) {
    float enter = 0.0f, leave = 1.0f;
    for (int axis = 0; axis < 3; ++axis) {
        const float lo = box.centre[axis] - box.halfSize[axis], hi = box.centre[axis] + box.halfSize[axis];
        if (dir[axis] == 0.0f) {
            if (origin[axis] <= lo || origin[axis] >= hi) return false;
            continue;
        }
        float t0 = (lo - origin[axis]) / dir[axis], t1 = (hi - origin[axis]) / dir[axis];
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0), leave = std::min(leave, t1);
        if (enter >= leave) return false;
    }
    return true;
}

bool segmentHitsBall(const Ball& ball, const glm::vec3& origin, const glm::vec3& dir) {
    const glm::vec3 oc = origin - ball.centre;
    const float a = glm::dot(dir, dir), b = glm::dot(oc, dir), c = glm::dot(oc, oc) - ball.radius * ball.radius;
    const float discriminant = b * b - a * c;
    if (discriminant <= 0.0f) return false;
    const float root = std::sqrt(discriminant);
    const float t0 = (-b - root) / a, t1 = (-b + root) / a;
    return t1 > 0.0f && t0 < 1.0f;
}

// The floor is the plane y = 0 within kFloorHalfSize.
bool segmentHitsFloor(const glm::vec3& origin, const glm::vec3& dir) {
    if (dir.y == 0.0f) return false;
    const float t = -origin.y / dir.y;
    if (!(t > 0.0f && t < 1.0f)) return false;
    const glm::vec3 p = origin + t * dir;
    return std::abs(p.x) <= kFloorHalfSize && std::abs(p.z) <= kFloorHalfSize;
}

}  // namespace

bool occluded(const glm::vec3& from, const glm::vec3& to, int skipObject) {
    const glm::vec3 dir = to - from;
    if (skipObject != kFloorObject && segmentHitsFloor(from, dir)) return true;
    for (size_t i = 0; i < kBoxes.size(); ++i)
        if (int(i) + 1 != skipObject && segmentHitsBox(kBoxes[i], from, dir)) return true;
    return skipObject != kBallObject && segmentHitsBall(kBall, from, dir);
}

float tracedVisibility(const glm::vec3& point, int object, const AreaLight& light) {
    if (light.size <= 0.0f) return occluded(point, light.centre, object) ? 0.0f : 1.0f;
    // The square's axes: perpendicular to its facing direction.
    const glm::vec3 facing = glm::normalize(light.towards - light.centre);
    const glm::vec3 helper = std::abs(facing.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 a = glm::normalize(glm::cross(facing, helper)), b = glm::cross(facing, a);
    int seen = 0;
    for (int i = 0; i < kRaySamplesPerSide; ++i)
        for (int j = 0; j < kRaySamplesPerSide; ++j) {
            const glm::vec2 cell = (glm::vec2(i, j) + 0.5f) / float(kRaySamplesPerSide) - 0.5f;
            seen += !occluded(point, light.centre + light.size * (cell.x * a + cell.y * b), object);
        }
    return float(seen) / float(kRaySamplesPerSide * kRaySamplesPerSide);
}

sandbox::Image tracedVisibilityImage(const sandbox::ImageF& points, const AreaLight& light) {
    sandbox::Image out(points.width, points.height, glm::u8vec4(255));
    const auto rows = [&](int first, int step) {
        for (int y = first; y < points.height; y += step)
            for (int x = 0; x < points.width; ++x) {
                const glm::vec4 p = points.at(x, y);
                if (p.w < 0.0f) continue;
                const auto level = std::uint8_t(std::lround(kMaxChannel * tracedVisibility(glm::vec3(p), int(p.w), light)));
                out.set(x, y, glm::u8vec4(level, level, level, 255));
            }
    };
    const int workers = int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(rows, w, workers);
    rows(0, workers);
    for (std::thread& t : threads) t.join();
    return out;
}

}  // namespace shadow_mapping
