// Lab 07 — 凹凸贴图 Bump mapping: height -> normal -> shading.
// YOUR FILE: fill in the six TODOs. The shaders that call them are given (surface.glsl,
// bumped.frag, normal_mapped.frag, normal_bake.frag).
//
// A texture can store the height of each point above the real surface. Bump mapping keeps
// the surface where it is and only tilts its normal, as if the height were there, for shading
// ("仅用于着色计算"): fine detail without more triangles. Displacement (the last function)
// really moves the vertices, and needs the triangles.
//
// Spaces: TANGENT space has x along T (+u of the texture), y along B (+v), z along the normal;
// everything else is in WORLD space. The height h(u, v) is the map's red channel, in [0, 1].
//
// Run:   ./sandbox run 07_bump_mapping --view bump
// Check: ./sandbox check 7

// The finite differences (GAMES101's form of the lecture's height -> normal), one texel
// apart, w x h the map's size at level 0 (textureSize), heights read with texture():
//     dU = kh * kn * (h(u + 1/w, v) - h(u, v)),   dV = kh * kn * (h(u, v + 1/h) - h(u, v)).
// The map repeats (GL_REPEAT), so u + 1/w past 1 reads the first column again.
vec2 heightDifferences(sampler2D heightMap, vec2 uv, float kh, float kn) {
    // TODO: (dU, dV) as above.
    return vec2(0.0);  // the starter: no slope anywhere, a flat surface
}

// The perturbed normal in TANGENT space: n_t = normalize(-dU, -dV, 1) for d = (dU, dV). The
// surface rises along +u where dU > 0, so its normal leans back, towards -u.
vec3 tangentSpaceNormal(vec2 d) {
    // TODO
    return vec3(0.0, 0.0, 1.0);  // the starter: the unperturbed normal
}

// The matrix TBN whose columns are T, B and N (world space), from the interpolated normal and
// tangent, neither unit length any more, and no longer perpendicular to each other:
//     N = normalize(normal),
//     T = normalize(tangent.xyz - dot(tangent.xyz, N) N)   (Gram-Schmidt: back into the tangent plane),
//     B = tangent.w * cross(N, T)                          (w = -1 where the texture is mirrored).
// TBN * n_t turns a tangent-space vector into a world-space one.
mat3 tangentFrame(vec3 normal, vec4 tangent) {
    // TODO
    return mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), normalize(normal));  // the starter: T and B made up
}

// The chain: the height map's differences at uv -> n_t -> the unit WORLD-space normal
// normalize(TBN * n_t) that the shading uses instead of the surface's own.
vec3 bumpNormal(sampler2D heightMap, vec2 uv, float kh, float kn, vec3 normal, vec4 tangent) {
    // TODO
    return normalize(normal);  // the starter: no bump
}

// A normal map stores n_t itself, each component in [-1, 1] as a colour c in [0, 1]
// (c = n_t * 0.5 + 0.5): decode it back to a unit vector, normalize(2 c - 1).
vec3 decodeNormal(vec3 colour) {
    // TODO
    return colour;  // the starter: the colour as it is
}

// Displacement mapping, in the vertex shader: the vertex really moves, p' = p + kn * h * n,
// n the unit normal (normal need not be unit length), h the height at the vertex.
vec3 displacedPosition(vec3 position, vec3 normal, float height, float kn) {
    // TODO
    return position;  // the starter: nothing moves
}
