// Lab 06: a perfect mirror. Each pixel shows the environment in the direction the view ray
// bounces to, your reflectDirection(n, v), through the encoding the stage file's ENV_LOOKUP picks (env_lookup.glsl).
// Everything in WORLD space.
#include "common/shading_inputs.glsl"
#include "06_environment_mapping/env_lookup.glsl"

out vec4 fragColour;

void main() {
    vec3 v = normalize(uEye - vWorldPosition);  // towards the camera
    fragColour = vec4(environment(reflectDirection(surfaceNormal(), v)), 1.0);
}
