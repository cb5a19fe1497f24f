#version 330 core
// A 2D picture as it is (the probe, the lat-long map), uv in the picture's texture space.
in vec2 vUv;
uniform sampler2D uImage;
out vec4 fragColour;

void main() {
    fragColour = vec4(texture(uImage, vUv).rgb, 1.0);
}
