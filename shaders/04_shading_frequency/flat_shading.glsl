// Lab 04 — 着色频率 Shading frequencies: 平面着色 Flat shading.
// YOUR FILE: fill in the two TODOs.
//
// Flat shading shades each triangle ONCE: "三角形是一个平面 (有一个法向量)" — a triangle is a
// plane with one normal, the face normal, and gets one colour. Every position and vector here
// is in WORLD space; directions are unit vectors. This file includes your lab-03 file, so
// flatShading() is built on your own blinnPhong().
//
// Run:   ./sandbox run 04_shading_frequency --view flat      (--solution shows the reference)
// Check: ./sandbox check 4
#include "03_ambient/ambient.glsl"
#include "common/blinn_phong_types.glsl"

// The unit face normal N of a triangle, from two vectors that lie in its plane.
// flat.frag passes dPdx = dFdx(p) and dPdy = dFdy(p): how the fragment's world position p
// changes from one pixel to the next, to the right (x) and upwards (y) on the screen. Both
// lie in the triangle's plane, so their cross product is perpendicular to it, and in THIS
// order (x then y) it points out of the triangle's front side, towards the camera.
vec3 faceNormal(vec3 dPdx, vec3 dPdy) {
    // TODO: N = cross(dPdx, dPdy) / ||cross(dPdx, dPdy)||   (this order; normalise!)
    //       If dPdx and dPdy are parallel (a triangle seen exactly edge-on, or one without
    //       area) the cross product is (0, 0, 0) and has no direction: return vec3(0.0)
    //       then — normalize(vec3(0.0)) is 0/0 = NaN.
    return vec3(0.0);
}

// The colour of a whole triangle: Blinn-Phong once, at the triangle's shading point facePoint
// (flat.frag passes the position of the triangle's last vertex, the same for all its pixels)
// with its face normal — so every pixel of the triangle gets the same colour.
vec3 flatShading(Material m, PointLight light, vec3 Ia, vec3 facePoint, vec3 dPdx, vec3 dPdy, vec3 eye) {
    // TODO: L = blinnPhong(m, light, Ia, facePoint, N, eye) with N = faceNormal(dPdx, dPdy).
    //       The starter returns the ambient term only.
    return ambient(m.ka, Ia);
}
