#version 330 core
// Lab 04, flat shading (and the normals view): common/world.vert, plus the shading point of
// the whole triangle. Everything in WORLD space. Attribute locations: geometry/mesh.h.
layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space

uniform mat4 uModel;         // object -> world
uniform mat3 uNormalMatrix;  // object -> world for normals
uniform mat4 uView;          // world -> view
uniform mat4 uProjection;    // view -> clip

out vec3 vWorldPosition;      // world space, interpolated: its dFdx/dFdy lie in the triangle's plane
out vec3 vWorldNormal;        // world space, interpolated (the normals view)
flat out vec3 vFlatPosition;  // world space, NOT interpolated: every fragment of a triangle gets
                              // the value of its provoking vertex, the LAST of its three

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vFlatPosition = world.xyz;
    vWorldNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * uView * world;
}
