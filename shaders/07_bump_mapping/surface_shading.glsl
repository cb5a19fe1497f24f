// What lab 07's lit fragment shaders share: the inputs of surface.glsl, the surface's colour
// (uAlbedo: a model's texture, else white, times kd and ka), and the output: Blinn-Phong (your
// lab-03 blinnPhong()) with the normal a shader chose, or that normal itself as a colour.
// Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"

in vec2 vUv;            // texture space
in vec4 vWorldTangent;  // world space xyz, w the handedness

uniform sampler2D uAlbedo;
uniform bool uShowNormals;  // the normals view: n * 0.5 + 0.5 instead of the shading

out vec4 fragColour;

void shadeWith(vec3 n) {
    if (uShowNormals) {
        fragColour = vec4(n * 0.5 + 0.5, 1.0);
        return;
    }
    Material m = uMaterial;
    vec3 albedo = texture(uAlbedo, vUv).rgb;
    m.kd *= albedo;
    m.ka *= albedo;
    fragColour = vec4(blinnPhong(m, uLight, uAmbientIntensity, vWorldPosition, n, uEye), 1.0);
}
