#version 330 core
// Lab 05, view perspective: the checkerboard at the uv that uUvSource picks, or that uv itself
// as a colour (uShowUv: red u / tiles, green v / tiles).
#include "05_texture_mapping/texture_mapping.glsl"

noperspective in vec2 vAffineUv;
noperspective in vec3 vPerspectiveVarying;
smooth in vec2 vSmoothUv;

uniform int uUvSource;  // 0: affine, 1: your perspectiveCorrect(), 2: the GPU's smooth
uniform sampler2D uAlbedo;
uniform bool uShowUv;
uniform vec2 uTiles;    // the floor's uv at its far corner

out vec4 fragColour;

void main() {
    vec2 uv = uUvSource == 0 ? vAffineUv : uUvSource == 1 ? perspectiveCorrect(vPerspectiveVarying) : vSmoothUv;
    fragColour = vec4(uShowUv ? vec3(uv / uTiles, 0.0) : textureKd(uAlbedo, uv), 1.0);
}
