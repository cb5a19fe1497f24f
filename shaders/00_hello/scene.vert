#version 330 core
// Object space -> clip space. Attribute locations are the project's (geometry/mesh.h).
layout(location = 0) in vec3 aPosition;  // object space

uniform mat4 uModel;       // object -> world
uniform mat4 uView;        // world -> view
uniform mat4 uProjection;  // view -> clip

void main() {
    gl_Position = uProjection * uView * uModel * vec4(aPosition, 1.0);
}
