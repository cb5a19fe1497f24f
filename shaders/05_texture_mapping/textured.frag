#version 330 core
// Lab 05, view textured: Blinn-Phong (your lab-03 blinnPhong()) with kd read from the texture
// at the interpolated uv by your textureKd(), and ka = kd. Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"
#include "05_texture_mapping/texture_mapping.glsl"

in vec2 vUv;  // texture space
uniform sampler2D uAlbedo;

out vec4 fragColour;

void main() {
    Material m = uMaterial;
    m.kd = textureKd(uAlbedo, vUv);
    m.ka = m.kd;
    fragColour = vec4(blinnPhong(m, uLight, uAmbientIntensity, vWorldPosition, surfaceNormal(), uEye), 1.0);
}
