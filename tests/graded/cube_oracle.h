#pragma once
// GL's cube-map face rule (GL 3.3 core, section 3.8.10, table 3.21), in double precision: the
// C++ oracle of lab 06 (hidden: the student writes its inverse). glCubeLookup is what GL does
// with a direction: the face of its major axis, and the face coordinates (s, t) in 0..1 where
// it meets that face. glCubeDirection goes the other way, read from the same table.
// Directions are in WORLD space (right-handed, +y up); faces in GL order +X, -X, +Y, -Y, +Z, -Z.
//
// Ties (a direction on an edge or a corner of the cube): the spec leaves them to the
// implementation; this follows Mesa's (llvmpipe's lp_build_cube_lookup, the grader's driver):
// Z when |z| >= |x| and |z| >= |y|, else Y when |y| >= |x|, else X; the sign is + when the
// major component is >= 0.
#include <glm/glm.hpp>

namespace cube_oracle {

enum Face { kPositiveX, kNegativeX, kPositiveY, kNegativeY, kPositiveZ, kNegativeZ, kFaceCount };

struct CubeLookup {
    int face = kPositiveX;
    double s = 0.0, t = 0.0;  // face coordinates, 0..1
};

// GL's rule for direction r (any length but zero): face, then (sc, tc, ma) from table 3.21 and
// s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.
inline CubeLookup glCubeLookup(const glm::dvec3& r) {
    const glm::dvec3 a = glm::abs(r);
    int face = kPositiveX;
    double sc = 0.0, tc = 0.0, ma = 1.0;
    if (a.z >= a.x && a.z >= a.y) {
        ma = a.z;
        if (r.z >= 0.0) face = kPositiveZ, sc = +r.x, tc = -r.y;
        else            face = kNegativeZ, sc = -r.x, tc = -r.y;
    } else if (a.y >= a.x) {
        ma = a.y;
        if (r.y >= 0.0) face = kPositiveY, sc = +r.x, tc = +r.z;
        else            face = kNegativeY, sc = +r.x, tc = -r.z;
    } else {
        ma = a.x;
        if (r.x >= 0.0) face = kPositiveX, sc = -r.z, tc = -r.y;
        else            face = kNegativeX, sc = +r.z, tc = -r.y;
    }
    return {face, (sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0};
}
inline CubeLookup glCubeLookup(const glm::vec3& r) { return glCubeLookup(glm::dvec3(r)); }

// The direction (major component ±1, not normalised) that glCubeLookup takes to (face, s, t):
// table 3.21 solved for r with |ma| = 1. (0, 0, 0) for a face outside 0..5. No component is
// -0: what a lat-long map sees straight up or down hangs on the sign of a zero z (atan2).
inline glm::dvec3 glCubeDirection(int face, double s, double t) {
    const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
    glm::dvec3 r(0.0);
    switch (face) {
        case kPositiveX: r = {+1.0, -tc, -sc}; break;
        case kNegativeX: r = {-1.0, -tc, +sc}; break;
        case kPositiveY: r = {+sc, +1.0, +tc}; break;
        case kNegativeY: r = {+sc, -1.0, -tc}; break;
        case kPositiveZ: r = {+sc, -tc, +1.0}; break;
        case kNegativeZ: r = {-sc, -tc, -1.0}; break;
        default: break;
    }
    return r + glm::dvec3(0.0);  // -0 + 0 = +0
}

}  // namespace cube_oracle
