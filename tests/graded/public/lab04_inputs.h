#pragma once
// Lab 04's GLSL inputs, shared by its public and hidden graded tests: the input generator, the
// derivatives flatShading's face normal is made from (built in a plane whose unit normal is
// chosen first, or parallel: no plane), and the student's files as the lab's shaders include
// them. Nothing here computes a face normal or shades.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "04_shading_frequency/scene.h"

namespace lab04 {

namespace sf = shading_frequency;

// ---------------------------------------------------------------- generated inputs

constexpr unsigned kSeed = 404;
constexpr int kFunctionCases = 1216;  // 19 rows of the harness's 64
constexpr int kSurfaces = 64;         // materials, lights' intensities and Ia: a palette (see ShadingCase)
constexpr float kZeroChannelChance = 0.25f;
constexpr float kMaxAmbientLight = 1.5f;
constexpr float kMinExponent = 1.0f, kMaxExponent = 500.0f;
constexpr float kMinIntensity = 0.1f, kMaxIntensity = 1000.0f;
constexpr float kNearCoordinate = 5.0f, kFarCoordinate = 500.0f;  // shading points
constexpr float kFarChance = 0.25f;
constexpr float kMinLightDistance = 0.3f, kMaxLightDistance = 100.0f;  // r² up to 1e4
constexpr float kMinEyeDistance = 0.5f, kMaxEyeDistance = 50.0f;
constexpr float kGrazing = 1e-3f;                                // n · l at grazing incidence
constexpr float kHighlightSpread = 0.05f;                        // how far v strays from the mirror direction
constexpr float kMinDerivative = 1e-3f, kMaxDerivative = 10.0f;  // |dp/dx|, |dp/dy|: world units per pixel
constexpr float kMinPlaneAngle = 0.15f;                          // radians between dPdx and dPdy (and from π)
constexpr float kMaxNormalSpread = 1.4f;  // radians between a face's vertex normals and its middle
constexpr float kScaledChance = 0.25f;    // normals lengthened or shortened by a scaled model
constexpr float kMinScale = 0.2f, kMaxScale = 5.0f;
constexpr float kMinInterpolatedLength = 1e-2f;
constexpr int kZeroNormalCases = 32;  // interpolatedNormal(vec3(0.0))
constexpr int kDyadicSteps = 16;      // degenerate derivatives: components k/8, products exact
constexpr float kDyadicUnit = 0.125f;
constexpr int kMaxDyadicShift = 3;  // ... and dPdy = ±2^j dPdx, |j| <= 3
constexpr int kDegenerateCases = 64;

constexpr float kPi = 3.14159265f;

class Random {
public:
    explicit Random(unsigned seed) : engine_(seed) {}
    float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine_); }
    float logUniform(float lo, float hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
    glm::vec3 unit() {  // uniform on the unit sphere
        const float z = uniform(-1.0f, 1.0f), phi = uniform(0.0f, 2.0f * kPi), s = std::sqrt(1.0f - z * z);
        return {s * std::cos(phi), s * std::sin(phi), z};
    }
    glm::vec3 perpendicular(const glm::vec3& n) {  // a unit vector perpendicular to the unit n
        glm::vec3 t = glm::cross(n, unit());
        while (glm::length(t) < 0.1f) t = glm::cross(n, unit());
        return glm::normalize(t);
    }
    glm::vec3 atAngle(const glm::vec3& n, float cosine) {  // a unit w with n · w = cosine
        return glm::normalize(cosine * n + std::sqrt(1.0f - cosine * cosine) * perpendicular(n));
    }
    glm::vec3 colour(float zeroChance, float hi = 1.0f) {  // each channel 0 with probability zeroChance
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) c[i] = chance(zeroChance) ? 0.0f : uniform(0.0f, hi);
        return c;
    }
    glm::vec3 point() {
        const float e = chance(kFarChance) ? kFarCoordinate : kNearCoordinate;
        return {uniform(-e, e), uniform(-e, e), uniform(-e, e)};
    }
    // Components k/8, |k| <= 16: their products are exact in float, so a cross product of
    // parallel ones is exactly (0, 0, 0), with or without fused multiply-adds.
    glm::vec3 dyadic() {
        glm::vec3 v;
        for (int i = 0; i < 3; ++i) v[i] = kDyadicUnit * float(integer(-kDyadicSteps, kDyadicSteps));
        return v;
    }

private:
    std::mt19937 engine_;
};

// The student's file as the lab's shaders see it: flat.frag and phong.frag include the fragment
// shader's inputs and uniforms (vWorldPosition, uEye, ...) before it, gouraud.vert nothing.
constexpr const char* kFragmentInputs = "common/shading_inputs.glsl";
inline std::vector<std::string> asInTheLab(const char* file) {
    if (std::string(file) == sf::kGouraudShadingFile) return {file};
    return {kFragmentInputs, file};
}

// Two derivatives of the position in the plane with the unit normal n, in the order whose
// cross product points along +n: dPdx × dPdy = |dPdx||dPdy| sin(angle) n.
struct Derivatives {
    glm::vec3 dPdx, dPdy;
};
inline Derivatives inPlane(Random& random, const glm::vec3& n) {
    const glm::vec3 t = random.perpendicular(n);
    const float angle = random.uniform(kMinPlaneAngle, kPi - kMinPlaneAngle);
    const glm::vec3 u = std::cos(angle) * t + std::sin(angle) * glm::cross(n, t);
    return {t * random.logUniform(kMinDerivative, kMaxDerivative),
            u * random.logUniform(kMinDerivative, kMaxDerivative)};
}
// Parallel (or zero) derivatives, exactly: no plane, dPdx × dPdy = (0, 0, 0).
inline Derivatives parallel(Random& random, int i) {
    const glm::vec3 a = random.dyadic();
    const float s = std::ldexp(random.chance(0.5f) ? 1.0f : -1.0f, random.integer(-kMaxDyadicShift, kMaxDyadicShift));
    switch (i % 4) {
        case 0:
            return {glm::vec3(0.0f), glm::vec3(0.0f)};
        case 1:
            return {a, glm::vec3(0.0f)};
        case 2:
            return {glm::vec3(0.0f), a};
        default:
            return {a, s * a};
    }
}

}  // namespace lab04
