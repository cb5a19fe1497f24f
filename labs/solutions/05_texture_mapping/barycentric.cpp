// Lab 05 — barycentric coordinates: the reference solution of labs/05_texture_mapping/
// barycentric.cpp (the build compiles it as referenceBarycentric and referenceInterpolate, for
// --solution and the grader). Signed areas of the sub-triangles over the whole triangle's.
#include "barycentric.h"

namespace {

// Twice the signed area of the triangle (0, u, v): positive when v is counter-clockwise of u.
// In double, so that a near-degenerate triangle's small area keeps its digits.
double cross2(glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; }

}  // namespace

glm::vec3 barycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const glm::dvec2 pd(p), ad(a), bd(b), cd(c);
    const double area = cross2(bd - ad, cd - ad);
    if (area == 0.0) return kNoWeights;
    const double phiI = cross2(bd - pd, cd - pd) / area;
    const double phiJ = cross2(cd - pd, ad - pd) / area;
    return glm::vec3(glm::dvec3(phiI, phiJ, 1.0 - phiI - phiJ));
}

glm::vec3 interpolate(glm::vec3 weights, glm::vec3 fi, glm::vec3 fj, glm::vec3 fk) {
    return weights.x * fi + weights.y * fj + weights.z * fk;
}
