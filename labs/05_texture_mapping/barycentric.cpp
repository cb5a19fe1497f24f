// Lab 05 — 纹理映射 Texture mapping: 重心坐标 barycentric coordinates. YOUR FILE: fill in the
// two TODOs (the interface and its rules: barycentric.h).
//
// Inside a triangle, every attribute (a colour, a normal, a texture coordinate, a position)
// comes from the three corners' values with the same three weights:
//
//     f(x) = phi_i f_i + phi_j f_j + phi_k f_k,   phi_i + phi_j + phi_k = 1
//
// phi_i is the area of the triangle (p, b, c) opposite corner a, divided by the whole
// triangle's area (signed areas, so a point outside gets a negative weight).
//
// Run:   ./sandbox run 05_texture_mapping --view bake   (your weights bake the lighting into a texture)
// Check: ./sandbox check 5
#include "barycentric.h"

glm::vec3 barycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    // TODO: with the 2D cross product cross(u, v) = u.x * v.y - u.y * v.x,
    //         area   = cross(b - a, c - a)        (twice the signed area of the triangle)
    //         phi_i  = cross(b - p, c - p) / area (the sub-triangle opposite a)
    //         phi_j  = cross(c - p, a - p) / area (opposite b)
    //         phi_k  = 1 - phi_i - phi_j          (or cross(a - p, b - p) / area)
    //       When area is exactly 0 the triangle is degenerate: return kNoWeights (dividing
    //       by 0 gives Inf or NaN).
    //
    // The starter gives every point the weights of the triangle's centre, so the bake view
    // paints each triangle in one flat colour (and fills its whole bounding box).
    (void)p, (void)a, (void)b, (void)c;
    return glm::vec3(1.0f / 3.0f);
}

glm::vec3 interpolate(glm::vec3 weights, glm::vec3 fi, glm::vec3 fj, glm::vec3 fk) {
    // TODO: weights.x * fi + weights.y * fj + weights.z * fk
    //
    // The starter returns the first corner's value.
    (void)weights, (void)fj, (void)fk;
    return fi;
}
