// Lab 01 — 漫反射 Diffuse reflection. YOUR FILE: fill in the three TODOs.
//
// Every vector and position here is in WORLD space. Directions (n, l) are unit vectors
// ("所有向量均为单位向量"): n is the unit surface normal, l the unit vector from the shading
// point towards the light. Labs 02 and 03 #include this file, so they build on your work.
//
// Run:   ./sandbox run 01_diffuse          (--solution shows the reference)
// Check: ./sandbox check 1

// The unit vector l from the shading point p to the light at lightPosition.
// (光线反射模型: 光照方向 light direction, l — "仅表示方向", a unit vector)
vec3 toLight(vec3 p, vec3 lightPosition) {
    // TODO: l = (lightPosition - p) / ||lightPosition - p||   (normalise!)
    return vec3(0.0);
}

// r^2: the squared distance from the shading point p to the light.
// (光线衰减 Light falloff: the energy I spreads over a sphere of area 4 pi r^2)
float squaredDistance(vec3 p, vec3 lightPosition) {
    // TODO: r^2 = ||lightPosition - p||^2   (the square of the distance, not the distance)
    return 1.0;
}

// The diffuse term Ld of a light of intensity I at squared distance r2.
// (漫反射着色 Diffuse shading, with 朗伯余弦定律 Lambert's cosine law: cos(theta) = n . l)
vec3 lambertDiffuse(vec3 kd, float I, float r2, vec3 n, vec3 l) {
    // TODO: Ld = kd (I / r^2) max(0, n . l)
    //       kd is per RGB channel (a colour); max(0, .) keeps surfaces facing away black.
    return vec3(0.0);
}
