// MISTAKE (abs_instead_of_max): lambertDiffuse uses abs(n . l) instead of max(0, n . l), lighting the back like the front
// Lab 01 — 漫反射 Diffuse reflection: the reference solution of shaders/01_diffuse/diffuse.glsl.
// Every vector and position is in WORLD space; n and l are unit vectors.

// l: the unit vector from the shading point p to the light.
vec3 toLight(vec3 p, vec3 lightPosition) {
    return normalize(lightPosition - p);
}

// r^2: the squared distance from p to the light (光线衰减 Light falloff).
float squaredDistance(vec3 p, vec3 lightPosition) {
    vec3 d = lightPosition - p;
    return dot(d, d);
}

// Ld = kd (I / r^2) max(0, n . l)   (漫反射着色, 朗伯余弦定律)
vec3 lambertDiffuse(vec3 kd, float I, float r2, vec3 n, vec3 l) {
    return kd * (I / r2) * abs(dot(n, l));
}
