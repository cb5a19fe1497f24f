#version 330 core
// Lab 01: the diffuse term Ld alone, computed with your functions (01_diffuse/diffuse.glsl).
// Everything in WORLD space. The colour written is Ld itself (clamped to 0..1, no gamma).
#include "common/shading_inputs.glsl"
#include "01_diffuse/diffuse.glsl"

out vec4 fragColour;

void main() {
    vec3 p = vWorldPosition;
    vec3 n = surfaceNormal();
    vec3 l = toLight(p, uLight.position);
    float r2 = squaredDistance(p, uLight.position);
    fragColour = vec4(lambertDiffuse(uMaterial.kd, uLight.intensity, r2, n, l), 1.0);
}
