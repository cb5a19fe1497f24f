#version 330 core
// Lab 08, the ray-traced views' first step: each pixel's surface point (WORLD space) and which
// object it is on, for the CPU to cast shadow rays from (RGBA32F: xyz the point, w the object).
in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec4 vLightClip;
uniform float uObject;
out vec4 fragPosition;

void main() {
    fragPosition = vec4(vWorldPosition, uObject);
}
