#pragma once
// Lab 03's inputs, shared by its public and hidden graded tests: the input generator,
// blinnPhong's cases (how they reach the GPU) and what a public test saw (for its hidden
// diagnosis, grading/diagnosis.h). Nothing here computes the ambient, diffuse or specular term.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"

namespace lab03 {

using grading::GpuCase;

const std::vector<std::string> kIncludes = {"03_ambient/ambient.glsl"};

// ---- generated inputs ----

constexpr unsigned kSeed = 303;
constexpr int kFunctionCases = 1216;                                   // 19 rows of the harness's 64
constexpr float kZeroChannelChance = 0.25f;                            // kd, ks per channel (ka, Ia: half of it)
constexpr float kMaxAmbientLight = 1.5f;                               // Ia per channel
constexpr float kNearCoordinate = 5.0f;                                // shading points around the sphere scene ...
constexpr float kFarCoordinate = 500.0f;                               // ... and far from the origin
constexpr float kMinLightDistance = 0.3f, kMaxLightDistance = 100.0f;  // r^2 up to 1e4
constexpr float kMinEyeDistance = 0.5f, kMaxEyeDistance = 50.0f;
constexpr float kMinIntensity = 0.1f, kMaxIntensity = 1000.0f;
constexpr float kMinExponent = 1.0f, kMaxExponent = 500.0f;
constexpr float kFacingAway = 0.05f;   // the least |n . l| of "the light is behind the surface"
constexpr float kFarChance = 0.25f;    // shading points far from the origin
constexpr float kLeastColour = 0.05f;  // added to colours that must not be 0 (La must show)

// Lab 03's inputs: graded::Random, and unit vectors at a given cosine from a normal.
class AmbientRandom : public graded::Random {
public:
    using graded::Random::Random;
    // A unit vector w with n . w = cosine (n a unit vector).
    glm::vec3 atAngle(const glm::vec3& n, float cosine) {
        return glm::normalize(cosine * n + std::sqrt(1.0f - cosine * cosine) * perpendicular(n));
    }
};

// ---- blinnPhong on the GPU ----
// blinnPhong has 26 scalar inputs, a case holds 16: the colours (ka, kd, ks, Ia) come from a
// palette written into the test shader as constant arrays, and each case names its entry.
struct Colours {
    glm::vec3 ka, kd, ks, Ia;
};
using Palette = std::vector<Colours>;

// in0 = (p, m.p), in1 = (n, I), in2 = (light position, -), in3 = (eye, palette entry)
inline GpuCase encode(int colours, const glm::vec3& lightPosition, float intensity, float exponent,
                      const glm::vec3& p, const glm::vec3& n, const glm::vec3& eye) {
    GpuCase c;
    c.in = {glm::vec4(p, exponent), glm::vec4(n, intensity), glm::vec4(lightPosition, 0.0f),
            glm::vec4(eye, float(colours))};
    return c;
}
inline int paletteEntry(const GpuCase& c) { return int(c.in[3].w); }

inline std::string glslArray(const char* name, const Palette& palette, glm::vec3 Colours::*member) {
    std::ostringstream s;
    s << "const vec3 " << name << "[" << palette.size() << "] = vec3[" << palette.size() << "](";
    char number[32];
    for (size_t i = 0; i < palette.size(); ++i) {
        const glm::vec3& v = palette[i].*member;
        s << (i ? ", " : "") << "vec3(";
        for (int c = 0; c < 3; ++c) {
            std::snprintf(number, sizeof number, "%.9g", double(v[c]));
            s << (c ? ", " : "") << number;
        }
        s << ")";
    }
    s << ");\n    ";
    return s.str();
}

// blinnPhong is built on ambient(), so a wrong ambient() shows in its tests too.
const std::string kUsesAmbient = " (blinnPhong calls your ambient(): if Lab03.AmbientIsKaIa fails, fix that first.)";

inline std::vector<glm::vec4> evaluateBlinnPhong(const Palette& palette, const std::vector<GpuCase>& cases) {
    const std::string body = glslArray("kKa", palette, &Colours::ka) + glslArray("kKd", palette, &Colours::kd) +
                             glslArray("kKs", palette, &Colours::ks) + glslArray("kIa", palette, &Colours::Ia) +
                             "int k = int(in3.w);\n"
                             "    Material m = Material(kKa[k], kKd[k], kKs[k], in0.w);\n"
                             "    PointLight light = PointLight(in2.xyz, in1.w);\n"
                             "    result = vec4(blinnPhong(m, light, kIa[k], in0.xyz, in1.xyz, in3.xyz), 0.0);";
    return graded::runStudent(kIncludes, body, cases);
}

// What a public test of blinnPhong saw: the palette, the cases and the student's results, for
// its hidden diagnosis.
struct BlinnPhongSeen {
    Palette palette;
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
};

}  // namespace lab03
