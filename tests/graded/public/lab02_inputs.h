#pragma once
// Lab 02's inputs, shared by its public and hidden graded tests: the input generator, the
// cases of blinnPhongSpecular (how they reach the GPU, how a message describes them), what a
// public test saw (for its hidden diagnosis, grading/diagnosis.h), and the lecture's words for
// the typical mistakes. Nothing here computes the half vector or the specular term: a case
// that needs its half vector h is built from h (v and l mirrored about it, the lecture's mirror
// direction), and carries it.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"

namespace lab02 {

using grading::GpuCase;
using grading::str;

const std::vector<std::string> kIncludes = {"02_specular/specular.glsl"};

constexpr float kPi = 3.14159265f;
inline float radians(float degrees) { return degrees * kPi / 180.0f; }
inline float degrees(float radians) { return radians * 180.0f / kPi; }

// ---- generated inputs ----

constexpr unsigned kSeed = 202;
constexpr int kFunctionCases = 1216;         // 19 rows of the harness's 64
constexpr float kZeroChannelChance = 0.25f;  // ks per channel
constexpr float kMinBisector = 0.05f;        // |v + l| of the inputs: never v = -l
constexpr float kMinR2 = 0.5f, kMaxR2 = 1e4f;
constexpr float kMinIntensity = 0.5f, kMaxIntensity = 50.0f;
constexpr float kMinExponent = 1.0f, kMaxExponent = 500.0f;

// Lab 02's inputs: unit vectors drawn from a height and an angle, and the ranges above.
class SpecularRandom : public graded::Random {
public:
    explicit SpecularRandom(unsigned seed) : Random(seed, Floats::Library, Units::Angles) {}
    // A unit vector at `angle` (radians) from the unit vector `axis`, in a random direction.
    glm::vec3 around(const glm::vec3& axis, float angle) {
        return glm::normalize(std::cos(angle) * axis + std::sin(angle) * perpendicular(axis));
    }
    // ks per RGB channel in [0, 1], each channel 0 with probability kZeroChannelChance.
    glm::vec3 ks() { return colour(kZeroChannelChance); }
    float exponent() { return logUniform(kMinExponent, kMaxExponent); }
    float r2() { return logUniform(kMinR2, kMaxR2); }
    float intensity() { return uniform(kMinIntensity, kMaxIntensity); }
    // A light direction for the view direction v, never opposite to it.
    glm::vec3 lightFor(const glm::vec3& v) {
        glm::vec3 l = unit();
        while (glm::length(v + l) < kMinBisector) l = unit();
        return l;
    }
};

// The angle between n and h at which max(0, n . h)^p falls to half its peak.
inline float halfWidth(float p) { return std::acos(std::pow(0.5f, 1.0f / p)); }

// v and its mirror image l about the unit vector h (l = reflect(-v, h), the mirror direction):
// h is then the bisector of v and l, their half vector, for h . v > 0.
struct ViewAndLight {
    glm::vec3 v, l;
};
inline ViewAndLight mirroredAbout(const glm::vec3& h, const glm::vec3& v) { return {v, 2.0f * glm::dot(h, v) * h - v}; }

// ---- blinnPhongSpecular on the GPU ----

struct SpecularInput {
    glm::vec3 ks;
    float I, r2;
    glm::vec3 n, v, l;
    float p;
    glm::vec3 h{0.0f};  // the half vector of v and l the case was built around (for messages)
};
// in0 = (ks, I), in1 = (n, r2), in2 = (v, p), in3 = (l, -)
inline GpuCase encode(const SpecularInput& s) {
    GpuCase c;
    c.in = {glm::vec4(s.ks, s.I), glm::vec4(s.n, s.r2), glm::vec4(s.v, s.p), glm::vec4(s.l, 0.0f)};
    return c;
}
inline std::vector<GpuCase> encodeAll(const std::vector<SpecularInput>& inputs) {
    std::vector<GpuCase> cases;
    for (const SpecularInput& s : inputs) cases.push_back(encode(s));
    return cases;
}
inline std::vector<glm::vec4> evaluateSpecular(const std::vector<SpecularInput>& inputs) {
    return graded::runStudent(
        kIncludes, "result = vec4(blinnPhongSpecular(in0.xyz, in0.w, in1.w, in1.xyz, in2.xyz, in3.xyz, in2.w), 0.0);",
        encodeAll(inputs));
}

// Phong's R . v (R = reflect(-l, n), shaders/02_specular/phong.glsl), next to n . h in messages.
inline float rDotV(const SpecularInput& s) { return glm::dot(glm::reflect(-s.l, s.n), s.v); }
inline std::string describe(const SpecularInput& s) {
    return "ks = " + str(s.ks) + ", I = " + str(s.I) + ", r² = " + str(s.r2) + ", n = " + str(s.n) + ", v = " +
           str(s.v) + ", l = " + str(s.l) + ", p = " + str(s.p) + " (so n·h = " + str(glm::dot(s.n, s.h)) +
           ", R·v = " + str(rDotV(s)) + ", n·l = " + str(glm::dot(s.n, s.l)) + ")";
}
inline float largest(const glm::vec3& c) { return std::max({c.x, c.y, c.z}); }
inline glm::vec3 perChannelPow(const glm::vec3& base, float p) {
    return {std::pow(base.x, p), std::pow(base.y, p), std::pow(base.z, p)};
}

// The first index in [from, to) at which `wrong` holds, and at how many it does.
struct Found {
    int first = -1, count = 0;
};
inline Found findWrong(int from, int to, const std::function<bool(size_t)>& wrong) {
    Found f;
    for (int i = from; i < to; ++i)
        if (wrong(size_t(i)) && f.count++ == 0) f.first = i;
    return f;
}

// ks at least kLeastKs per channel and the light near, so that a highlight clearly shows; n
// random, v, l and p for the caller to choose.
constexpr float kLeastKs = 0.1f, kMaxNearR2 = 20.0f;
inline SpecularInput clearlyLit(SpecularRandom& random) {
    SpecularInput s;
    s.ks = random.ks() + glm::vec3(kLeastKs);
    s.I = random.intensity();
    s.r2 = random.uniform(1.0f, kMaxNearR2);
    s.n = random.unit();
    return s;
}

// What a public test saw: blinnPhongSpecular's inputs and the student's results, for its
// hidden diagnosis.
struct SpecularSeen {
    std::vector<SpecularInput> inputs;
    std::vector<glm::vec4> got;
};

// ---- the typical mistakes, in the lecture's words ----

inline const std::string kPhongMistake =
    "max(0, R·v)^p with the reflection vector R = reflect(−l, n): that is the Phong model (Phong 模型), not "
    "Blinn-Phong. Blinn-Phong 是改进的模型: 观察角度与镜面反射角度接近 ⇔ 半程向量与法向量接近 — compare the half vector "
    "h = (v + l)/‖v + l‖ with the normal, max(0, n·h)^p.";
inline const std::string kNDotLMistake =
    "Ls multiplied by max(0, n·l): Blinn-Phong 没有考虑光线与平面的角度 — the lecture crosses that factor out "
    "(an empirical simplification); Ls = ks (I/r²) max(0, n·h)^p only.";
inline const std::string kLightBelowMistake =
    "no highlight where the light is below the surface (n·l < 0) although n·h > 0: Blinn-Phong 没有考虑光线与平面"
    "的角度 — Ls does not look at n·l at all.";
inline const std::string kExponentMistake =
    "the exponent p applied to ks or I/r² too (e.g. pow(ks * (I / r2) * max(0, n·h), p)): 余弦指数 p applies to "
    "max(0, n·h) only, Ls = ks (I/r²) max(0, n·h)^p.";
inline const std::string kFalloffRMistake = "I/r instead of I/r²: r2 is already the squared distance r².";

}  // namespace lab02
