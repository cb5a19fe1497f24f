#version 330 core
// The skybox: one triangle over the whole viewport at the far plane (depth 1), each pixel's
// view-ray direction in WORLD space for the fragment shader.
uniform mat4 uInverseViewRotationProjection;  // inverse(projection * view without translation)

out vec3 vDirection;

void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
    vec4 world = uInverseViewRotationProjection * vec4(corner, 1.0, 1.0);
    vDirection = world.xyz / world.w;
    gl_Position = vec4(corner, 1.0, 1.0);  // z = w: depth 1, behind everything (GL_LEQUAL)
}
