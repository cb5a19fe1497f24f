#version 330 core
// One triangle over the whole viewport, with uv from (0, 0) at its bottom-left to (1, 1) at
// its top-right: for showing a 2D picture (an image, a cube cross) in a panel.
out vec2 vUv;

void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    vUv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
