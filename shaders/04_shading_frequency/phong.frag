#version 330 core
// Lab 04: Phong 着色法 Phong shading with your phongShading() (04_shading_frequency/
// phong_shading.glsl): the lighting at every pixel, at its own world position, with the
// vertex normals interpolated (common/world.vert's vWorldNormal) and re-normalised.
// Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "04_shading_frequency/phong_shading.glsl"

out vec4 fragColour;

void main() {
    fragColour = vec4(phongShading(uMaterial, uLight, uAmbientIntensity, vWorldPosition, vWorldNormal, uEye), 1.0);
}
