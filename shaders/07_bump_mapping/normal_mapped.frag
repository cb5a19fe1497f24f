#version 330 core
// Lab 07: normal mapping, the tangent-space normal read from a normal map (your
// decodeNormal()) and turned to world space by your tangentFrame().
#include "07_bump_mapping/surface_shading.glsl"
#include "07_bump_mapping/bump_mapping.glsl"

uniform sampler2D uNormalMap;

void main() {
    vec3 nt = decodeNormal(texture(uNormalMap, vUv).rgb);  // tangent space
    shadeWith(normalize(tangentFrame(vWorldNormal, vWorldTangent) * nt));
}
