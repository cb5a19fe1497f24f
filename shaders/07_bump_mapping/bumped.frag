#version 330 core
// Lab 07: bump mapping, the normal from the height map by your bumpNormal().
#include "07_bump_mapping/surface_shading.glsl"
#include "07_bump_mapping/bump_mapping.glsl"

uniform sampler2D uHeight;
uniform float uKh;
uniform float uKn;

void main() {
    shadeWith(bumpNormal(uHeight, vUv, uKh, uKn, vWorldNormal, vWorldTangent));
}
