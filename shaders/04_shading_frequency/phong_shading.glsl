// Lab 04 — 着色频率 Shading frequencies: Phong 着色法 Phong shading.
// YOUR FILE: fill in the two TODOs.
//
// Phong shading shades each PIXEL ("对每个像素进行着色"): it computes a normal at every pixel
// by interpolating the triangle's vertex normals with the barycentric weights ("利用重心坐标
// 插值三角形顶点的法向量"),  normal(x) = normal(x_i) phi_i + normal(x_j) phi_j + normal(x_k) phi_k,
// and evaluates the lighting there. It is NOT the Blinn-Phong reflection model (the same
// person invented both): Phong shading says where to shade, Blinn-Phong how.
// Every position and vector here is in WORLD space. This file includes your lab-03 file.
//
// Run:   ./sandbox run 04_shading_frequency --view phong     (--solution shows the reference)
// Check: ./sandbox check 4
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// The unit normal at a pixel from the interpolated normal n. A weighted average of unit
// vectors is shorter than 1 (between two normals 60 degrees apart, half-way: 0.87), so
// "需要对插值后的法向量进行归一化" — the interpolated normal must be re-normalised.
vec3 interpolatedNormal(vec3 n) {
    // TODO: return n / ||n||.
    //       If n is (0, 0, 0) (vertex normals that cancel out, or a vertex that has none)
    //       it has no direction: return vec3(0.0) then, never NaN.
    return vec3(0.0);
}

// The colour of one pixel at world position p, with the interpolated (not unit) normal n.
vec3 phongShading(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    // TODO: L = blinnPhong(m, light, Ia, p, interpolatedNormal(n), eye)
    //       The starter returns the ambient term only.
    return ambient(m.ka, Ia);
}
