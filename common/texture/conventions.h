#pragma once
// The CPU side of texture.h's conventions (read them there): the number of cube faces and the
// lat-long (equirectangular) map's directions and sampling. No GL: lab 06's student C++
// includes this, and the grader builds that C++ on its own with this header and its .cpp.
#include <glm/glm.hpp>

#include "image/image.h"

namespace sandbox {

// Cube faces, in GL order +X, -X, +Y, -Y, +Z, -Z (CubeMap::kFaces).
inline constexpr int kCubeFaces = 6;

// Unit direction (world space) of lat-long coordinates (u, v) in 0..1, and back.
glm::vec3 latLongDirection(glm::vec2 uv);
glm::vec2 directionToLatLong(glm::vec3 direction);
// Bilinear sample of a lat-long map in a direction (world space, any length; wraps in u,
// clamps in v), each channel 0..1.
glm::vec4 sampleLatLong(const Image& latLong, glm::vec3 direction);

}  // namespace sandbox
