#pragma once
// Lab 01's inputs, shared by its public and hidden graded tests: the input generator and
// lambertDiffuse's cases (how they reach the GPU, how a message describes them). Nothing here
// computes the diffuse term.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "graded_random.h"
#include "harness.h"

namespace lab01 {

using glm::vec3;
using glm::vec4;
using grading::GpuCase;
using grading::str;

const std::vector<std::string> kIncludes = {"common/shading_inputs.glsl", "01_diffuse/diffuse.glsl"};
constexpr std::uint32_t kSeed = 20150115;

constexpr float kZeroChannelChance = 0.2f;  // kd per channel
constexpr float kMinI = 0.1f, kMaxI = 100.0f;
constexpr float kMinGrazing = 1e-3f, kMaxGrazing = 1e-2f;
constexpr float kNearPoints = 5.0f;  // shading points and lights within this of the origin, around the scene

// Every test draws from kSeed afresh, with floats that are the same with every C++ library.
class Inputs : public graded::Random {
public:
    Inputs() : Random(kSeed, Floats::Bits) {}
    // A unit vector at cosine `c` from the unit vector n.
    vec3 atCosine(const vec3& n, float c) {
        vec3 t;
        do {
            t = unit();
            t -= n * glm::dot(t, n);
        } while (glm::length(t) < 0.1f);
        t = glm::normalize(t);
        return glm::normalize(c * n + std::sqrt(std::max(0.0f, 1.0f - c * c)) * t);
    }
};

// lambertDiffuse: in0 = (kd, I), in1 = (n, r2), in2 = (l, 0).
constexpr const char* kLambertBody = "result = vec4(lambertDiffuse(in0.xyz, in0.w, in1.w, in1.xyz, in2.xyz), 0.0);";
struct Lambert {
    vec3 kd;
    float I, r2;
    vec3 n, l;
};
inline GpuCase lambertCase(const Lambert& x) { return {{vec4(x.kd, x.I), vec4(x.n, x.r2), vec4(x.l, 0.0f)}}; }
inline Lambert lambertOf(const GpuCase& c) {
    return {vec3(c.in[0]), c.in[0].w, c.in[1].w, vec3(c.in[1]), vec3(c.in[2])};
}
inline std::string describeLambert(const GpuCase& c) {
    const Lambert x = lambertOf(c);
    return "kd = " + str(x.kd) + ", I = " + str(x.I) + ", r2 = " + str(x.r2) + ", n = " + str(x.n) +
           ", l = " + str(x.l) + " (n·l = " + str(glm::dot(x.n, x.l)) + ")";
}

}  // namespace lab01
