#version 330 core
// Lab 05, view perspective: the floor's uv three ways. Positions in WORLD space (the floor's
// model matrix is the identity), uv in TEXTURE space.
//
// Two of them must be interpolated LINEARLY ON THE SCREEN, with the rasteriser's screen-space
// weights alpha_i: GLSL's `noperspective` qualifier does exactly that. But Mesa's clipper
// (llvmpipe and softpipe, Mesa 22.3 at least) gets `noperspective` outputs wrong on a
// triangle it has to clip, and this floor's near corners lie far outside the screen: at a
// wide window its near triangle came out in one flat colour. So the screen-linear values are
// made from `smooth` (perspective-correct) outputs instead, which every driver clips right.
// `smooth` interpolates with the weights lambda_i = (alpha_i / w_i) / sum_j (alpha_j / w_j),
// so a value f sent out as (f w, w) gives back
//     sum_i lambda_i f_i w_i / sum_i lambda_i w_i = sum_i alpha_i f_i,
// f interpolated on the screen, as `noperspective` would give it (perspective.frag divides).
#include "05_texture_mapping/texture_mapping.glsl"

layout(location = 0) in vec3 aPosition;  // world space
layout(location = 2) in vec2 aUv;        // texture space

uniform mat4 uView;        // world -> view
uniform mat4 uProjection;  // view -> clip

smooth out vec2 vAffineUvTimesW;            // uv w: uv on the screen (affine), after the divide
smooth out vec3 vPerspectiveVaryingTimesW;  // your perspectiveVarying(uv, w), times w
smooth out float vW;                        // the clip-space w
smooth out vec2 vSmoothUv;                  // the GPU's own perspective correction

void main() {
    gl_Position = uProjection * uView * vec4(aPosition, 1.0);
    float w = gl_Position.w;
    vAffineUvTimesW = aUv * w;
    vPerspectiveVaryingTimesW = perspectiveVarying(aUv, w) * w;
    vW = w;
    vSmoothUv = aUv;
}
