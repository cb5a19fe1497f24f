#version 330 core
// Lab 07: the surface's own interpolated normal, no bump: flat Blinn-Phong.
#include "07_bump_mapping/surface_shading.glsl"

void main() {
    shadeWith(surfaceNormal());
}
