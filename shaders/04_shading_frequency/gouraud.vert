#version 330 core
// Lab 04: 高德洛着色 Gouraud shading. The lighting happens HERE, in the vertex shader, once per
// vertex, with your gouraudShading() (04_shading_frequency/gouraud_shading.glsl); the
// rasteriser interpolates the colours. Everything in WORLD space.
#include "common/blinn_phong_types.glsl"
#include "04_shading_frequency/gouraud_shading.glsl"

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space

uniform mat4 uModel;         // object -> world
uniform mat3 uNormalMatrix;  // object -> world for normals
uniform mat4 uView;          // world -> view
uniform mat4 uProjection;    // view -> clip

uniform Material uMaterial;
uniform PointLight uLight;
uniform vec3 uAmbientIntensity;  // I_a
uniform vec3 uEye;               // the camera's position, world space

out vec3 vGouraudColour;  // interpolated over the triangle: color(x) = sum color(x_i) phi_i

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vec3 worldNormal = uNormalMatrix * aNormal;
    vGouraudColour = gouraudShading(uMaterial, uLight, uAmbientIntensity, world.xyz, worldNormal, uEye);
    gl_Position = uProjection * uView * world;
}
