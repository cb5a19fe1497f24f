#version 330 core
// Object space -> world space and clip space, with the texture coordinates: common/world.vert
// plus uv. The fragment shader gets the shading point and normal in WORLD space and uv in
// TEXTURE space, each interpolated perspective-correctly (GLSL's default, `smooth`).
layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length
layout(location = 2) in vec2 aUv;        // texture space

uniform mat4 uModel;         // object -> world
uniform mat3 uNormalMatrix;  // object -> world for normals
uniform mat4 uView;          // world -> view
uniform mat4 uProjection;    // view -> clip

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vWorldNormal = uNormalMatrix * aNormal;
    vUv = aUv;
    gl_Position = uProjection * uView * world;
}
