// Lab 06, view metal: your lab-03 blinnPhong() plus the environment reflected by your
// reflectDirection(), weighted by ks: what a metal looks like, faked. Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "03_ambient/ambient.glsl"
#include "06_environment_mapping/env_lookup.glsl"

out vec4 fragColour;

void main() {
    vec3 n = surfaceNormal();
    vec3 v = normalize(uEye - vWorldPosition);
    vec3 lit = blinnPhong(uMaterial, uLight, uAmbientIntensity, vWorldPosition, n, uEye);
    fragColour = vec4(lit + uMaterial.ks * environment(reflectDirection(n, v)), 1.0);
}
