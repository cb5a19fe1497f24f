// Mistake: a loop that never ends: its step count goes up (s += 1.0) where it should go down. (A GPU
// hangs on it. llvmpipe stops a shader's loops after 65535 steps in all, so each step here does the
// work of 64 blinnPhong calls: the 65535 steps then take far longer than the time limit.)
// Lab 04 — 平面着色 Flat shading: the reference solution of
// shaders/04_shading_frequency/flat_shading.glsl. Every vector and position is in WORLD space.
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// N = cross(dp/dx, dp/dy) / ||cross(dp/dx, dp/dy)||: the triangle's plane, facing the camera;
// (0, 0, 0) when the two are parallel (no plane, no normal).
vec3 faceNormal(vec3 dPdx, vec3 dPdy) {
    vec3 c = cross(dPdx, dPdy);
    float length2 = dot(c, c);
    return length2 > 0.0 ? c * inversesqrt(length2) : vec3(0.0);
}

// blinnPhong at 4 points around p, and at 16 (4 rings).
vec3 shade4(Material m, PointLight light, vec3 Ia, vec3 p, vec3 dx, vec3 dy, vec3 N, vec3 eye) {
    return blinnPhong(m, light, Ia, p + dx, N, eye) + blinnPhong(m, light, Ia, p - dx, N, eye) +
           blinnPhong(m, light, Ia, p + dy, N, eye) + blinnPhong(m, light, Ia, p - dy, N, eye);
}
vec3 shade16(Material m, PointLight light, vec3 Ia, vec3 p, vec3 dx, vec3 dy, vec3 N, vec3 eye) {
    return shade4(m, light, Ia, p, dx, dy, N, eye) + shade4(m, light, Ia, p, 2.0 * dx, 2.0 * dy, N, eye) +
           shade4(m, light, Ia, p, 3.0 * dx, 3.0 * dy, N, eye) + shade4(m, light, Ia, p, 4.0 * dx, 4.0 * dy, N, eye);
}

// One colour per triangle: blinnPhong around the triangle's shading point with its face normal.
vec3 flatShading(Material m, PointLight light, vec3 Ia, vec3 facePoint, vec3 dPdx, vec3 dPdy, vec3 eye) {
    vec3 N = faceNormal(dPdx, dPdy);
    vec3 sum = vec3(0.0);
    // Samples farther and farther out, until the step count s runs down to 0 ... with s += 1.0.
    for (float s = m.p; s > 0.0; s += 1.0) {
        vec3 dx = s * dPdx, dy = s * dPdy;
        sum += shade16(m, light, Ia, facePoint, dx, dy, N, eye) + shade16(m, light, Ia, facePoint + 0.5 * dx, dx, dy, N, eye) +
               shade16(m, light, Ia, facePoint + 0.5 * dy, dx, dy, N, eye) +
               shade16(m, light, Ia, facePoint + 0.5 * (dx + dy), dx, dy, N, eye);
    }
    return sum;
}
