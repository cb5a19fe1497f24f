// MISTAKE (exponent_on_ks): the exponent p on the whole product, ks and I / r^2 included.
// Lab 02 — 高光 Specular highlights: the reference solution of shaders/02_specular/specular.glsl.
// Every vector and position is in WORLD space; n, v and l are unit vectors.
#include "01_diffuse/diffuse.glsl"

// h = bisector(v, l) = (v + l) / ||v + l||   (半程向量 half vector)
vec3 halfVector(vec3 v, vec3 l) {
    vec3 bisector = v + l;
    float len = length(bisector);
    // v = -l has no bisector (the labs never pass it); return v rather than 0 / 0 = NaN.
    if (len < 1e-6) return v;
    return bisector / len;
}

// Ls = ks (I / r^2) max(0, n . h)^p   (Blinn-Phong 高光着色; no max(0, n . l) factor)
vec3 blinnPhongSpecular(vec3 ks, float I, float r2, vec3 n, vec3 v, vec3 l, float p) {
    vec3 h = halfVector(v, l);
    return pow(ks * (I / r2) * max(0.0, dot(n, h)), vec3(p));
}
