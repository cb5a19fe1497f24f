#version 330 core
// Object space -> world space and clip space, for every lit shader of labs 01 and later.
// The fragment shader receives the shading point and its normal in WORLD space, the space in
// which every vector of the Blinn-Phong labs lives. Attribute locations: geometry/mesh.h.
layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length

uniform mat4 uModel;         // object -> world
uniform mat3 uNormalMatrix;  // object -> world for normals: transpose(inverse(mat3(uModel)))
uniform mat4 uView;          // world -> view
uniform mat4 uProjection;    // view -> clip

out vec3 vWorldPosition;  // world space
out vec3 vWorldNormal;    // world space; interpolation shortens it, so re-normalise per fragment

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vWorldNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * uView * world;
}
