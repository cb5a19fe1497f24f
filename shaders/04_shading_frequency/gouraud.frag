#version 330 core
// Lab 04: 高德洛着色 Gouraud shading. No lighting here: the colour is the vertices' colours
// interpolated (gouraud.vert computed them), clamped to 0..1 when written.
in vec3 vGouraudColour;

out vec4 fragColour;

void main() {
    fragColour = vec4(vGouraudColour, 1.0);
}
