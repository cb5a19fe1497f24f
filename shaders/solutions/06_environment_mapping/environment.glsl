// Lab 06 — 环境光贴图 Environment mapping: the reference solution of
// shaders/06_environment_mapping/environment.glsl. Every direction in WORLD space.

const float kPi = 3.14159265358979;

vec3 reflectDirection(vec3 n, vec3 v) {
    return 2.0 * dot(n, v) * n - v;
}

vec2 latLongUv(vec3 d) {
    vec3 u = normalize(d);
    return vec2(atan(u.x, -u.z) / (2.0 * kPi) + 0.5, asin(clamp(u.y, -1.0, 1.0)) / kPi + 0.5);
}

vec2 mirrorBallUv(vec3 r) {
    vec3 u = normalize(r);
    float m = 2.0 * sqrt(u.x * u.x + u.y * u.y + (u.z + 1.0) * (u.z + 1.0));
    if (m == 0.0) return vec2(0.5, 1.0);
    return vec2(u.x / m + 0.5, u.y / m + 0.5);
}

int cubeFace(vec3 d) {
    vec3 a = abs(d);
    if (a.z >= a.x && a.z >= a.y) return d.z >= 0.0 ? 4 : 5;
    if (a.y >= a.x) return d.y >= 0.0 ? 2 : 3;
    return d.x >= 0.0 ? 0 : 1;
}

vec2 cubeFaceUv(vec3 d, int face) {
    vec3 sc_tc_ma;
    if (face == 0) sc_tc_ma = vec3(-d.z, -d.y, d.x);
    else if (face == 1) sc_tc_ma = vec3(d.z, -d.y, d.x);
    else if (face == 2) sc_tc_ma = vec3(d.x, d.z, d.y);
    else if (face == 3) sc_tc_ma = vec3(d.x, -d.z, d.y);
    else if (face == 4) sc_tc_ma = vec3(d.x, -d.y, d.z);
    else sc_tc_ma = vec3(-d.x, -d.y, d.z);
    float ma = abs(sc_tc_ma.z);
    return (sc_tc_ma.xy / ma + 1.0) / 2.0;
}

vec4 cubeLookup(sampler2DArray faces, vec3 d) {
    int face = cubeFace(d);
    return texture(faces, vec3(cubeFaceUv(d, face), float(face)));
}
