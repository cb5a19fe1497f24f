#version 330 core
// Shows the value this fragment writes to the depth buffer (gl_FragCoord.z, 0 at the near
// plane, 1 at the far plane), turned back into view-space distance so that equal steps of
// grey are equal steps of distance: near is black, far is white.
uniform float uNear;
uniform float uFar;

out vec4 fragColour;

// Inverts the perspective depth mapping of glm::perspective (depth range [0, 1]).
float viewDistance(float depth) {
    float ndcZ = 2.0 * depth - 1.0;
    return 2.0 * uNear * uFar / (uFar + uNear - ndcZ * (uFar - uNear));
}

void main() {
    float grey = (viewDistance(gl_FragCoord.z) - uNear) / (uFar - uNear);
    fragColour = vec4(vec3(grey), 1.0);
}
