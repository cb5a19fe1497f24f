// Lab 02 — 高光 Specular highlights (Blinn-Phong). YOUR FILE: fill in the two TODOs.
//
// Every vector and position here is in WORLD space, and every direction is a unit vector:
// n the surface normal, v the direction from the shading point to the viewer (观察方向),
// l the direction from the shading point to the light (光照方向).
// This file includes your lab-01 file (toLight, squaredDistance, lambertDiffuse), and lab 03
// includes this one, so later labs build on your work.
//
// Run:   ./sandbox run 02_specular          (--solution shows the reference)
// Check: ./sandbox check 2
#include "01_diffuse/diffuse.glsl"

// The half vector h (半程向量): the bisector of v and l, normalised.
// (高光着色: "观察角度与镜面反射角度接近 <=> 半程向量与法向量接近")
vec3 halfVector(vec3 v, vec3 l) {
    // TODO: h = bisector(v, l) = (v + l) / ||v + l||
    //       For v = l this gives v. v + l is zero only when v = -l (the light exactly
    //       opposite the viewer): the labs never pass that, but never return NaN (0 / 0):
    //       return v when ||v + l|| is (nearly) zero.
    return vec3(0.0);
}

// The specular term Ls (镜面反射光) with exponent p (余弦指数).
// (Blinn-Phong 高光着色: Ls = ks (I/r^2) max(0, cos alpha)^p = ks (I/r^2) max(0, n . h)^p)
vec3 blinnPhongSpecular(vec3 ks, float I, float r2, vec3 n, vec3 v, vec3 l, float p) {
    // TODO: h = halfVector(v, l);  Ls = ks (I / r^2) max(0, n . h)^p
    //       Use the half vector h, not the reflection vector R (that would be Phong).
    //       The exponent p applies to max(0, n . h) only; and there is NO max(0, n . l)
    //       factor: the lecture crosses it out ("Blinn-Phong 没有考虑光线与平面的角度").
    return vec3(0.0);
}
