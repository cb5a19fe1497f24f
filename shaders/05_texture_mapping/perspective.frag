#version 330 core
// Lab 05, view perspective: the checkerboard at the uv that uUvSource picks, or that uv itself
// as a colour (uShowUv: red u / tiles, green v / tiles). perspective.vert says why the
// screen-linear values arrive multiplied by w: dividing by the interpolated w gives them
// interpolated on the screen, as `noperspective` would.
#include "05_texture_mapping/texture_mapping.glsl"

smooth in vec2 vAffineUvTimesW;
smooth in vec3 vPerspectiveVaryingTimesW;
smooth in float vW;
smooth in vec2 vSmoothUv;

uniform int uUvSource;  // 0: affine, 1: your perspectiveCorrect(), 2: the GPU's smooth
uniform sampler2D uAlbedo;
uniform bool uShowUv;
uniform vec2 uTiles;    // the floor's uv at its far corner

out vec4 fragColour;

void main() {
    vec2 affineUv = vAffineUvTimesW / vW;                        // uv on the screen
    vec3 perspectiveVaryingOnScreen = vPerspectiveVaryingTimesW / vW;  // your varying, on the screen
    vec2 uv = uUvSource == 0 ? affineUv : uUvSource == 1 ? perspectiveCorrect(perspectiveVaryingOnScreen) : vSmoothUv;
    fragColour = vec4(uShowUv ? vec3(uv / uTiles, 0.0) : textureKd(uAlbedo, uv), 1.0);
}
