#version 330 core
// Lab 03: one term of Blinn-Phong, or the whole model, with your functions
// (03_ambient/ambient.glsl, which includes your lab-01 and lab-02 files).
// Everything in WORLD space. The colour written is the term (clamped to 0..1, no gamma).
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"

// Which term to show; the C++ side (labs/03_ambient/scene.h) uses the same numbers.
const int kTermAmbient = 0;     // La = ambient(ka, Ia)
const int kTermDiffuse = 1;     // Ld = lambertDiffuse(...)
const int kTermSpecular = 2;    // Ls = blinnPhongSpecular(...)
const int kTermBlinnPhong = 3;  // L = blinnPhong(...)
uniform int uTerm;

out vec4 fragColour;

void main() {
    vec3 p = vWorldPosition;
    vec3 n = surfaceNormal();
    vec3 L;
    if (uTerm == kTermBlinnPhong) {
        L = blinnPhong(uMaterial, uLight, uAmbientIntensity, p, n, uEye);
    } else if (uTerm == kTermAmbient) {
        L = ambient(uMaterial.ka, uAmbientIntensity);
    } else {
        vec3 l = toLight(p, uLight.position);
        float r2 = squaredDistance(p, uLight.position);
        L = uTerm == kTermDiffuse
                ? lambertDiffuse(uMaterial.kd, uLight.intensity, r2, n, l)
                : blinnPhongSpecular(uMaterial.ks, uLight.intensity, r2, n, toLight(p, uEye), l, uMaterial.p);
    }
    fragColour = vec4(L, 1.0);
}
