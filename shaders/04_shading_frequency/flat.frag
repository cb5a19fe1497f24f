#version 330 core
// Lab 04: 平面着色 Flat shading with your flatShading() (04_shading_frequency/flat_shading.glsl).
// One normal per triangle, the face normal of its plane, from the screen-space derivatives
// of the world position; one shading point per triangle, its last vertex. Every input is the
// same for all the pixels of a triangle, so it gets one colour. Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "04_shading_frequency/flat_shading.glsl"

flat in vec3 vFlatPosition;  // the triangle's shading point (its last vertex)

out vec4 fragColour;

void main() {
    vec3 L = flatShading(uMaterial, uLight, uAmbientIntensity, vFlatPosition, dFdx(vWorldPosition),
                         dFdy(vWorldPosition), uEye);
    fragColour = vec4(L, 1.0);
}
