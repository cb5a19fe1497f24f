#pragma once
// The ray-traced reference of lab 08 ("下节课: 光线追踪"): shadow rays cast on the CPU at the
// analytic objects of scene.h, what a shadow map approximates. WORLD space throughout. No GL.
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace shadow_mapping {

// Object numbers: kFloorObject, then kBoxes in order, then the ball (kBallObject).
inline constexpr int kFloorObject = 0;
inline constexpr int kBallObject = 4;
inline constexpr int kNoObject = -1;

// A square light of side `size` centred on `centre`, facing `towards`; size 0 is a point light.
struct AreaLight {
    glm::vec3 centre, towards;
    float size;
};

// Whether the segment from `from` to `to` (both excluded) crosses an object other than
// `skipObject` (every object is convex: the one a point lies on cannot shadow it).
bool occluded(const glm::vec3& from, const glm::vec3& to, int skipObject);

// The share of the light that `point` (on object `object`) sees: kRaySamplesPerSide^2 points
// stratified over the area light (each cell's centre), or the one centre of a point light.
float tracedVisibility(const glm::vec3& point, int object, const AreaLight& light);

// V for every pixel of `points` (RGBA32F: xyz a surface point, w its object, kNoObject where
// none), as 8-bit grey (round(255 V)); background pixels 255. On every core.
sandbox::Image tracedVisibilityImage(const sandbox::ImageF& points, const AreaLight& light);

}  // namespace shadow_mapping
