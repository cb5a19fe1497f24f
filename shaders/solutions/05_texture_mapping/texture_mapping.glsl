// Lab 05 — 纹理映射 Texture mapping: the reference solution of
// shaders/05_texture_mapping/texture_mapping.glsl.

vec3 textureKd(sampler2D albedo, vec2 uv) {
    return texture(albedo, uv).rgb;
}

vec4 bilinear(sampler2D image, vec2 uv) {
    vec2 size = vec2(textureSize(image, 0));
    vec2 st = uv * size - 0.5;  // measured from the texel centres
    vec2 i0 = floor(st);
    vec2 f = st - i0;
    ivec2 t0 = ivec2(mod(i0, size));
    ivec2 t1 = ivec2(mod(i0 + 1.0, size));
    vec4 t00 = texelFetch(image, ivec2(t0.x, t0.y), 0), t10 = texelFetch(image, ivec2(t1.x, t0.y), 0);
    vec4 t01 = texelFetch(image, ivec2(t0.x, t1.y), 0), t11 = texelFetch(image, ivec2(t1.x, t1.y), 0);
    return mix(mix(t00, t10, f.x), mix(t01, t11, f.x), f.y);
}

vec3 perspectiveVarying(vec2 uv, float w) {
    return vec3(uv / w, 1.0 / w);
}

vec2 perspectiveCorrect(vec3 interpolated) {
    return interpolated.xy / interpolated.z;
}
