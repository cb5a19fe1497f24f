#version 330 core
// Lab 02: diffuse + specular, Ld + Ls, with your functions (01_diffuse/diffuse.glsl and
// 02_specular/specular.glsl); the Phong term (02_specular/phong.glsl) for the left panel of
// phong_vs_blinn. Everything in WORLD space. The colour written is Ld + Ls (clamped to 0..1,
// no gamma).
#include "common/shading_inputs.glsl"
#include "02_specular/specular.glsl"
#include "02_specular/phong.glsl"

uniform bool uPhong;  // true: phongSpecular (reflection vector) instead of blinnPhongSpecular

out vec4 fragColour;

void main() {
    vec3 p = vWorldPosition;
    vec3 n = surfaceNormal();
    vec3 l = toLight(p, uLight.position);
    vec3 v = toLight(p, uEye);  // the unit vector to the viewer
    float r2 = squaredDistance(p, uLight.position);
    float I = uLight.intensity;
    vec3 Ld = lambertDiffuse(uMaterial.kd, I, r2, n, l);
    vec3 Ls = uPhong ? phongSpecular(uMaterial.ks, I, r2, n, v, l, uMaterial.p)
                     : blinnPhongSpecular(uMaterial.ks, I, r2, n, v, l, uMaterial.p);
    fragColour = vec4(Ld + Ls, 1.0);
}
