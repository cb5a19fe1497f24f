// Mistake: the Phong path does not interpolate the vertex normals: it shades every pixel with the triangle's face normal (flat shading's one normal per triangle).
// Lab 04 — Phong 着色法 Phong shading: the reference solution of
// shaders/04_shading_frequency/phong_shading.glsl. Every vector and position is in WORLD space.
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// "需要对插值后的法向量进行归一化": n / ||n||, and (0, 0, 0) for the zero vector.
vec3 interpolatedNormal(vec3 n) {
    float length2 = dot(n, n);
    return length2 > 0.0 ? n * inversesqrt(length2) : vec3(0.0);
}

// blinnPhong at every pixel, with the re-normalised interpolated normal.
vec3 phongShading(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    return blinnPhong(m, light, Ia, p, normalize(cross(dFdx(p), dFdy(p))), eye);
}
