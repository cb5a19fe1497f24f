#version 330 core
// Lab 05, view perspective: the floor's uv three ways. The rasteriser interpolates a
// `noperspective` output with the screen's barycentric weights, a `smooth` one (the default)
// perspective-correctly. Positions in WORLD space (the floor's model matrix is the identity).
#include "05_texture_mapping/texture_mapping.glsl"

layout(location = 0) in vec3 aPosition;  // world space
layout(location = 2) in vec2 aUv;        // texture space

uniform mat4 uView;        // world -> view
uniform mat4 uProjection;  // view -> clip

noperspective out vec2 vAffineUv;               // uv on the screen: affine
noperspective out vec3 vPerspectiveVarying;     // your perspectiveVarying(uv, w)
smooth out vec2 vSmoothUv;                      // the GPU's own perspective correction

void main() {
    gl_Position = uProjection * uView * vec4(aPosition, 1.0);
    vAffineUv = aUv;
    vPerspectiveVarying = perspectiveVarying(aUv, gl_Position.w);
    vSmoothUv = aUv;
}
