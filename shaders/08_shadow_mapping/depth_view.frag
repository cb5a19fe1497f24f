#version 330 core
// Lab 08, view light_depth: the shadow map as grey, black near the light, white far. A
// perspective light's depths are linearised (light_depth.glsl) first: (distance - near) / (far - near).
#include "08_shadow_mapping/light_depth.glsl"

in vec2 vUv;  // the map's texture coordinates (common/panel.vert)
uniform sampler2D uShadowMap;
uniform bool uPerspective;
uniform vec2 uLightNearFar;
out vec4 fragColour;

void main() {
    float d = texture(uShadowMap, vUv).r;
    if (uPerspective) d = (lightDistance(d, uLightNearFar) - uLightNearFar.x) / (uLightNearFar.y - uLightNearFar.x);
    fragColour = vec4(vec3(d), 1.0);
}
