// Lab 08 — 阴影贴图 Shadow mapping, the GLSL part's hidden graded tests (28 of its 70 points):
// every function of shadow_mapping.glsl against its C++ oracle (lab08_glsl_oracle.h) on 1000
// and more inputs, the map-reading ones on maps of random texels and of blocks at many depths.
// This file also names the likely mistake behind a failure of the public tests
// (public/lab08_shadow_mapping.cpp, 42 points; diagnosis.h): a function test's by its own
// results, a view test's by the functions' results on this file's cases.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "08_shadow_mapping/scene.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "lab08_glsl_oracle.h"
#include "likely_mistake.h"
#include "public/lab08_inputs.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab08_shadow_glsl {

namespace {

using namespace grading;
using namespace lab08;
using graded::expectOk;
using graded::Suspect;
namespace oracle = lab08_oracle;

const std::string kFile = sm::kShadowFile;
constexpr int kCases = 1024;

// ---------------------------------------------------------------- the hidden cases

// A function's cases, the map they read (if any), and the student's results on them.
struct Run {
    DepthMap map;
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
};

// Whether a case can be graded exactly: no tap of the grids of `radii` around coords.xy near a
// texel's edge, and no tap's depth within a tie of coords.z - bias.
bool unambiguous(const DepthMap& map, const glm::vec3& coords, float bias, const std::vector<float>& radii) {
    for (const float radius : radii)
        for (const glm::vec2& tap : kernelGrid(map, glm::vec2(coords), radius))
            if (nearTexelEdge(map, tap) || std::abs(coords.z - bias - map.depthAt(tap)) < kDepthTieMargin) return false;
    return true;
}

// Map cases: `make` proposes one, kept when unambiguous at the radii `radii` gives it.
using MakeCase = std::function<GpuCase(graded::Random&)>;
using CaseRadii = std::function<std::vector<float>(const DepthMap&, const GpuCase&)>;
std::vector<GpuCase> mapCases(const DepthMap& map, graded::Random& random, const MakeCase& make, const CaseRadii& radii) {
    std::vector<GpuCase> cases;
    while (int(cases.size()) < kCases) {
        const GpuCase c = make(random);
        if (unambiguous(map, coordsOf(c), biasOf(c), radii(map, c))) cases.push_back(c);
    }
    return cases;
}
std::vector<float> oneTap(const DepthMap&, const GpuCase&) { return {0.0f}; }
std::vector<float> ownRadius(const DepthMap&, const GpuCase& c) { return {radiusOf(c)}; }

// Random maps: texels of any depth (shadowTest, pcf), or blocks of blockers on a floor.
constexpr int kRandomMapSize = 64;
constexpr int kBlockMapSize = 128, kBlock = 8, kBlockFloorLevel = 250, kLowestBlocker = 40, kHighestBlocker = 230;
constexpr float kBlockerChance = 0.5f;
// Every tap inside the map (its GL_REPEAT is not the lab's border): coords.xy this far from its sides.
constexpr float kRandomMapMargin = 0.15f, kBlockMapMargin = 0.3f;
constexpr float kMaxPcfRadius = 6.5f, kZeroRadiusChance = 0.1f;
constexpr float kMaxSearch = 24.0f, kMaxLightSizeTexels = 40.0f;  // texels, as the lab's views pass
constexpr float kMaxBias = 0.02f, kMaxZ = 1.25f;  // z beyond the far plane too

glm::vec2 inside(graded::Random& random, float margin) {
    return {random.uniform(margin, 1.0f - margin), random.uniform(margin, 1.0f - margin)};
}

// Evaluates the student's `body` on a run's cases (each run once per process: the view tests'
// diagnoses ask for the same results).
Run evaluate(Run run, const std::string& body) {
    const std::vector<GpuTexture> textures = run.map.width ? std::vector<GpuTexture>{run.map.texture()} : std::vector<GpuTexture>{};
    run.got = graded::runStudent({kFile}, body, run.cases, textures);
    return run;
}
using MakeMap = std::function<DepthMap(graded::Random&)>;
Run mapRun(std::uint32_t seed, const MakeMap& makeMap, const MakeCase& make, const CaseRadii& radii, const std::string& body) {
    graded::Random random(seed, graded::Random::Floats::Bits);
    Run r{makeMap(random), {}, {}};
    r.cases = mapCases(r.map, random, make, radii);
    return evaluate(r, body);
}
DepthMap randomMap(graded::Random& random) { return makeRandomMap(random, kRandomMapSize, 0, kMaxLevel); }
DepthMap blockMap(graded::Random& random) {
    return makeBlockMap(random, kBlockMapSize, kBlock, kBlockerChance, kBlockFloorLevel, kLowestBlocker, kHighestBlocker);
}

const Run& coordinatesRun() {
    static const Run run = [] {
        constexpr float kExtent = 1.5f;  // NDC in [-kExtent, kExtent]^3: beside the map too
        constexpr float kMinW = 0.05f, kMaxW = 20.0f;
        graded::Random random(kSeed + 10, graded::Random::Floats::Bits);
        Run r{DepthMap(0, 0, 0), {}, {}};
        for (int i = 0; i < kCases; ++i) {
            const float w = i % 4 == 0 ? 1.0f : random.logUniform(kMinW, kMaxW);
            r.cases.push_back({{glm::vec4(random.point(kExtent) * w, w)}});
        }
        return evaluate(r, kShadowCoordinatesBody);
    }();
    return run;
}

const Run& shadowTestRun() {
    static const Run run = mapRun(
        kSeed + 11, randomMap,
        [](graded::Random& g) { return mapCase({inside(g, 0.0f), g.uniform(0.0f, kMaxZ)}, g.uniform(0.0f, kMaxBias), 0.0f); },
        oneTap, kShadowTestBody);
    return run;
}

const Run& slopeBiasRun() {
    static const Run run = [] {
        constexpr float kMaxBiasFactor = 0.01f;
        graded::Random random(kSeed + 12, graded::Random::Floats::Bits);
        Run r{DepthMap(0, 0, 0), {}, {}};
        for (int i = 0; i < kCases; ++i)  // any angle between n and l: facing, grazing, from behind
            r.cases.push_back({{glm::vec4(random.unit(), 0.0f), glm::vec4(random.unit(), 0.0f),
                                glm::vec4(random.uniform(0.0f, kMaxBiasFactor), random.uniform(0.0f, kMaxBiasFactor), 0.0f, 0.0f)}});
        return evaluate(r, kSlopeBiasBody);
    }();
    return run;
}

const Run& pcfRun() {
    static const Run run = mapRun(
        kSeed + 13, randomMap,
        [](graded::Random& g) {
            const float radius = g.chance(kZeroRadiusChance) ? 0.0f : g.uniform(0.0f, kMaxPcfRadius);
            return mapCase({inside(g, kRandomMapMargin), g.uniform(0.0f, kMaxZ)}, g.uniform(0.0f, kMaxBias), radius);
        },
        ownRadius, kPcfBody);
    return run;
}

const Run& blockerRun() {
    static const Run run = mapRun(
        kSeed + 14, blockMap,
        [](graded::Random& g) {
            return mapCase({inside(g, kBlockMapMargin), g.uniform(levelDepth(kLowestBlocker), 1.0f)}, g.uniform(0.0f, kMaxBias),
                           g.uniform(0.0f, kMaxSearch));
        },
        ownRadius, kBlockerBody);
    return run;
}

const Run& penumbraRun() {
    static const Run run = [] {
        constexpr float kMinDistance = 0.5f, kMaxDistance = 50.0f, kMaxRatio = 5.0f, kMaxLightSize = 40.0f;
        graded::Random random(kSeed + 15, graded::Random::Floats::Bits);
        Run r{DepthMap(0, 0, 0), {}, {}};
        for (int i = 0; i < kCases; ++i) {
            const float dB = random.logUniform(kMinDistance, kMaxDistance);
            const float dR = i % 16 == 0 ? dB : dB * random.uniform(1.0f, kMaxRatio);  // contact too
            r.cases.push_back({{glm::vec4(dR, dB, random.uniform(0.0f, kMaxLightSize), 0.0f)}});
        }
        return evaluate(r, kPenumbraBody);
    }();
    return run;
}

// A spot light camera's planes: the lab's like, or random ones.
glm::vec2 nearFarFor(graded::Random& random) {
    constexpr float kMinNear = 0.5f, kMaxNear = 4.0f, kMinDepthRatio = 2.0f, kMaxDepthRatio = 10.0f;
    if (random.chance(0.5f)) return kSpotNearFar;
    const float n = random.uniform(kMinNear, kMaxNear);
    return {n, n * random.uniform(kMinDepthRatio, kMaxDepthRatio)};
}

const Run& pcssRun() {
    constexpr float kMinSearch = 4.0f, kMaxPcssBias = 0.005f;
    static const Run run = mapRun(
        kSeed + 16, blockMap,
        [](graded::Random& g) {
            return pcssCase({inside(g, kBlockMapMargin), g.uniform(levelDepth(kLowestBlocker), 1.0f)},
                            g.uniform(0.0f, kMaxPcssBias), g.uniform(kMinSearch, kMaxSearch),
                            g.chance(kZeroRadiusChance) ? 0.0f : g.uniform(0.0f, kMaxLightSizeTexels), nearFarFor(g));
        },
        [](const DepthMap& map, const GpuCase& c) {  // the search's grid, and PCF's where there is a blocker
            const float blocker = oracle::blockerDepth(map, coordsOf(c), biasOf(c), searchOf(c));
            std::vector<float> radii{searchOf(c)};
            if (blocker >= 0.0f) radii.push_back(oracle::pcssRadius(coordsOf(c), blocker, lightSizeOf(c), nearFarOf(c)));
            return radii;
        },
        kPcssBody);
    return run;
}

// ---------------------------------------------------------------- the oracles, and the typical wrong formulas

using CaseSuspects = std::vector<Suspect<GpuCase>>;
glm::vec3 scalar(float v) { return glm::vec3(v); }
glm::vec4 scalar4(float v) { return glm::vec4(v); }

const std::string kCoordinatesHint =
    "阴影测试阶段: the point in the light's clip space -> the perspective divide (xyz / w) -> NDC [-1, 1] -> * 0.5 + "
    "0.5 -> the shadow map's [0, 1]^3 (xy its texture coordinates, z the depth it stores).";
CaseSuspects coordinatesSuspects() {
    return {
        {"shadowCoordinates returns the starter's (0.5, 0.5, 0): the TODO.", [](const GpuCase&) { return glm::vec3(0.5f, 0.5f, 0.0f); }},
        {"no perspective divide: xyz * 0.5 + 0.5 without / w. The directional light's orthographic camera has w = 1, "
         "so its shadows look right; the spot light's perspective camera has w = the point's distance ahead of it.",
         [](const GpuCase& c) { return glm::vec3(c.in[0]) * 0.5f + 0.5f; }},
        {"NDC's [-1, 1] not mapped to the map's [0, 1]: after xyz / w, * 0.5 + 0.5 (texture coordinates and the depths "
         "the map stores are in [0, 1]).",
         [](const GpuCase& c) { return glm::vec3(c.in[0]) / c.in[0].w; }},
        {"[-1, 1] -> [0, 1] before the perspective divide: (xyz * 0.5 + 0.5) / w is not xyz / w * 0.5 + 0.5 unless "
         "w = 1.",
         [](const GpuCase& c) { return (glm::vec3(c.in[0]) * 0.5f + 0.5f) / c.in[0].w; }},
        {"only xy mapped to [0, 1]: the depth must be mapped too, z / w * 0.5 + 0.5, as the map stores it.",
         [](const GpuCase& c) {
             const glm::vec3 ndc = glm::vec3(c.in[0]) / c.in[0].w;
             return glm::vec3(glm::vec2(ndc) * 0.5f + 0.5f, ndc.z);
         }},
    };
}
// Each coordinate against its NDC (xyz / w): the line 0.5 NDC + 0.5.
FunctionCheck coordinatesCheck() {
    return withPlot({"shadowCoordinates", [](const GpuCase& c) { return glm::vec4(oracle::shadowCoordinates(c.in[0]), 0.0f); },
                     [](const GpuCase& c) { return "lightClip = " + str(c.in[0]); }, kCoordinatesHint},
                    {"NDC = lightClip.xyz / lightClip.w", "coords", "each component; 0.5 NDC + 0.5 when right",
                     [](const GpuCase& c, int channel) { return c.in[0][channel] / c.in[0].w; },
                     resultChannel, {0, 1, 2}});
}

// A shadow test turned by the knobs of its typical mistakes.
struct TestKnobs {
    bool reversed = false;   // shadow where nearer
    float biasSign = -1.0f;  // coords.z + biasSign bias
    bool farCheck = true;    // z > 1 lit
    bool bias = true;
};
float shadowTestWith(const DepthMap& map, const glm::vec3& coords, float bias, const TestKnobs& k) {
    if (k.farCheck && coords.z > kFarPlaneDepth) return 1.0f;
    const float z = coords.z + (k.bias ? k.biasSign * bias : 0.0f), d = map.depthAt(glm::vec2(coords));
    return (k.reversed ? z < d : z > d) ? 0.0f : 1.0f;
}
const std::string kShadowTestHint =
    "阴影测试: V = 0 where coords.z - bias > the map's depth at coords.xy (a nearer point hid it from the light), else "
    "1; V = 1 where coords.z > 1 (beyond the light camera's far plane).";
CaseSuspects shadowTestSuspects(const DepthMap& map) {
    const auto with = [&map](TestKnobs k) {
        return [&map, k](const GpuCase& c) { return scalar(shadowTestWith(map, coordsOf(c), biasOf(c), k)); };
    };
    return {
        {"shadowTest returns the starter's 1 (everything lit): the TODO.", [](const GpuCase&) { return scalar(1.0f); }},
        {"the comparison reversed: V = 0 where the point is FARTHER than the map's depth (coords.z - bias > depth: a "
         "nearer point hid it), lit where it is nearer.",
         with({true, -1.0f, true, true})},
        {"the bias added to the point's depth (coords.z + bias): that moves the point AWAY from the light, more acne; "
         "subtract it, coords.z - bias > depth.",
         with({false, 1.0f, true, true})},
        {"no z > 1 check: a point beyond the light camera's far plane (coords.z > 1) is lit, nothing the map saw can "
         "hide it.",
         with({false, -1.0f, false, true})},
        {"the bias left out: coords.z - bias > depth.", with({false, -1.0f, true, false})},
    };
}
FunctionCheck mapCheck(const std::string& function, std::function<float(const GpuCase&)> oracleOf,
                       const std::string& hint, const std::function<std::string(const GpuCase&)>& describe) {
    return {function, [oracleOf](const GpuCase& c) { return scalar4(oracleOf(c)); }, describe, hint};
}
std::string describeMapCase(const DepthMap& map, const GpuCase& c, const char* radiusName) {
    std::string s = "coords " + str(coordsOf(c)) + " (texel " + str(glm::vec3(glm::vec2(coordsOf(c)) * map.size(), 0.0f)) +
                    ", z shown 0), bias " + str(biasOf(c));
    if (radiusName) s += ", " + std::string(radiusName) + " " + str(radiusOf(c)) + " texels";
    return s;
}
// V against how much farther the point is than what the map saw: a step from 1 to 0 at 0.
FunctionCheck shadowTestCheck(const DepthMap& map) {
    return withPlot(
        mapCheck(
            "shadowTest", [&map](const GpuCase& c) { return oracle::shadowTest(map, coordsOf(c), biasOf(c)); },
            kShadowTestHint,
            [&map](const GpuCase& c) {
                return describeMapCase(map, c, nullptr) + ", the map's depth there " + str(map.depthAt(glm::vec2(coordsOf(c))));
            }),
        {"coords.z − bias − the map's depth", "V",
         "the depth at coords.xy; V: 1 lit, 0 in shadow; when right V = 0 past 0 (a nearer point hid it), but 1 where "
         "coords.z > 1 (beyond the far plane)",
         sameInEveryChannel([&map](const GpuCase& c) {
             return coordsOf(c).z - biasOf(c) - map.depthAt(glm::vec2(coordsOf(c)));
         }),
         resultChannel});
}

glm::vec3 normalOf(const GpuCase& c) { return glm::vec3(c.in[0]); }
glm::vec3 lightOf(const GpuCase& c) { return glm::vec3(c.in[1]); }
float constantOf(const GpuCase& c) { return c.in[2].x; }
float slopeOf(const GpuCase& c) { return c.in[2].y; }
// sqrt(1 - c^2) / c of an unclamped or differently clamped c, NaN and Inf as GLSL gives them.
float tangentOf(float c) { return std::sqrt(1.0f - c * c) / c; }
const std::string kSlopeHint =
    "The slope-scaled bias: bias = constantBias + slopeBias tan(theta), tan(theta) = sqrt(1 - c^2) / c with c = n . l "
    "clamped to [kMinCosine, 1] (a surface tilted by theta from the light changes depth by tan(theta) per texel).";
CaseSuspects slopeSuspects() {
    const auto plus = [](std::function<float(float)> slope) {
        return [slope](const GpuCase& c) {
            return scalar(constantOf(c) + slopeOf(c) * slope(glm::dot(normalOf(c), lightOf(c))));
        };
    };
    return {
        {"slopeScaledBias returns the starter's constantBias: the TODO.", [](const GpuCase& c) { return scalar(constantOf(c)); }},
        {"n . l not clamped: tan(theta) = sqrt(1 - c^2) / c grows without bound as n . l -> 0 (grazing light) and turns "
         "negative behind; clamp c = n . l to [kMinCosine, 1] first.",
         plus([](float c) { return tangentOf(c); })},
        {"n . l clamped at 0, not at kMinCosine: at grazing light and behind, tan(theta) is then infinite.",
         plus([](float c) { return tangentOf(std::max(c, 0.0f)); })},
        {"cos(theta) instead of tan(theta): across a texel the depth changes by tan(theta) = sin / cos, 0 facing the "
         "light and large at grazing light; cos(theta) = n . l does the opposite.",
         plus([](float c) { return glm::clamp(c, kMinCosine, 1.0f); })},
        {"cos(theta) instead of tan(theta): across a texel the depth changes by tan(theta) = sin / cos, 0 facing the "
         "light and large at grazing light; cos(theta) = n . l does the opposite.",
         plus([](float c) { return c; })},
        {"1 - cos(theta) (LearnOpenGL's 0.05 (1 - n . l)): it grows with the angle but never past 1; the slope is "
         "tan(theta) = sqrt(1 - c^2) / c.",
         plus([](float c) { return 1.0f - glm::clamp(c, kMinCosine, 1.0f); })},
        {"sin(theta) instead of tan(theta) = sin / cos: the depth's change per texel grows without bound at grazing "
         "light.",
         plus([](float c) { return std::sqrt(1.0f - glm::clamp(c, kMinCosine, 1.0f) * glm::clamp(c, kMinCosine, 1.0f)); })},
        {"the constant bias left out: bias = constantBias + slopeBias tan(theta).",
         [](const GpuCase& c) { return scalar(slopeOf(c) * oracle::clampedTangent(normalOf(c), lightOf(c))); }},
    };
}
// tan(acos(n . l)) is as right as sqrt(1 - c^2) / c: GPU acos is off by up to ~5e-4 radians near
// c = 1, where tan is small; the mistakes are off by far more.
constexpr float kSlopeTolerance = 1e-3f;
// The slope term on its own against n . l: tan(theta), steep at grazing light.
FunctionCheck slopeCheck() {
    return withPlot(
        {"slopeScaledBias",
         [](const GpuCase& c) { return scalar4(oracle::slopeScaledBias(normalOf(c), lightOf(c), constantOf(c), slopeOf(c))); },
         [](const GpuCase& c) {
             return "n = " + str(normalOf(c)) + ", l = " + str(lightOf(c)) + " (n . l = " +
                    str(glm::dot(normalOf(c), lightOf(c))) + "), constantBias " + str(constantOf(c)) + ", slopeBias " +
                    str(slopeOf(c));
         },
         kSlopeHint, kSlopeTolerance},
        {"n·l", "(bias − constantBias) / slopeBias", "tan θ when right, cos θ = n·l clamped to [kMinCosine, 1]",
         sameInEveryChannel([](const GpuCase& c) { return glm::dot(normalOf(c), lightOf(c)); }),
         [](const GpuCase& c, const glm::vec4& result, int) { return (result.x - constantOf(c)) / slopeOf(c); }});
}

// The kernel's step between taps, in texture coordinates: the contract's (radius / kTaps
// texels), and its typical wrong ones.
glm::vec2 texelStep(const DepthMap& map, float radius) { return glm::vec2(radius / float(kTaps)) / map.size(); }
glm::vec2 uvStep(const DepthMap&, float radius) { return glm::vec2(radius / float(kTaps)); }
glm::vec2 wideStep(const DepthMap& map, float radius) { return glm::vec2(radius) / map.size(); }
using Step = glm::vec2 (*)(const DepthMap&, float);

float pcfWith(const DepthMap& map, const glm::vec3& coords, float bias, float radius, Step step, bool withBias = true) {
    float lit = 0.0f;
    for (const glm::vec2& tap : gridAround(glm::vec2(coords), step(map, radius)))
        lit += oracle::shadowTest(map, glm::vec3(tap, coords.z), withBias ? bias : 0.0f);
    return lit / float(kGridTaps);
}
const std::string kPcfAveragedDepths =
    "the depths averaged, then one comparison: an average depth compared once still gives 0 or 1 (hard); PCF, "
    "percentage-closer filtering, averages the shadow TESTS, one per tap.";
const std::string kRadiusInUv =
    "the radius in texture coordinates, not texels: the step between taps is radius / kTaps TEXELS, one texel = 1 / "
    "textureSize(shadowMap, 0).";
const std::string kPcfHint =
    "PCF: the average of the shadow tests (0 or 1 each) over the (2 kTaps + 1)^2 grid spread evenly over [-radius, "
    "radius]^2 TEXELS around coords.xy.";
CaseSuspects pcfSuspects(const DepthMap& map) {
    return {
        {"pcf returns one shadow test (the starter): the TODO.",
         [&map](const GpuCase& c) { return scalar(oracle::shadowTest(map, coordsOf(c), biasOf(c))); }},
        {kPcfAveragedDepths,
         [&map](const GpuCase& c) {
             float depth = 0.0f;
             for (const glm::vec2& tap : gridAround(glm::vec2(coordsOf(c)), texelStep(map, radiusOf(c)))) depth += map.depthAt(tap);
             return scalar(coordsOf(c).z - biasOf(c) > depth / float(kGridTaps) ? 0.0f : 1.0f);
         }},
        {kRadiusInUv, [&map](const GpuCase& c) { return scalar(pcfWith(map, coordsOf(c), biasOf(c), radiusOf(c), uvStep)); }},
        {"taps spread over [-kTaps radius, kTaps radius]: the step between taps is radius / kTaps texels, so that the "
         "grid spans [-radius, radius].",
         [&map](const GpuCase& c) { return scalar(pcfWith(map, coordsOf(c), biasOf(c), radiusOf(c), wideStep)); }},
        {"the shadow tests without the bias.",
         [&map](const GpuCase& c) { return scalar(pcfWith(map, coordsOf(c), biasOf(c), radiusOf(c), texelStep, false)); }},
    };
}
FunctionCheck pcfCheck(const DepthMap& map) {
    return mapCheck(
        "pcf", [&map](const GpuCase& c) { return oracle::pcf(map, coordsOf(c), biasOf(c), radiusOf(c)); }, kPcfHint,
        [&map](const GpuCase& c) { return describeMapCase(map, c, "radius"); });
}

// The blocker search turned by the knobs of its typical mistakes.
struct BlockerKnobs {
    bool allTexels = false;     // every texel's depth summed
    bool byAllTaps = false;     // divided by every tap
    bool bias = true;
    float none = kNoBlocker;    // what no blocker gives
    Step step = texelStep;
};
float blockerWith(const DepthMap& map, const glm::vec3& coords, float bias, float radius, const BlockerKnobs& k) {
    float sum = 0.0f;
    int count = 0;
    for (const glm::vec2& tap : gridAround(glm::vec2(coords), k.step(map, radius))) {
        const float d = map.depthAt(tap);
        const bool blocker = d < coords.z - (k.bias ? bias : 0.0f);
        if (blocker || k.allTexels) sum += d;
        count += blocker;
    }
    if (count == 0) return k.none;
    return sum / float(k.byAllTaps ? kGridTaps : count);
}
const std::string kAllTexelsAveraged =
    "every texel of the search region averaged: only the BLOCKERS, the texels nearer than the receiver (depth < "
    "coords.z - bias), are averaged; the receiver's own surface around them is no blocker.";
const std::string kBlockerHint =
    "PCSS's blocker search: the average map depth of the texels nearer than the receiver (depth < coords.z - bias) "
    "over pcf's grid spread over [-radius, radius]^2 texels; -1 where none is.";
CaseSuspects blockerSuspects(const DepthMap& map) {
    const auto with = [&map](BlockerKnobs k) {
        return [&map, k](const GpuCase& c) { return scalar(blockerWith(map, coordsOf(c), biasOf(c), radiusOf(c), k)); };
    };
    BlockerKnobs all, byTaps, noBias, zero, uv;
    all.allTexels = all.byAllTaps = true;
    byTaps.byAllTaps = true;
    noBias.bias = false;
    zero.none = 0.0f;
    uv.step = uvStep;
    CaseSuspects suspects = {
        {"blockerDepth returns the starter's -1 (never a blocker): the TODO.", [](const GpuCase&) { return scalar(kNoBlocker); }},
        {kAllTexelsAveraged, with(all)},
        {"the blockers' depths summed but divided by every tap, not by the number of blockers.", with(byTaps)},
        {"the blockers found without the bias (depth < coords.z): the receiver's own surface becomes its blocker.", with(noBias)},
        {"no blocker gives 0, not -1 (pcss takes -1 for fully lit).", with(zero)},
        {kRadiusInUv, with(uv)},
    };
    // Every texel averaged, never -1: the average of the whole grid.
    suspects.push_back({kAllTexelsAveraged, [&map](const GpuCase& c) {
                            float sum = 0.0f;
                            for (const glm::vec2& tap : kernelGrid(map, glm::vec2(coordsOf(c)), radiusOf(c))) sum += map.depthAt(tap);
                            return scalar(sum / float(kGridTaps));
                        }});
    return suspects;
}
FunctionCheck blockerCheck(const DepthMap& map) {
    return mapCheck(
        "blockerDepth", [&map](const GpuCase& c) { return oracle::blockerDepth(map, coordsOf(c), biasOf(c), radiusOf(c)); },
        kBlockerHint, [&map](const GpuCase& c) { return describeMapCase(map, c, "search radius"); });
}

float dROf(const GpuCase& c) { return c.in[0].x; }
float dBOf(const GpuCase& c) { return c.in[0].y; }
float lightSizeOfPenumbra(const GpuCase& c) { return c.in[0].z; }
const std::string kPenumbraInverted =
    "the ratio upside down: by similar triangles w / L = (dR - dB) / dB (the blocker to the receiver over the light to "
    "the blocker), not dB / (dR - dB).";
const std::string kPenumbraHint =
    "半影 The penumbra by similar triangles (parallel planes, distances from the light): w = (dR - dB) L / dB.";
CaseSuspects penumbraSuspects() {
    const auto w = [](std::function<float(float, float, float)> f) {
        return [f](const GpuCase& c) { return scalar(f(dROf(c), dBOf(c), lightSizeOfPenumbra(c))); };
    };
    return {
        {"penumbraWidth returns the starter's 0: the TODO.", [](const GpuCase&) { return scalar(0.0f); }},
        {kPenumbraInverted, w([](float dR, float dB, float L) { return dB * L / (dR - dB); })},
        {"divided by dR, not dB: the light is dB from the blocker, so w / L = (dR - dB) / dB.",
         w([](float dR, float dB, float L) { return (dR - dB) * L / dR; })},
        {"the light's size left out: w = (dR - dB) L / dB.", w([](float dR, float dB, float) { return (dR - dB) / dB; })},
        {"(dR - dB) L without / dB: w = (dR - dB) L / dB.", w([](float dR, float dB, float L) { return (dR - dB) * L; })},
    };
}
// w / L against (dR - dB) / dB: the same, by similar triangles.
FunctionCheck penumbraCheck() {
    return withPlot(
        {"penumbraWidth", [](const GpuCase& c) { return scalar4(oracle::penumbraWidth(dROf(c), dBOf(c), lightSizeOfPenumbra(c))); },
         [](const GpuCase& c) {
             return "dReceiver " + str(dROf(c)) + ", dBlocker " + str(dBOf(c)) + ", lightSize " + str(lightSizeOfPenumbra(c));
         },
         kPenumbraHint},
        {"(dReceiver − dBlocker) / dBlocker", "w / lightSize", "equal when right, by similar triangles",
         sameInEveryChannel([](const GpuCase& c) { return (dROf(c) - dBOf(c)) / dBOf(c); }),
         [](const GpuCase& c, const glm::vec4& result, int) { return result.x / lightSizeOfPenumbra(c); }});
}

// PCSS with its radius from `radius` (coords, the blocker's depth, L, nearFar) and its blocker search by `blocker`.
using PcssRadius = std::function<float(const glm::vec3&, float, float, glm::vec2)>;
float pcssWith(const DepthMap& map, const GpuCase& c, const PcssRadius& radius, const BlockerKnobs& blockerKnobs = {}) {
    const float blocker = blockerWith(map, coordsOf(c), biasOf(c), searchOf(c), blockerKnobs);
    if (!(blocker >= 0.0f)) return 1.0f;
    return oracle::pcf(map, coordsOf(c), biasOf(c), radius(coordsOf(c), blocker, lightSizeOf(c), nearFarOf(c)));
}
const std::string kRadiusNotHalved =
    "PCF's radius is the whole penumbra: PCF of radius r blends over 2 r, so r = kPenumbraToRadius w near / dR, half "
    "of it (else the soft shadow is twice as wide as the area light's).";
const std::string kDepthsNotDistances =
    "the depths, not the distances: penumbraWidth wants distances from the light, lightDistance(coords.z, nearFar) and "
    "lightDistance(blocker, nearFar); a spot light's depths are not linear in distance.";
const std::string kPcssHint =
    "PCSS: blocker = blockerDepth over searchTexels; none: 1; dR = lightDistance(coords.z, nearFar), dB = "
    "lightDistance(blocker, nearFar); pcf with the radius kPenumbraToRadius * penumbraWidth(dR, dB, lightSizeTexels) "
    "* near / dR texels.";
CaseSuspects pcssSuspects(const DepthMap& map) {
    const auto with = [&map](PcssRadius r, BlockerKnobs k = {}) {
        return [&map, r, k](const GpuCase& c) { return scalar(pcssWith(map, c, r, k)); };
    };
    const auto distances = [](const glm::vec3& coords, float blocker, glm::vec2 nearFar) {
        return glm::vec2(lightDistance(coords.z, nearFar), lightDistance(blocker, nearFar));
    };
    BlockerKnobs allTexels;
    allTexels.allTexels = allTexels.byAllTaps = true;
    return {
        {"pcss returns one shadow test (the starter): the TODO.",
         [&map](const GpuCase& c) { return scalar(oracle::shadowTest(map, coordsOf(c), biasOf(c))); }},
        {kRadiusNotHalved, with([distances](const glm::vec3& p, float b, float L, glm::vec2 nf) {
             const glm::vec2 d = distances(p, b, nf);
             return oracle::penumbraWidth(d.x, d.y, L) * nf.x / d.x;
         })},
        {kDepthsNotDistances, with([](const glm::vec3& p, float b, float L, glm::vec2 nf) {
             return oracle::kPenumbraToRadius * oracle::penumbraWidth(p.z, b, L) * nf.x / lightDistance(p.z, nf);
         })},
        {kDepthsNotDistances, with([](const glm::vec3& p, float b, float L, glm::vec2 nf) {
             return oracle::kPenumbraToRadius * oracle::penumbraWidth(p.z, b, L) * nf.x / p.z;
         })},
        {"the radius not scaled by near / dR: the light's size is in texels at the near plane, and a texel there covers "
         "dR / near times as much at the receiver.",
         with([distances](const glm::vec3& p, float b, float L, glm::vec2 nf) {
             const glm::vec2 d = distances(p, b, nf);
             return oracle::kPenumbraToRadius * oracle::penumbraWidth(d.x, d.y, L);
         })},
        {"blockerDepth: " + kAllTexelsAveraged, with(oracle::pcssRadius, allTexels)},
    };
}
FunctionCheck pcssCheck(const DepthMap& map) {
    return mapCheck(
        "pcss",
        [&map](const GpuCase& c) {
            return oracle::pcss(map, coordsOf(c), biasOf(c), searchOf(c), lightSizeOf(c), nearFarOf(c));
        },
        kPcssHint,
        [&map](const GpuCase& c) {
            return describeMapCase(map, c, nullptr) + ", searchTexels " + str(searchOf(c)) + ", lightSizeTexels " +
                   str(lightSizeOf(c)) + ", nearFar (" + str(nearFarOf(c).x) + ", " + str(nearFarOf(c).y) + ")";
        });
}

// Of the suspects that explain most of the wrong results, the one that explains the most of all
// of them (several may explain the few wrong ones of a bias, say).
std::string likely(const CaseSuspects& suspects, const std::vector<GpuCase>& cases, const std::vector<glm::vec4>& got,
                   const FunctionCheck& check) {
    return graded::likelyMistake(suspects, cases, got, check.expected, check.relativeTolerance, graded::MostOf::AllResults);
}

// ---------------------------------------------------------------- a function's likely mistake, its callees' first

// A function on its hidden run: its check, its suspects, and the student's functions it calls
// (a mistake there is the likely one).
struct Checked {
    std::function<const Run&()> run;
    std::function<FunctionCheck(const DepthMap&)> check;
    std::function<CaseSuspects(const DepthMap&)> suspects;
    std::vector<const Checked*> calls;
};
bool isRight(const Checked& f) {
    const Run& run = f.run();
    return agreesWithOracle(f.check(run.map), run.cases, run.got);
}
// "function: its likely mistake" for a wrong function, a wrong callee's first.
std::string cause(const Checked& f) {
    for (const Checked* callee : f.calls)
        if (!isRight(*callee)) return cause(*callee);
    const Run& run = f.run();
    const FunctionCheck check = f.check(run.map);
    const std::string mistake = likely(f.suspects(run.map), run.cases, run.got, check);
    return check.function + ": " + (mistake.empty() ? "it is wrong (its own test says where)." : mistake);
}
// A function test's likely mistake: a wrong callee's ("callee: ..."), else its own suspects' on
// what the test saw.
std::string likelyWithCallees(const Checked& f, const CaseSuspects& suspects, const std::vector<GpuCase>& cases,
                              const std::vector<glm::vec4>& got, const FunctionCheck& check) {
    try {
        for (const Checked* callee : f.calls)
            if (!isRight(*callee)) return cause(*callee);
    } catch (const std::exception&) {  // the callee's own test reports it
    }
    return likely(suspects, cases, got, check);
}

const Checked kCoordinates{coordinatesRun, [](const DepthMap&) { return coordinatesCheck(); },
                           [](const DepthMap&) { return coordinatesSuspects(); }, {}};
const Checked kShadowTest{shadowTestRun, shadowTestCheck, shadowTestSuspects, {}};
const Checked kSlopeBias{slopeBiasRun, [](const DepthMap&) { return slopeCheck(); }, [](const DepthMap&) { return slopeSuspects(); }, {}};
const Checked kPcf{pcfRun, pcfCheck, pcfSuspects, {&kShadowTest}};
const Checked kBlocker{blockerRun, blockerCheck, blockerSuspects, {}};
const Checked kPenumbra{penumbraRun, [](const DepthMap&) { return penumbraCheck(); }, [](const DepthMap&) { return penumbraSuspects(); }, {}};
const Checked kPcss{pcssRun, pcssCheck, pcssSuspects, {&kBlocker, &kPenumbra, &kPcf}};

// A view's likely mistake: the cause of the first of `functions` the student's file gets wrong
// on its hidden cases; "" when all are right (or cannot be run: their tests say why).
std::string likelyInFunctions(const std::vector<const Checked*>& functions) {
    try {
        for (const Checked* f : functions)
            if (!isRight(*f)) return cause(*f);
    } catch (const std::exception&) {
    }
    return "";
}

void expectMatches(const Checked& f) {
    const Run& run = f.run();
    const FunctionCheck check = f.check(run.map);
    if (matchesOracle(check, run.cases, run.got)) return;
    expectOk(graded::matchesOracleNaming(check, likelyWithCallees(f, f.suspects(run.map), run.cases, run.got, check),
                                         run.cases, run.got));
}

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab08, ShadowCoordinatesGoBack, GlslSeen, seen) {
    return likely(coordinatesSuspects(), seen.cases, seen.got, coordinatesCheck());
}
GRADED_DIAGNOSIS(Lab08, ShadowTestSeesNearerPoints, MapSeen, seen) {
    return likely(shadowTestSuspects(seen.map), seen.cases, seen.got, shadowTestCheck(seen.map));
}
GRADED_DIAGNOSIS(Lab08, SlopeScaledBiasGrowsAsTangent, GlslSeen, seen) {
    // Where n . l is +-1 or 0 to a rounding, an unclamped c's sqrt(1 - c^2) / c is NaN or
    // immense by the GPU's last bit: those cases do not tell the suspects apart.
    constexpr float kRoundingMargin = 1e-4f;
    GlslSeen told;
    for (size_t i = 0; i < seen.cases.size(); ++i) {
        const float c = std::abs(glm::dot(normalOf(seen.cases[i]), lightOf(seen.cases[i])));
        if (c > kRoundingMargin && c < 1.0f - kRoundingMargin) told.cases.push_back(seen.cases[i]), told.got.push_back(seen.got[i]);
    }
    return likely(slopeSuspects(), told.cases, told.got, slopeCheck());
}
GRADED_DIAGNOSIS(Lab08, PcfAveragesShadowTests, MapSeen, seen) {
    return likelyWithCallees(kPcf, pcfSuspects(seen.map), seen.cases, seen.got, pcfCheck(seen.map));
}
GRADED_DIAGNOSIS(Lab08, BlockerSearchAveragesBlockersOnly, MapSeen, seen) {
    return likely(blockerSuspects(seen.map), seen.cases, seen.got, blockerCheck(seen.map));
}
GRADED_DIAGNOSIS(Lab08, PenumbraWidthBySimilarTriangles, GlslSeen, seen) {
    return likely(penumbraSuspects(), seen.cases, seen.got, penumbraCheck());
}
// The view tests and the PCSS scan (its edge maps are the public test's own) by the functions.
GRADED_DIAGNOSIS(Lab08, PcssPenumbraGrowsLinearly, GlslSeen, seen) {
    (void)seen;
    return likelyInFunctions({&kPcss});
}
GRADED_DIAGNOSIS(Lab08, HardShadowsMatchRayCast, ShadowViewSeen, seen) {
    (void)seen;
    return likelyInFunctions({&kCoordinates, &kShadowTest, &kSlopeBias});
}
GRADED_DIAGNOSIS(Lab08, NoAcneWithBias, ShadowViewSeen, seen) {
    (void)seen;
    return likelyInFunctions({&kShadowTest, &kSlopeBias, &kCoordinates});
}
GRADED_DIAGNOSIS(Lab08, ShadowTouchesPoleFoot, ShadowViewSeen, seen) {
    (void)seen;
    return likelyInFunctions({&kShadowTest, &kSlopeBias, &kCoordinates});
}
GRADED_DIAGNOSIS(Lab08, PcssMatchesRayTraced, ShadowViewSeen, seen) {
    (void)seen;
    return likelyInFunctions({&kCoordinates, &kPcss});
}

// ---------------------------------------------------------------- the formulas

GRADED_TEST(Lab08, ShadowCoordinatesMatchFormula, 4) { expectMatches(kCoordinates); }
GRADED_TEST(Lab08, ShadowTestMatchesFormula, 4) { expectMatches(kShadowTest); }
GRADED_TEST(Lab08, SlopeScaledBiasMatchesFormula, 4) {
    expectSlopeBiasInViews();  // the same function in the acne view (lab08_inputs.h)
    expectMatches(kSlopeBias);
}
GRADED_TEST(Lab08, PcfMatchesFormula, 5) { expectMatches(kPcf); }
GRADED_TEST(Lab08, BlockerDepthMatchesFormula, 4) { expectMatches(kBlocker); }
GRADED_TEST(Lab08, PenumbraWidthMatchesFormula, 3) { expectMatches(kPenumbra); }
GRADED_TEST(Lab08, PcssMatchesFormula, 4) { expectMatches(kPcss); }

}  // namespace hidden_lab08_shadow_glsl
