#version 330 core
// Unlit: every fragment of a card gets the card's colour.
uniform vec3 uColour;

out vec4 fragColour;

void main() {
    fragColour = vec4(uColour, 1.0);
}
