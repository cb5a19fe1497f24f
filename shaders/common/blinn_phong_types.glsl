// The Blinn-Phong reflection model's inputs, shared by labs 03 and later (not a student file).
// Its C++ mirror is common/scene/lighting.h. Positions are in WORLD space.

// The surface parameters (表面参数) of the lecture, per RGB channel.
struct Material {
    vec3 ka;  // ambient coefficient  (环境光系数)
    vec3 kd;  // diffuse coefficient  (漫反射系数)
    vec3 ks;  // specular coefficient (镜面反射光系数)
    float p;  // shininess exponent, 100-200 in Blinn-Phong (余弦指数)
};

// A point light of intensity I: at distance r it delivers I / r^2 (光线衰减 Light falloff).
struct PointLight {
    vec3 position;    // world space
    float intensity;  // I
};
