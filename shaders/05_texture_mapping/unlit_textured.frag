#version 330 core
// Lab 05: the texture's colour itself, no lighting: your textureKd() (GL's filtering), or with
// uBilinearByHand your bilinear() from the four nearest texels.
#include "05_texture_mapping/texture_mapping.glsl"

in vec2 vUv;  // texture space
uniform sampler2D uAlbedo;
uniform bool uBilinearByHand;

out vec4 fragColour;

void main() {
    fragColour = vec4(uBilinearByHand ? bilinear(uAlbedo, vUv).rgb : textureKd(uAlbedo, vUv), 1.0);
}
