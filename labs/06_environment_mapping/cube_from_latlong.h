#pragma once
// Lab 06's C++ task: a cube map made from a lat-long (spherical) panorama, the environment's
// two encodings of the lecture's "环境光贴图 Environment Map". Both are in the conventions of
// common/texture/texture.h (read its header; its CPU side, without GL, is texture/conventions.h,
// all this file includes, so that the grader can build your file on its own): face order
// +X, -X, +Y, -Y, +Z, -Z; a face Image's pixel (x, y), bottom row first, has the face coordinates
//     s = (x + 0.5) / N,   t = 1 - (y + 0.5) / N;
// directions are in WORLD space (right-handed, +y up).
#include <array>

#include <glm/glm.hpp>

#include "image/image.h"
#include "texture/conventions.h"

// The direction (not normalised) through face coordinates (s, t) in 0..1 of face `face`: the
// inverse of GL's face rule. With (sc, tc) = (2s - 1, 2t - 1) in -1..1 and GL's table
//     face  direction
//     +X    (+1,  -tc, -sc)
//     -X    (-1,  -tc, +sc)
//     +Y    (+sc, +1,  +tc)
//     -Y    (+sc, -1,  -tc)
//     +Z    (+sc, -tc, +1)
//     -Z    (-sc, -tc, -1)
// A face outside 0..5 has no direction: (0, 0, 0).
glm::vec3 cubeFaceDirection(int face, float s, float t);

// Six faceSize x faceSize faces (GL order) of the panorama: face pixel (x, y) takes
// sandbox::sampleLatLong(latLong, cubeFaceDirection(face, s, t)) (bilinear, conventions.h) at its
// centre's (s, t), each channel rounded to 8 bits (round(255 c)). An empty panorama or a
// faceSize below 1 gives six empty Images.
std::array<sandbox::Image, sandbox::kCubeFaces> cubeFacesFromLatLong(const sandbox::Image& latLong, int faceSize);

// The reference solution (labs/solutions/06_environment_mapping/cube_from_latlong.cpp, compiled
// under these names), for --solution and for the grader. Weak: a handout has no reference.
[[gnu::weak]] glm::vec3 referenceCubeFaceDirection(int face, float s, float t);
[[gnu::weak]] std::array<sandbox::Image, sandbox::kCubeFaces> referenceCubeFacesFromLatLong(
    const sandbox::Image& latLong, int faceSize);
