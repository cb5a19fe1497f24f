#version 330 core
// Lab 07: a tangent-space normal map made from the height map, one texel per fragment (the
// viewport is the map's size, common/panel.vert's vUv each texel's centre): your
// tangentSpaceNormal(heightDifferences()), stored as n_t * 0.5 + 0.5.
#include "07_bump_mapping/bump_mapping.glsl"

in vec2 vUv;
uniform sampler2D uHeight;
uniform float uKh;
uniform float uKn;
out vec4 fragColour;

void main() {
    vec3 nt = tangentSpaceNormal(heightDifferences(uHeight, vUv, uKh, uKn));
    fragColour = vec4(nt * 0.5 + 0.5, 1.0);
}
