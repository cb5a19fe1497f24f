#version 330 core
// Lab 08, pass 2 (阴影测试阶段): common/world.vert's outputs (the shading point and normal in
// WORLD space), and the point in the light's clip space, to look it up in the shadow map.
layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length

uniform mat4 uModel;           // object -> world
uniform mat3 uNormalMatrix;    // object -> world for normals
uniform mat4 uView;            // world -> the camera's view
uniform mat4 uProjection;      // view -> clip
uniform mat4 uLightView;       // world -> light view
uniform mat4 uLightProjection; // light view -> light clip

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec4 vLightClip;  // LIGHT CLIP space: affine in the world position, so interpolation keeps it exact

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vWorldNormal = uNormalMatrix * aNormal;
    vLightClip = uLightProjection * uLightView * world;
    gl_Position = uProjection * uView * world;
}
