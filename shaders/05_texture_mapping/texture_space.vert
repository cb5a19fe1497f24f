#version 330 core
// Draws a mesh where its texture coordinates are: TEXTURE space, uv (0, 0) at the bottom-left
// of the target, (1, 1) at its top-right. The world position and normal go along unchanged
// (object space = world space in this lab), for shading computed at each texel (view bake).
layout(location = 0) in vec3 aPosition;  // world space
layout(location = 1) in vec3 aNormal;    // world space
layout(location = 2) in vec2 aUv;        // texture space

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv;

void main() {
    vWorldPosition = aPosition;
    vWorldNormal = aNormal;
    vUv = aUv;
    gl_Position = vec4(aUv * 2.0 - 1.0, 0.0, 1.0);
}
