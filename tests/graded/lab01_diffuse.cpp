// Lab 01 — 漫反射 Diffuse reflection: the hidden graded tests of shaders/01_diffuse/diffuse.glsl.
//   toLight, squaredDistance, lambertDiffuse against the C++ oracle (blinn_phong_oracle.h).
//   The lecture's claims as properties and every view against the reference render are
//   public: public/lab01_diffuse.cpp.
#include <cmath>
#include <string>
#include <vector>

#include "blinn_phong_oracle.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab01_inputs.h"
#include "public/views_agree.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab01_diffuse {

namespace {

using namespace grading;
using namespace graded;
using namespace lab01;

constexpr int kFunctionCases = 1280;  // 20 rows of the harness's 64 cases

// ---------------------------------------------------------------- inputs

// toLight and squaredDistance: in0 = p, in1 = the light's position.
constexpr const char* kToLightBody = "result = vec4(toLight(in0.xyz, in1.xyz), 0.0);";
constexpr const char* kSquaredDistanceBody = "result = vec4(squaredDistance(in0.xyz, in1.xyz), 0.0, 0.0, 0.0);";
constexpr float kMinLightDistance = 1e-2f, kMaxLightDistance = 1e3f;
constexpr float kFarPoints = 500.0f;  // shading points far from the origin (kNearPoints: around the scene)

std::vector<GpuCase> pointAndLightCases() {
    Inputs in;
    std::vector<GpuCase> cases(kFunctionCases);
    for (GpuCase& c : cases) {
        const vec3 p = in.point(in.chance(0.25f) ? kFarPoints : kNearPoints);
        const vec3 light = p + in.unit() * in.logUniform(kMinLightDistance, kMaxLightDistance);
        c.in = {vec4(p, 0.0f), vec4(light, 0.0f)};
    }
    return cases;
}
float distanceToLight(const GpuCase& c) { return glm::length(vec3(c.in[1]) - vec3(c.in[0])); }
std::string describePointAndLight(const GpuCase& c) {
    return "p = " + str(vec3(c.in[0])) + ", lightPosition = " + str(vec3(c.in[1]));
}

vec4 lambertOracle(const GpuCase& c) {
    const Lambert x = lambertOf(c);
    return vec4(oracle::lambertDiffuse(x.kd, x.I, x.r2, x.n, x.l), 0.0f);
}

// ---------------------------------------------------------------- function tests

constexpr float kUnitLengthTolerance = 1e-3f;
constexpr float kReversedCosine = -0.999f;  // yours . the true l: pointing the other way

std::string toLightHint(const std::vector<GpuCase>& cases, const std::vector<vec4>& got) {
    for (size_t i = 0; i < cases.size(); ++i) {
        const float len = glm::length(vec3(got[i]));
        if (std::abs(len - 1.0f) > kUnitLengthTolerance)
            return "l is not a unit vector: |l| = " + str(len) + " for " + describePointAndLight(cases[i]) +
                   " (所有向量均为单位向量: all vectors are unit vectors). Normalise lightPosition - p: "
                   "unnormalised, n·l is r cos θ instead of cos θ.";
    }
    int reversed = 0;
    for (size_t i = 0; i < cases.size(); ++i)
        if (glm::dot(vec3(got[i]), oracle::toLight(vec3(cases[i].in[0]), vec3(cases[i].in[1]))) < kReversedCosine)
            ++reversed;
    if (reversed > int(cases.size()) / 2)
        return "l points from the light to the surface (p - lightPosition). l is the light direction (光照方向) "
               "from the shading point p towards the light: lightPosition - p; reversed, it lights the far "
               "side of the sphere.";
    return "l = (lightPosition - p) / ||lightPosition - p||, the unit vector from p towards the light.";
}

GRADED_TEST(Lab01, ToLightIsUnitAndTowardsTheLight, 10) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    const auto cases = pointAndLightCases();
    const auto got = runStudent(kIncludes, kToLightBody, cases);
    const auto l = [](const GpuCase& c) { return oracle::toLight(vec3(c.in[0]), vec3(c.in[1])); };
    // Your l along the true one: 1 for a unit l towards the light, r unnormalised, -1 reversed.
    const FunctionCheck check = withPlot(
        {"toLight", [l](const GpuCase& c) { return vec4(l(c), 0.0f); }, describePointAndLight, toLightHint(cases, got)},
        {"r = ‖lightPosition − p‖", "yours · l", "l: the unit vector towards the light; 1 when right",
         sameInEveryChannel(distanceToLight),
         [l](const GpuCase& c, const vec4& result, int) { return glm::dot(vec3(result), l(c)); }, {kWholeResult},
         AxisScale::Log});
    expectOk(matchesOracle(check, cases, got));
}

