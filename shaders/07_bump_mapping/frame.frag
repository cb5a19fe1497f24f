#version 330 core
// Lab 07, view tangent_frame: each line in its own colour.
in vec3 vColour;
out vec4 fragColour;

void main() {
    fragColour = vec4(vColour, 1.0);
}
