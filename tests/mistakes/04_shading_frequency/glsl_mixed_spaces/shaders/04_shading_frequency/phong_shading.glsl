// Mistake: lighting in mixed spaces: the shading point and the normal in view space (uView, the eye at the origin), the light at its world-space position.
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
uniform mat4 uView;  // world -> view

vec3 phongShading(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    vec3 viewPosition = vec3(uView * vec4(p, 1.0));
    vec3 viewNormal = mat3(uView) * interpolatedNormal(n);
    return blinnPhong(m, light, Ia, viewPosition, viewNormal, vec3(0.0));
}
