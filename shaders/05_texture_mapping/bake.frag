#version 330 core
// Lab 05, view bake: Blinn-Phong (your blinnPhong()) at one texel's world position and normal,
// which your barycentric() and interpolate() found on the CPU; uEye is the camera the
// shading is baked for. Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"

out vec4 fragColour;

void main() {
    fragColour = vec4(blinnPhong(uMaterial, uLight, uAmbientIntensity, vWorldPosition, surfaceNormal(), uEye), 1.0);
}
