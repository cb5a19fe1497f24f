#version 330 core
// Unlit: every fragment gets uColour (e.g. the marker that shows where the light is).
uniform vec3 uColour;

out vec4 fragColour;

void main() {
    fragColour = vec4(uColour, 1.0);
}
