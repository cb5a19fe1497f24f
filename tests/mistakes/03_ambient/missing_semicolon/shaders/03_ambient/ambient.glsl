// MISTAKE: a missing semicolon: the file does not compile, so every test fails with the compiler's message.
// Lab 03 — 环境光 Ambient lighting and Blinn-Phong: the reference solution of
// shaders/03_ambient/ambient.glsl. Every vector and position is in WORLD space.
#include "01_diffuse/diffuse.glsl"
#include "02_specular/specular.glsl"
#include "common/blinn_phong_types.glsl"

// La = ka Ia   (环境光着色)
vec3 ambient(vec3 ka, vec3 Ia) {
    return ka * Ia
}

// L = La + Ld + Ls = ka Ia + kd (I/r^2) max(0, n . l) + ks (I/r^2) max(0, n . h)^p
vec3 blinnPhong(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    vec3 l = toLight(p, light.position);
    vec3 v = toLight(p, eye);
    float r2 = squaredDistance(p, light.position);
    return ambient(m.ka, Ia)
         + lambertDiffuse(m.kd, light.intensity, r2, n, l)
         + blinnPhongSpecular(m.ks, light.intensity, r2, n, v, l, m.p);
}