constexpr float kDistanceMatch = 1e-3f;  // relative: "yours is r" when within this of sqrt(r^2)

GRADED_TEST(Lab01, SquaredDistance, 8) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    const auto cases = pointAndLightCases();
    const auto got = runStudent(kIncludes, kSquaredDistanceBody, cases);
    auto oracleOf = [](const GpuCase& c) {
        return vec4(oracle::squaredDistance(vec3(c.in[0]), vec3(c.in[1])), 0.0f, 0.0f, 0.0f);
    };
    int distances = 0;
    for (size_t i = 0; i < cases.size(); ++i)
        if (closeEnough(std::sqrt(oracleOf(cases[i]).x), got[i].x, kDistanceMatch)) ++distances;
    const std::string hint =
        distances > kFunctionCases / 2
            ? "squaredDistance returns r instead of r²: the distance, not its square. 光线衰减 Light falloff: "
              "the energy I spreads over a sphere of area 4πr², so I / r² arrives; return dot(d, d), d = lightPosition "
              "- p."
            : "r² = ||lightPosition - p||² = dot(d, d) with d = lightPosition - p.";
    const PlotAxes parabola{"r = ‖lightPosition − p‖", "r²", "a line of slope 2 on these log scales when right",
                            sameInEveryChannel(distanceToLight), resultChannel, {0}, AxisScale::Log, AxisScale::Log};
    expectOk(matchesOracle(withPlot({"squaredDistance", oracleOf, describePointAndLight, hint}, parabola), cases, got));
}

constexpr float kMinR2 = 1e-2f, kMaxR2 = 1e4f;

GRADED_TEST(Lab01, LambertMatchesFormula, 15) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    Inputs in;
    std::vector<GpuCase> cases;
    for (int i = 0; i < kFunctionCases; ++i) {
        const vec3 n = in.unit();
        vec3 l;
        switch (i % 8) {
            case 4:
                l = in.atCosine(n, (in.chance(0.5f) ? 1.0f : -1.0f) * in.logUniform(kMinGrazing, kMaxGrazing));
                break;
            case 5: l = n; break;
            case 6: l = -n; break;
            case 7: l = in.atCosine(n, -in.uniform(0.0f, 1.0f)); break;
            default: l = in.unit();
        }
        cases.push_back(lambertCase(
            {in.colour(kZeroChannelChance), in.logUniform(kMinI, kMaxI), in.logUniform(kMinR2, kMaxR2), n, l}));
    }
    // Ld over kd I / r² in each channel: the cosine law max(0, n·l) itself.
    const FunctionCheck check = withPlot(
        {"lambertDiffuse", lambertOracle, describeLambert,
         "漫反射着色 Diffuse shading: Ld = kd (I / r²) max(0, n·l), with kd per RGB channel."},
        {"n·l", "Ld / (kd I / r²)", "each channel; max(0, n·l) when right", sameInEveryChannel([](const GpuCase& c) {
             const Lambert x = lambertOf(c);
             return glm::dot(x.n, x.l);
         }),
         channelOver([](const GpuCase& c) {
             const Lambert x = lambertOf(c);
             return x.kd * (x.I / x.r2);
         }),
         kRgbChannels});
    expectOk(matchesOracle(check, cases, runStudent(kIncludes, kLambertBody, cases)));
}

}  // namespace

}  // namespace hidden_lab01_diffuse
