#version 330 core
// Lab 07, view tangent_frame: coloured lines (the T, B and N of each vertex), object space ->
// clip space. The colour rides in the normal's attribute slot.
layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aColour;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vColour;

void main() {
    vColour = aColour;
    gl_Position = uProjection * uView * uModel * vec4(aPosition, 1.0);
}
