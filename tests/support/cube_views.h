#pragma once
// Why: the CPU and GPU cube-map tests must check the faces against one and the same table.
#include <array>

#include <glm/glm.hpp>

namespace sandbox::testing {

// Looking at one cube face from inside, in a right-handed world: the viewer's right is
// forward x up (procedural.h), so the face's top-left is forward + up - right.
struct CubeFaceView {
    glm::vec3 forward, up;
    glm::vec3 right() const { return glm::cross(forward, up); }
};

// In GL's face order: +X, -X, +Y, -Y, +Z, -Z.
inline const std::array<CubeFaceView, 6> kCubeFaceViews = {{
    {{1, 0, 0}, {0, 1, 0}},
    {{-1, 0, 0}, {0, 1, 0}},
    {{0, 1, 0}, {0, 0, 1}},    // looking up after facing -Z
    {{0, -1, 0}, {0, 0, -1}},  // looking down after facing -Z
    {{0, 0, 1}, {0, 1, 0}},
    {{0, 0, -1}, {0, 1, 0}},
}};

// The direction through face coordinates (s, t) in 0..1 of face `face`, from GL's table
// (GL 3.3 core, table 3.21): direction = axis + sc * sDirection + tc * tDirection.
inline glm::vec3 glFaceDirection(int face, float s, float t) {
    struct Frame {
        glm::vec3 axis, sDirection, tDirection;
    };
    static const std::array<Frame, 6> kFrames = {{
        {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
    }};
    const Frame& f = kFrames.at(size_t(face));
    return f.axis + (2.0f * s - 1.0f) * f.sDirection + (2.0f * t - 1.0f) * f.tDirection;
}

}  // namespace sandbox::testing
