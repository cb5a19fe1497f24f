// Lab 04 — 着色频率 Shading frequencies: 高德洛着色 Gouraud shading.
// YOUR FILE: fill in the TODO.
//
// Gouraud shading shades each VERTEX ("对每个顶点进行着色"): gouraud.vert, a vertex shader,
// calls gouraudShading() once per vertex, and the rasteriser interpolates the three colours
// of a triangle over its inside with the barycentric weights ("基于重心坐标对三角形内部的点
// 进行着色"):  color(x) = color(x_i) phi_i + color(x_j) phi_j + color(x_k) phi_k.
// Every position and vector here is in WORLD space. This file includes your lab-03 file.
// It is compiled into a VERTEX shader: no dFdx/dFdy here.
//
// Run:   ./sandbox run 04_shading_frequency --view gouraud   (--solution shows the reference)
// Check: ./sandbox check 4
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// The colour of one vertex at world position p with the vertex normal n. n is the vertex's
// normal as the normal matrix delivers it: it points the right way, but is not necessarily
// unit length (a scaled model lengthens or shortens it). It is never (0, 0, 0) here.
vec3 gouraudShading(Material m, PointLight light, vec3 Ia, vec3 p, vec3 n, vec3 eye) {
    // TODO: L = blinnPhong(m, light, Ia, p, n / ||n||, eye)   (the VERTEX normal, normalised)
    //       The starter returns the ambient term only.
    return ambient(m.ka, Ia);
}
