#version 330 core
// Lab 07: a moved vertex's WORLD-space position (displaced.vert), kept in a float picture.
in vec3 vWorldPosition;
out vec4 fragPosition;

void main() {
    fragPosition = vec4(vWorldPosition, 1.0);
}
