// Lab 06: the environment in the direction of each pixel's view ray (env_lookup.glsl).
#include "06_environment_mapping/env_lookup.glsl"

in vec3 vDirection;  // world space
out vec4 fragColour;

void main() {
    fragColour = vec4(environment(vDirection), 1.0);
}
