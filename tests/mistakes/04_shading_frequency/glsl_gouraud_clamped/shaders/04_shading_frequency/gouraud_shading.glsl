// Mistake: gouraudShading clamps the vertex colour to [0, 1] before the rasteriser blends the colours.
// Lab 04 — 高德洛着色 Gouraud shading: the reference solution of
// shaders/04_shading_frequency/gouraud_shading.glsl. Every vector and position is in WORLD space.
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// The colour of one vertex: blinnPhong with the unit vertex normal (the rasteriser then
// interpolates the colours).
vec3 gouraudShading(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    return clamp(blinnPhong(m, light, Ia, p, normalize(n), eye), 0.0, 1.0);
}
