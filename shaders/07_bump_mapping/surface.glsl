// Lab 07's vertex stage (surface.vert, displaced.vert): object space -> world and clip space,
// with the texture coordinates and the tangent. With DISPLACED defined (displaced.vert) the
// vertex first moves along its normal by the height there, your displacedPosition(). The
// fragment shader gets the point, the normal and the tangent in WORLD space, uv in texture space.
// displaced.vert does not draw the surface: it moves each vertex once per height map and
// strength, drawn as one point on a texel of a float picture that keeps its WORLD-space
// position (bump_draw.cpp), and the moved mesh is drawn with surface.vert, frame after frame.
layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length
layout(location = 2) in vec2 aUv;        // texture space
layout(location = 3) in vec4 aTangent;   // object space xyz (along +u), w = handedness (geometry/mesh.h)

uniform mat4 uModel;         // object -> world
uniform mat3 uNormalMatrix;  // object -> world for normals
uniform mat4 uView;          // world -> view
uniform mat4 uProjection;    // view -> clip

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv;
out vec4 vWorldTangent;  // xyz world space, w the handedness

#ifdef DISPLACED
#include "07_bump_mapping/bump_mapping.glsl"
uniform sampler2D uHeight;
uniform float uKn;
uniform vec2 uPointsSize;  // the float picture's texels: vertex k on texel (k % width, k / width)
#endif

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldNormal = uNormalMatrix * aNormal;
#ifdef DISPLACED
    // A vertex shader has no screen derivatives to pick a mip level: the full-size map.
    world.xyz = displacedPosition(world.xyz, vWorldNormal, textureLod(uHeight, aUv, 0.0).r, uKn);
#endif
    vWorldPosition = world.xyz;
    vUv = aUv;
    // A tangent lies in the surface, so it moves with the model matrix, not the normal matrix.
    vWorldTangent = vec4(mat3(uModel) * aTangent.xyz, aTangent.w);
#ifdef DISPLACED
    int width = int(uPointsSize.x);
    vec2 texel = vec2(gl_VertexID % width, gl_VertexID / width) + 0.5;  // its centre
    gl_Position = vec4(texel / uPointsSize * 2.0 - 1.0, 0.0, 1.0);
#else
    gl_Position = uProjection * uView * world;
#endif
}
