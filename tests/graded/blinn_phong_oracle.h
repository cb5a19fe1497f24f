#pragma once
// The lecture's formulas in C++ (GLM): the independent oracle the students' GLSL functions
// are graded against. Every vector is in world space; n, l, v are unit vectors.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace oracle {

// Lab 01 (漫反射 Diffuse reflection)
inline glm::vec3 toLight(const glm::vec3& p, const glm::vec3& lightPosition) {
    return glm::normalize(lightPosition - p);
}
inline float squaredDistance(const glm::vec3& p, const glm::vec3& lightPosition) {
    const glm::vec3 d = lightPosition - p;
    return glm::dot(d, d);
}
// Ld = kd (I / r^2) max(0, n . l)
inline glm::vec3 lambertDiffuse(const glm::vec3& kd, float I, float r2, const glm::vec3& n, const glm::vec3& l) {
    return kd * (I / r2) * std::max(0.0f, glm::dot(n, l));
}

// Lab 02 (高光 Specular highlights)
// h = (v + l) / |v + l|; v itself where v + l vanishes (the solution's documented choice).
constexpr float kHalfVectorEpsilon = 1e-6f;
inline glm::vec3 halfVector(const glm::vec3& v, const glm::vec3& l) {
    const glm::vec3 sum = v + l;
    const float length = glm::length(sum);
    return length < kHalfVectorEpsilon ? v : sum / length;
}
// Ls = ks (I / r^2) max(0, n . h)^p
inline glm::vec3 blinnPhongSpecular(const glm::vec3& ks, float I, float r2, const glm::vec3& n, const glm::vec3& v,
                                    const glm::vec3& l, float p) {
    return ks * (I / r2) * std::pow(std::max(0.0f, glm::dot(n, halfVector(v, l))), p);
}
// The Phong model's highlight, with the reflection vector R (a mistake in a Blinn-Phong lab).
inline glm::vec3 phongSpecular(const glm::vec3& ks, float I, float r2, const glm::vec3& n, const glm::vec3& v,
                               const glm::vec3& l, float p) {
    const glm::vec3 r = glm::reflect(-l, n);
    return ks * (I / r2) * std::pow(std::max(0.0f, glm::dot(v, r)), p);
}

// Lab 03 (环境光 Ambient lighting; L = La + Ld + Ls)
inline glm::vec3 ambient(const glm::vec3& ka, const glm::vec3& Ia) { return ka * Ia; }

struct Material {
    glm::vec3 ka, kd, ks;
    float p;
};
struct PointLight {
    glm::vec3 position;  // world space
    float intensity;
};
inline glm::vec3 blinnPhong(const Material& m, const PointLight& light, const glm::vec3& Ia, const glm::vec3& p,
                            const glm::vec3& n, const glm::vec3& eye) {
    const glm::vec3 l = toLight(p, light.position);
    const glm::vec3 v = toLight(p, eye);
    const float r2 = squaredDistance(p, light.position);
    return ambient(m.ka, Ia) + lambertDiffuse(m.kd, light.intensity, r2, n, l) +
           blinnPhongSpecular(m.ks, light.intensity, r2, n, v, l, m.p);
}

// Lab 04 (着色频率 Shading frequencies)
// 平面着色 Flat shading: the unit normal of the plane spanned by a then b, normalize(a × b);
// (0, 0, 0) when a × b = 0 (a and b parallel: no plane, no normal).
inline glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 c = glm::cross(a, b);
    return c == glm::vec3(0.0f) ? c : glm::normalize(c);
}
// 需要对插值后的法向量进行归一化: n / |n|, and (0, 0, 0) for n = 0.
inline glm::vec3 renormalised(const glm::vec3& n) { return n == glm::vec3(0.0f) ? n : glm::normalize(n); }
// 重心坐标 Barycentric interpolation: x_i phi_i + x_j phi_j + x_k phi_k (phi_i + phi_j + phi_k = 1).
inline glm::vec3 barycentric(const glm::vec3& xi, const glm::vec3& xj, const glm::vec3& xk, const glm::vec3& phi) {
    return xi * phi.x + xj * phi.y + xk * phi.z;
}

}  // namespace oracle
