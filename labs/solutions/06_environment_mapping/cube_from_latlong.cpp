// Lab 06 — the cube map from the lat-long map: the reference solution of
// labs/06_environment_mapping/cube_from_latlong.cpp (the build compiles it as
// referenceCubeFaceDirection and referenceCubeFacesFromLatLong, for --solution and the grader).
#include "cube_from_latlong.h"

#include <cmath>

namespace {

// GL's cube-map table (GL 3.3 core, table 3.21) read as directions:
// direction = axis + sc * sDirection + tc * tDirection, with sc, tc in -1..1.
struct FaceFrame {
    glm::vec3 axis, sDirection, tDirection;
};
constexpr FaceFrame kFaceFrames[sandbox::kCubeFaces] = {
    {{+1, 0, 0}, {0, 0, -1}, {0, -1, 0}},  // +X: sc = -rz, tc = -ry
    {{-1, 0, 0}, {0, 0, +1}, {0, -1, 0}},  // -X: sc = +rz, tc = -ry
    {{0, +1, 0}, {+1, 0, 0}, {0, 0, +1}},  // +Y: sc = +rx, tc = +rz
    {{0, -1, 0}, {+1, 0, 0}, {0, 0, -1}},  // -Y: sc = +rx, tc = -rz
    {{0, 0, +1}, {+1, 0, 0}, {0, -1, 0}},  // +Z: sc = +rx, tc = -ry
    {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // -Z: sc = -rx, tc = -ry
};
constexpr float kMaxChannel = 255.0f;  // an 8-bit channel's largest level

}  // namespace

glm::vec3 cubeFaceDirection(int face, float s, float t) {
    if (face < 0 || face >= sandbox::kCubeFaces) return glm::vec3(0.0f);
    const FaceFrame& frame = kFaceFrames[face];
    return frame.axis + (2.0f * s - 1.0f) * frame.sDirection + (2.0f * t - 1.0f) * frame.tDirection;
}

std::array<sandbox::Image, sandbox::kCubeFaces> cubeFacesFromLatLong(const sandbox::Image& latLong, int faceSize) {
    std::array<sandbox::Image, sandbox::kCubeFaces> faces;
    if (latLong.empty() || faceSize < 1) return faces;
    for (int face = 0; face < sandbox::kCubeFaces; ++face) {
        faces[face] = sandbox::Image(faceSize, faceSize);
        for (int y = 0; y < faceSize; ++y)
            for (int x = 0; x < faceSize; ++x) {
                const float s = (x + 0.5f) / faceSize;
                const float t = 1.0f - (y + 0.5f) / faceSize;  // the face's top row is t = 0
                const glm::vec4 c = sandbox::sampleLatLong(latLong, cubeFaceDirection(face, s, t));
                faces[face].set(x, y, glm::u8vec4(glm::round(glm::clamp(c, 0.0f, 1.0f) * kMaxChannel)));
            }
    }
    return faces;
}
