#version 330 core
// A 2D picture as it is (a probe, a lat-long map, a height map), uv in its texture space.
in vec2 vUv;
uniform sampler2D uImage;
out vec4 fragColour;

void main() {
    fragColour = vec4(texture(uImage, vUv).rgb, 1.0);
}
