// Lab 03 — 环境光 Ambient lighting, and the whole Blinn-Phong reflection model.
// YOUR FILE: fill in the two TODOs.
//
// Every vector and position here is in WORLD space; directions are unit vectors.
// This file includes your lab-01 and lab-02 files, so blinnPhong() is built from your own
// toLight, squaredDistance, lambertDiffuse, halfVector and blinnPhongSpecular.
//
// Run:   ./sandbox run 03_ambient          (--solution shows the reference)
// Check: ./sandbox check 3
#include "01_diffuse/diffuse.glsl"
#include "02_specular/specular.glsl"
#include "common/blinn_phong_types.glsl"

// The ambient term La (环境光着色): a constant that depends on no light direction.
// ("Blinn-Phong 模型假定环境光着色不依赖于任何光线; 增加一个固定的常数 I_a 以近似环境光")
vec3 ambient(vec3 ka, vec3 Ia) {
    // TODO: La = ka Ia   (per RGB channel; no I / r^2, no n . l: it is not from the light)
    return vec3(0.0);
}

// The Blinn-Phong reflection at the shading point p with unit normal n, seen from the camera
// at `eye` (a position), lit by `light` and the ambient light Ia.
// ("Ambient + Diffuse + Specular = Blinn-Phong Reflection")
vec3 blinnPhong(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    // TODO: L = La + Ld + Ls
    //         = ka Ia + kd (I/r^2) max(0, n . l) + ks (I/r^2) max(0, n . h)^p
    //       Build it from your functions: l = toLight(p, light.position),
    //       v = toLight(p, eye), r^2 = squaredDistance(p, light.position), then
    //       ambient(m.ka, Ia) + lambertDiffuse(...) + blinnPhongSpecular(..., m.p).
    //       (Here p is the shading point; the exponent is m.p.)
    //       The starter returns the ambient term only: adding Ld and Ls is your job.
    return ambient(m.ka, Ia);
}
