// Mistake: faceNormal crosses the derivatives in the wrong order, cross(dPdy, dPdx): the normal points into the surface.
// Lab 04 — 平面着色 Flat shading: the reference solution of
// shaders/04_shading_frequency/flat_shading.glsl. Every vector and position is in WORLD space.
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// N = cross(dp/dx, dp/dy) / ||cross(dp/dx, dp/dy)||: the triangle's plane, facing the camera;
// (0, 0, 0) when the two are parallel (no plane, no normal).
vec3 faceNormal(vec3 dPdx, vec3 dPdy) {
    vec3 c = cross(dPdy, dPdx);
    float length2 = dot(c, c);
    return length2 > 0.0 ? c * inversesqrt(length2) : vec3(0.0);
}

// One colour per triangle: blinnPhong at the triangle's shading point with its face normal.
vec3 flatShading(Material m, PointLight light, vec3 Ia, vec3 facePoint, vec3 dPdx, vec3 dPdy, vec3 eye) {
    return blinnPhong(m, light, Ia, facePoint, faceNormal(dPdx, dPdy), eye);
}
