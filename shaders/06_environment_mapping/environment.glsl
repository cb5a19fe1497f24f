// Lab 06 — 环境光贴图 Environment mapping. YOUR FILE: fill in the five TODOs.
//
// The light arriving from every direction, stored in a texture and looked up by direction:
// a mirror shows, at each pixel, the environment in the direction the view ray bounces to
// ("根据视线方向和表面法线在球面上选择对应的纹理"). No ray tracing, so no moving lights, no
// reflections of reflections and no object sees itself.
// Every direction and vector here is in WORLD space (right-handed, +y up); a direction need
// not have unit length unless a function says so.
//
// Run:   ./sandbox run 06_environment_mapping --view mirror_cube   (and mirror_latlong, mirror_probe, faces)
// Check: ./sandbox check 6

// The mirror direction: the view direction v (unit, from the surface point TOWARDS the camera)
// reflected about the unit normal n:  r = 2 (n . v) n - v. It points away from the surface.
// (GLSL's reflect(I, n) = I - 2 (n . I) n wants the incident vector I = -v, from the camera.)
vec3 reflectDirection(vec3 n, vec3 v) {
    // TODO: r = 2 (n . v) n - v, by hand.
    //       The starter returns the normal: the sphere shows what lies along its normals.
    return n;
}

// 球面环境贴图 the spherical (lat-long) map: direction d -> (u, v) in the convention of
// common/texture/texture.h: with d normalised,
//   u = atan(d.x, -d.z) / (2 pi) + 0.5     (0.5 straight ahead, -Z; 0.75 is +X; 0 and 1 are +Z)
//   v = asin(d.y) / pi + 0.5               (0 straight down, 0.5 the horizon, 1 straight up)
// GLSL's two-argument atan(y, x) is atan2. Straight up or down, u is anything, never NaN.
vec2 latLongUv(vec3 d) {
    // TODO: the two formulas above.
    //       The starter returns the middle of the map: one colour everywhere.
    return vec2(0.5);
}

// The mirror-ball light probe: a photograph of a mirror sphere taken from far away along +Z
// (looking towards -Z). The ball's pixel (s, t) in 0..1 shows the normal
// n = (2s - 1, 2t - 1, sqrt(1 - ...)), and what that point reflects is the direction
// r = 2 (n . z) n - z with z = (0, 0, 1). Going back from a direction r (unit length):
// n is the unit vector half-way between r and z, n = (r + z) / |r + z|, so
//   m = 2 sqrt(r.x^2 + r.y^2 + (r.z + 1)^2),   (s, t) = (r.x / m + 0.5, r.y / m + 0.5).
// (The direction straight away from the camera, r = -Z, is the ball's whole rim: m = 0 there;
// return (0.5, 1.0), a point of the rim, rather than NaN.)
vec2 mirrorBallUv(vec3 r) {
    // TODO: normalise r, then the formula above.
    //       The starter returns the ball's centre: what lies straight behind the camera.
    return vec2(0.5);
}

// 立方体贴图 The cube map, by hand. The face is the one of the direction's largest component,
// the lecture's rule: +X when x > |y| and x > |z|, and so on. Faces in GL order:
//   0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z.
// On an edge or corner (components of equal size) choose as this project's GL (Mesa) does:
// Z before Y before X, i.e. Z when |z| >= |x| and |z| >= |y|, else Y when |y| >= |x|, else X;
// the sign: + when that component is >= 0.
int cubeFace(vec3 d) {
    // TODO: the rule above.
    //       The starter always says +Z.
    return 4;
}

// Where on `face` the direction d lands: GL's table (sc, tc, ma), then
//   s = (sc / |ma| + 1) / 2,   t = (tc / |ma| + 1) / 2.
//   face  sc    tc    ma        face  sc    tc    ma
//   +X    -z    -y    x         +Y    +x    +z    y
//   -X    +z    -y    x         -Y    +x    -z    y
//   +Z    +x    -y    z         -Z    -x    -y    z
vec2 cubeFaceUv(vec3 d, int face) {
    // TODO: the table above.
    //       The starter returns the face's centre.
    return vec2(0.5);
}

// The environment in direction d from the six faces (layer i of `faces` is face i, sampled at
// (s, t) as the cube map would be). Nothing to do here: it uses your two functions above.
vec4 cubeLookup(sampler2DArray faces, vec3 d) {
    int face = cubeFace(d);
    return texture(faces, vec3(cubeFaceUv(d, face), float(face)));
}
