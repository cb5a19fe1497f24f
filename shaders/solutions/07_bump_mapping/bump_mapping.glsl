// Lab 07 — the reference solution of bump_mapping.glsl.

vec2 heightDifferences(sampler2D heightMap, vec2 uv, float kh, float kn) {
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float h = texture(heightMap, uv).r;
    float hu = texture(heightMap, uv + vec2(texel.x, 0.0)).r;
    float hv = texture(heightMap, uv + vec2(0.0, texel.y)).r;
    return kh * kn * vec2(hu - h, hv - h);
}

vec3 tangentSpaceNormal(vec2 d) {
    return normalize(vec3(-d, 1.0));
}

mat3 tangentFrame(vec3 normal, vec4 tangent) {
    vec3 n = normalize(normal);
    vec3 t = normalize(tangent.xyz - dot(tangent.xyz, n) * n);
    vec3 b = tangent.w * cross(n, t);
    return mat3(t, b, n);
}

vec3 bumpNormal(sampler2D heightMap, vec2 uv, float kh, float kn, vec3 normal, vec4 tangent) {
    return normalize(tangentFrame(normal, tangent) * tangentSpaceNormal(heightDifferences(heightMap, uv, kh, kn)));
}

vec3 decodeNormal(vec3 colour) {
    return normalize(2.0 * colour - 1.0);
}

vec3 displacedPosition(vec3 position, vec3 normal, float height, float kn) {
    return position + kn * height * normalize(normal);
}
