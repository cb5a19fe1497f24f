// Lab 08 — 阴影贴图 Shadow mapping, the GLSL part's public graded tests (42 of its 70 points).
// The functions on the GPU by the lecture's claims, on depth maps the tests build (every
// texel's depth known): shadowCoordinates gives a known shadow-map point back, shadowTest
// lights the lecture's point A and shadows its point B, the slope-scaled bias at known
// angles, PCF as the share of its taps the light sees, the blocker search averaging blockers
// only, the penumbra's similar triangles, and PCSS's penumbra measured across a shadow's edge.
// The views against the ray-traced reference (08_shadow_mapping/ray_cast.h): where the hard
// shadows are, for the default light, random light directions and the spot light; acne
// without the bias and none with it; the shadow touching the pole's foot (no peter panning);
// PCSS against the area light's traced shadow; every view against the reference render. The
// C++ oracles of the formulas, and the likely mistake behind a failure here (diagnosis.h),
// are hidden (lab08_shadow_glsl.cpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "08_shadow_mapping/ray_cast.h"
#include "08_shadow_mapping/scene.h"
#include "diagnosis.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab08_inputs.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/panels.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab08_shadow_mapping {

namespace {

using namespace grading;
using namespace lab08;
using graded::expectOk;
using sandbox::scene::Panel;

const std::string kFile = sm::kShadowFile;

std::string likelyLine(const std::string& likely) { return likely.empty() ? "" : "\nLikely mistake: " + likely; }

// A view against the reference, both rendered as lab08_inputs.h says.
void expectViewMatchesReference(const std::string& view, const std::string& whatItShows) {
    const sandbox::Image expected = labView(view, Shaders::Reference), yours = labView(view, Shaders::Student);
    expectOk(imagesMatch(view, expected, yours), "\nThe " + view + " view shows " + whatItShows + ".");
}

std::string texels(float v) { return str(v) + " texels"; }

// ---------------------------------------------------------------- the views' floor against the ray-cast shadow

// The exact shadow's edge is left out this far: the map's texels and the bias move it a little.
constexpr float kEdgeBandTexels = 4.0f;

// A floor region of a view: a panel of an image, seen from an eye, lit by a point light.
struct FloorScene {
    std::string name;  // what the student reads: "the default light (directional)"
    sandbox::Image image;
    Panel panel;
    glm::vec3 eye, target, light;
};

// The floor's pixels of a region against the ray-cast shadow, away from its edges.
struct MaskCount {
    int counted = 0, litAsShadowed = 0, shadowedAsLit = 0;
    FloorPixel example{-1, -1, glm::vec3(0.0f)};
    bool exampleInShadow = false;
    int wrong() const { return litAsShadowed + shadowedAsLit; }
};
MaskCount compareWithRayCast(const FloorScene& s) {
    const FloorView floor(s.panel, s.eye, s.target);
    const float band = kEdgeBandTexels * texelWidth();
    MaskCount count;
    for (const FloorPixel& f : floor.interior()) {
        if (nearShadowEdge(f.point, s.light, band)) continue;
        ++count.counted;
        const bool exact = inShadow(f.point, s.light);
        const bool yours = looksShadowed(graded::rgb(s.image, s.panel.x + f.x, s.panel.y + f.y));
        if (exact == yours) continue;
        if (count.wrong() == 0) count.example = f, count.exampleInShadow = exact;
        (exact ? count.shadowedAsLit : count.litAsShadowed)++;
    }
    return count;
}

std::string floorPointName(const FloorScene& s, const FloorPixel& f) {
    return graded::pixelName(s.panel.x + f.x, s.panel.y + f.y, s.image.height) + " (the floor at world (" +
           str(f.point.x) + ", 0, " + str(f.point.z) + "))";
}

Panel wholeImage(const sandbox::Image& image) { return {0, 0, image.width, image.height}; }
Panel panelOf(const sandbox::Image& image, const sandbox::scene::PanelLayout& layout, int index) {
    return sandbox::scene::panelAt(layout, image.width, image.height, index);
}

// ---------------------------------------------------------------- PCSS across a straight edge

// An edge map: blockers at `blockerLevel` left of texel column kEdgeColumn, the floor right
// of it, a receiver on the floor (receiverDepth, kLevelBias).
constexpr int kEdgeMapWidth = 128, kEdgeMapHeight = 16;
constexpr int kEdgeColumn = kEdgeMapWidth / 2;
constexpr int kEdgeFloorLevel = 240;
DepthMap makeEdgeMap(int blockerLevel) {
    DepthMap map(kEdgeMapWidth, kEdgeMapHeight, kEdgeFloorLevel);
    for (int y = 0; y < kEdgeMapHeight; ++y)
        for (int x = 0; x < kEdgeColumn; ++x) map.level(x, y) = blockerLevel;
    return map;
}

// ---------------------------------------------------------------- around a square of blockers

// A square of blockers (depth level kSquareBlockerLevel) on a floor (kSquareFloorLevel), a
// receiver on the floor (receiverDepth, kLevelBias).
constexpr int kSquareFloorLevel = 200, kSquareBlockerLevel = 60;
constexpr float kAlongEdge = 1.0f;  // texels from an edge's middle: away from the square's corners

// For each radius, perEdge points across each of the square's four edges (within reach(radius)
// texels of it), none with a tap of its grid near a texel's edge; want(the level at each tap)
// is what the function must give there.
struct SquareCases {
    std::vector<GpuCase> cases;
    std::vector<float> want;
};
SquareCases squareEdgeCases(const SquareMap& square, const std::vector<float>& radii, int perEdge,
                            const std::function<float(float)>& reach, graded::Random& random,
                            const std::function<float(const std::vector<int>&)>& want) {
    const float mid = float(square.first) + 0.5f * float(square.side);
    SquareCases s;
    for (const float radius : radii)
        for (int edge = 0; edge < 4; ++edge) {  // left, right, bottom, top
            const int axis = edge / 2;          // 0: the edge is a column (x varies across it), 1: a row
            const float at = float(edge % 2 == 0 ? square.first : square.first + square.side);
            for (int i = 0; i < perEdge; ++i) {
                glm::vec2 t;
                t[axis] = at + random.uniform(-reach(radius), reach(radius));
                t[1 - axis] = mid + random.uniform(-kAlongEdge, kAlongEdge);
                const glm::vec2 xy = t / square.map.size();
                if (gridNearTexelEdge(square.map, xy, radius)) continue;
                std::vector<int> levels;
                for (const glm::vec2& tap : kernelGrid(square.map, xy, radius))
                    levels.push_back(square.map.level(square.map.texel(tap).x, square.map.texel(tap).y));
                s.cases.push_back(mapCase({xy, receiverDepth(kSquareFloorLevel)}, kLevelBias, radius));
                s.want.push_back(want(levels));
            }
        }
    return s;
}

// The cases whose result is not `want` (within kTolerance): how many, and the first.
constexpr float kShareTolerance = 1e-5f;
int wrongResults(const SquareCases& s, const std::vector<glm::vec4>& got, size_t& shown) {
    int wrong = 0;
    for (size_t i = 0; i < s.cases.size(); ++i)
        if (!(finite(got[i]) && std::abs(got[i].x - s.want[i]) <= kShareTolerance) && wrong++ == 0) shown = i;
    return wrong;
}
std::string squareMapName(const SquareMap& square) {
    return "a map with a square of blockers (texels " + std::to_string(square.first) + " to " +
           std::to_string(square.first + square.side - 1) + ", depth " + str(levelDepth(kSquareBlockerLevel)) +
           ") on a floor (depth " + str(levelDepth(kSquareFloorLevel)) + "), a receiver at the floor's depth (coords.z " +
           str(receiverDepth(kSquareFloorLevel)) + ", bias " + str(kLevelBias) + ")";
}
std::string texelName(const SquareMap& square, const GpuCase& c) {
    const glm::vec2 t = glm::vec2(coordsOf(c)) * square.map.size();
    return "texel (" + str(t.x) + ", " + str(t.y) + ")";
}

}  // namespace

// ---------------------------------------------------------------- from the light's clip space to the map

GRADED_TEST(Lab08, ShadowCoordinatesGoBack, 4) {
    // Known shadow-map points p (beside and beyond the map too) put into light clip space at a
    // w of their own (1: the orthographic light camera; any w > 0: the perspective one):
    // lightClip = ((2 p - 1) w, w). shadowCoordinates must give p back.
    constexpr int kCases = 1024;
    constexpr float kBeyond = 0.25f;                  // p in [-kBeyond, 1 + kBeyond]^3
    constexpr float kMinW = 0.05f, kMaxW = 20.0f;     // the perspective light's w: its view-space distance
    constexpr int kOrthographicEvery = 4;             // every 4th case w = 1
    constexpr float kTolerance = 1e-5f;               // float rounding of (2 p - 1) w / w
    graded::Random random(kSeed, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    std::vector<glm::vec3> want;
    for (int i = 0; i < kCases; ++i) {
        const glm::vec3 p(random.uniform(-kBeyond, 1.0f + kBeyond), random.uniform(-kBeyond, 1.0f + kBeyond),
                          random.uniform(-kBeyond, 1.0f + kBeyond));
        const float w = i % kOrthographicEvery == 0 ? 1.0f : random.logUniform(kMinW, kMaxW);
        cases.push_back({{glm::vec4((2.0f * p - 1.0f) * w, w)}});
        want.push_back(p);
    }
    const std::vector<std::pair<glm::vec4, glm::vec3>> known = {
        {{0, 0, 0, 1}, {0.5f, 0.5f, 0.5f}}, {{-1, -1, -1, 1}, {0, 0, 0}}, {{2, 2, 2, 2}, {1, 1, 1}},
        {{-3, 3, 0, 3}, {0, 1, 0.5f}},      {{0.5f, -0.5f, 0.25f, 0.5f}, {1, 0, 0.75f}}};
    for (const auto& [clip, p] : known) cases.push_back({{clip}}), want.push_back(p);
    const auto got = graded::runStudent({kFile}, kShadowCoordinatesBody, cases);
    int wrong = 0;
    size_t shown = 0;
    float worst = 0.0f;
    for (size_t i = 0; i < cases.size(); ++i) {
        const float off = finite(got[i]) ? glm::length(glm::vec3(got[i]) - want[i]) : INFINITY;
        if (off <= kTolerance * std::max(1.0f, glm::length(want[i]))) continue;
        ++wrong;
        if (off > worst) shown = i, worst = off;  // the worst first, a NaN (Inf) first of all
    }
    if (wrong == 0) return;
    ADD_FAILURE() << "阴影测试阶段: each point the camera sees is projected into the light's view, and "
                     "shadowCoordinates(lightClip) must give its shadow-map point (xy the map's texture coordinates, z "
                     "the depth the map stores). It is wrong for "
                  << wrong << " of " << cases.size() << " points. The most at lightClip = " << str(cases[shown].in[0])
                  << ": expected " << str(want[shown]) << ", yours " << str(glm::vec3(got[shown])) << "."
                  << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\nThe perspective divide first, xyz / w (w is 1 for the directional light's orthographic camera, "
                     "not for the spot light's perspective one), then NDC's [-1, 1] to the map's [0, 1]: * 0.5 + 0.5, "
                     "for x, y AND z (the map stores depth in [0, 1]).";
}

// ---------------------------------------------------------------- the shadow test, the lecture's points A and B

GRADED_TEST(Lab08, ShadowTestSeesNearerPoints, 4) {
    // A map of random depths; points at random places of its texels: A, at the map's depth
    // within the bias (the light sees it: lit); B, farther than the map's depth by more than the
    // bias (something nearer hides it: in shadow); nearer than the map (lit); beyond the
    // light's far plane, z > 1 (lit whatever the map says).
    constexpr int kMapSize = 32;
    constexpr int kLowest = 0, kHighest = 230;   // levels: B's depth must stay <= 1
    constexpr int kPerKind = 256;
    constexpr float kMinBias = 5e-4f, kMaxBias = 0.01f;
    constexpr float kWithinBias = 0.8f;          // A: |z - depth| <= this share of the bias
    constexpr float kMinBeyondBias = 2e-3f;      // B: farther than depth + bias by this, at least
    constexpr float kMaxFarther = 0.08f;       // B stays within the far plane
    constexpr float kMaxBeyondFar = 0.5f;        // z in (1, 1 + this]
    enum Kind { kAtTheMap, kFarther, kNearer, kBeyondFar, kKinds };
    const char* const kKindNames[kKinds] = {
        "A: at the map's depth, within the bias (the light sees it: lit)",
        "B: farther than the map's depth by more than the bias (a nearer point hides it: in shadow)",
        "nearer than the map's depth (lit)", "beyond the light's far plane, z > 1 (lit: the map cannot hide it)"};
    const float kWant[kKinds] = {1.0f, 0.0f, 1.0f, 1.0f};
    graded::Random random(kSeed + 1, graded::Random::Floats::Bits);
    const DepthMap map = makeRandomMap(random, kMapSize, kLowest, kHighest);
    std::vector<GpuCase> cases;
    std::vector<int> kinds;
    for (int kind = 0; kind < kKinds; ++kind)
        for (int i = 0; i < kPerKind; ++i) {
            glm::vec2 xy(random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f));
            while (nearTexelEdge(map, xy)) xy = {random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f)};
            const float d = map.depthAt(xy), bias = random.uniform(kMinBias, kMaxBias);
            float z = d;
            if (kind == kAtTheMap) z = d + random.uniform(-kWithinBias, kWithinBias) * bias;
            else if (kind == kFarther) z = d + bias + random.uniform(kMinBeyondBias, kMaxFarther);
            else if (kind == kNearer) z = d - random.uniform(kMinBeyondBias, kMaxFarther);
            else z = kFarPlaneDepth + random.uniform(kMinBeyondBias, kMaxBeyondFar);
            cases.push_back(mapCase({xy, z}, bias, 0.0f));
            kinds.push_back(kind);
        }
    const auto got = graded::runStudent({kFile}, kShadowTestBody, cases, {map.texture()});
    std::array<int, kKinds> wrong{};
    std::array<size_t, kKinds> shown{};
    for (size_t i = 0; i < cases.size(); ++i)
        if (!(finite(got[i]) && got[i].x == kWant[kinds[i]]) && wrong[size_t(kinds[i])]++ == 0) shown[size_t(kinds[i])] = i;
    std::string failures;
    for (int kind = 0; kind < kKinds; ++kind) {
        if (!wrong[size_t(kind)]) continue;
        const GpuCase& c = cases[shown[size_t(kind)]];
        failures += "\n  " + std::string(kKindNames[kind]) + ": wrong for " + std::to_string(wrong[size_t(kind)]) + " of " +
                    std::to_string(kPerKind) + ", e.g. coords " + str(coordsOf(c)) + ", bias " + str(biasOf(c)) +
                    ", the map's depth there " + str(map.depthAt(glm::vec2(coordsOf(c)))) + ": V = " +
                    str(kWant[kind]) + ", yours " + str(got[shown[size_t(kind)]].x);
    }
    if (failures.empty()) return;
    ADD_FAILURE() << "阴影测试阶段 The shadow test: 如果这个点的深度值等于深度图中的对应值，那么这个点就不在阴影中 — a point "
                     "whose depth equals the map's is seen by the light, one farther is hidden by what the map saw. "
                     "Your shadowTest is wrong for:"
                  << failures << likelyLine(diagnosis(MapSeen{map, cases, got}))
                  << "\nV = 0 where coords.z - bias > the map's depth at coords.xy, else 1 (the bias moves the point "
                     "TOWARDS the light); V = 1 where coords.z > 1, beyond the light camera's far plane.";
}

// ---------------------------------------------------------------- the slope-scaled bias

GRADED_TEST(Lab08, SlopeScaledBiasGrowsAsTangent, 3) {
    expectSlopeBiasInViews();  // the same function in the acne view (lab08_inputs.h)
    // A surface at angle theta to the light changes depth by tan(theta) per texel: at known
    // angles, bias = constantBias + slopeBias tan(theta); where n . l < kMinCosine (grazing
    // light, or light from behind), tan of the clamp's angle: finite.
    constexpr int kPerAngle = 64;
    constexpr float kMaxBias = 0.01f;
    // tan(acos(n . l)) is as right as sqrt(1 - c^2) / c: GPU acos is off by up to ~5e-4 radians,
    // and tan moves by (1 + tan^2) per radian. The mistakes are off by far more.
    constexpr float kAngleTolerance = 5e-4f;  // radians
    constexpr float kTolerance = 1e-4f;       // relative, with an absolute floor
    constexpr float kAbsolute = 1e-6f;
    const std::vector<float> kAngles = {0.0f, 20.0f, 30.0f, 45.0f, 60.0f, 75.0f, 85.0f,  // lit
                                        87.5f, 90.0f, 120.0f, 180.0f};                    // beyond the clamp
    graded::Random random(kSeed + 2, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    std::vector<float> want, allowed, angles;
    const float clampedTan = std::sqrt(1.0f - kMinCosine * kMinCosine) / kMinCosine;
    for (const float degrees : kAngles)
        for (int i = 0; i < kPerAngle; ++i) {
            const glm::vec3 n = random.unit(), t = random.perpendicular(n);
            const float theta = glm::radians(degrees);
            const glm::vec3 l = glm::normalize(std::cos(theta) * n + std::sin(theta) * t);
            const float c = random.uniform(0.0f, kMaxBias), s = random.uniform(0.0f, kMaxBias);
            cases.push_back({{glm::vec4(n, 0.0f), glm::vec4(l, 0.0f), glm::vec4(c, s, 0.0f, 0.0f)}});
            const float tangent = std::cos(theta) >= kMinCosine ? float(std::tan(double(theta))) : clampedTan;
            want.push_back(c + s * tangent);
            allowed.push_back(s * kAngleTolerance * (1.0f + tangent * tangent) + std::max(kAbsolute, kTolerance * want.back()));
            angles.push_back(degrees);
        }
    const auto got = graded::runStudent({kFile}, kSlopeBiasBody, cases);
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const bool close = finite(got[i]) && std::abs(got[i].x - want[i]) <= allowed[i];
        if (!close && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    const GpuCase& c = cases[shown];
    ADD_FAILURE() << "The slope-scaled bias: slopeScaledBias is wrong for " << wrong << " of " << cases.size()
                  << " surfaces. For example n = " << str(glm::vec3(c.in[0])) << ", l = " << str(glm::vec3(c.in[1]))
                  << " (theta = " << str(angles[shown]) << " degrees), constantBias " << str(c.in[2].x)
                  << ", slopeBias " << str(c.in[2].y) << ": expected " << str(want[shown]) << ", yours "
                  << str(got[shown].x) << "." << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\nA surface tilted by theta from the light changes depth by tan(theta) per texel, so bias = "
                     "constantBias + slopeBias tan(theta), tan(theta) = sin / cos = sqrt(1 - c^2) / c with c = n . l "
                     "clamped to [kMinCosine, 1]: facing the light, constantBias alone; grazing or from behind, "
                     "tan of the clamp's angle (finite, about 20).";
}

// ---------------------------------------------------------------- PCF: the share of the taps the light sees

GRADED_TEST(Lab08, PcfAveragesShadowTests, 4) {
    // Points across the square's four edges, away from its corners, with several kernel radii.
    // The kernel's taps (the contract's grid) either side of a straight edge: PCF must be the
    // share of the taps on the lit side, k / (2 kTaps + 1) for whole columns (or rows) of the grid.
    constexpr int kMapSize = 64, kSquareFirst = 24, kSquareSide = 16;
    constexpr float kReach = 9.0f;  // texels either side of an edge
    constexpr int kPerEdge = 96;
    const std::vector<float> kRadii = {0.0f, 1.0f, 1.5f, 2.5f, 4.0f, 6.5f};
    const SquareMap square = makeSquareMap(kMapSize, kSquareFirst, kSquareSide, kSquareFloorLevel, kSquareBlockerLevel);
    graded::Random random(kSeed + 3, graded::Random::Floats::Bits);
    const SquareCases s = squareEdgeCases(square, kRadii, kPerEdge, [](float) { return kReach; }, random,
                                          [](const std::vector<int>& levels) {
                                              return float(std::count(levels.begin(), levels.end(), kSquareFloorLevel)) /
                                                     float(kGridTaps);
                                          });
    const auto got = graded::runStudent({kFile}, kPcfBody, s.cases, {square.map.texture()});
    size_t shown = 0;
    const int wrong = wrongResults(s, got, shown);
    if (wrong == 0) return;
    ADD_FAILURE() << "PCF (percentage-closer filtering): on " << squareMapName(square) << ", a point near an edge of "
                  << "the square must get the share of its " << kGridTaps << " taps the light sees. Your pcf is wrong "
                  << "for " << wrong << " of " << s.cases.size() << " points. For example at " << texelName(square, s.cases[shown])
                  << " with radius " << texels(radiusOf(s.cases[shown])) << ": expected " << str(s.want[shown]) << ", yours "
                  << str(got[shown].x) << "." << likelyLine(diagnosis(MapSeen{square.map, s.cases, got}))
                  << "\nAverage the SHADOW TESTS (0 or 1 each), not the depths, over the (2 kTaps + 1)^2 grid spread "
                     "evenly over [-radius, radius]^2 TEXELS around coords.xy: a step of radius / kTaps texels, one "
                     "texel = 1 / textureSize(shadowMap, 0) in texture coordinates.";
}

// ---------------------------------------------------------------- PCSS step 1: the blockers' depth

GRADED_TEST(Lab08, BlockerSearchAveragesBlockersOnly, 3) {
    // The square of blockers on the floor again: where the search region reaches into the
    // square, the blockers' average is the square's depth (the floor's texels are no blockers,
    // whatever share of the region they fill); where it does not, no blocker (-1).
    constexpr int kMapSize = 96, kSquareFirst = 32, kSquareSide = 32;
    constexpr float kReachRadii = 1.5f;  // points within 1.5 search radii of an edge: inside and outside its reach
    constexpr int kPerEdge = 64;
    const std::vector<float> kRadii = {2.0f, 6.0f, 12.0f};
    const SquareMap square = makeSquareMap(kMapSize, kSquareFirst, kSquareSide, kSquareFloorLevel, kSquareBlockerLevel);
    graded::Random random(kSeed + 4, graded::Random::Floats::Bits);
    const SquareCases s = squareEdgeCases(square, kRadii, kPerEdge, [](float radius) { return kReachRadii * radius; }, random,
                                          [](const std::vector<int>& levels) {
                                              const bool any = std::count(levels.begin(), levels.end(), kSquareBlockerLevel) > 0;
                                              return any ? levelDepth(kSquareBlockerLevel) : kNoBlocker;
                                          });
    const auto got = graded::runStudent({kFile}, kBlockerBody, s.cases, {square.map.texture()});
    size_t shown = 0;
    const int wrong = wrongResults(s, got, shown);
    if (wrong == 0) return;
    ADD_FAILURE() << "PCSS, the blocker search: on " << squareMapName(square) << ", blockerDepth must be the square's "
                  << "depth wherever the search region reaches into it, and -1 where it does not. Yours is wrong for "
                  << wrong << " of " << s.cases.size() << " points. For example at " << texelName(square, s.cases[shown])
                  << " with the search radius " << texels(radiusOf(s.cases[shown])) << ": expected " << str(s.want[shown])
                  << ", yours " << str(got[shown].x) << "." << likelyLine(diagnosis(MapSeen{square.map, s.cases, got}))
                  << "\nAverage the map's depth of the BLOCKERS only, the texels nearer than the receiver (depth < "
                     "coords.z - bias), over the same grid as pcf's; -1 where none is.";
}

// ---------------------------------------------------------------- PCSS step 2: similar triangles

GRADED_TEST(Lab08, PenumbraWidthBySimilarTriangles, 2) {
    // The light (size L) at distance 0, the blocker at dB, the receiver at dR: the penumbra
    // w = (dR - dB) L / dB. Its properties: 0 where the blocker touches the receiver; L where the
    // receiver is twice as far as the blocker; linear in L; the same when every distance is
    // scaled (only their ratio counts).
    constexpr int kCases = 256;
    constexpr float kMinDistance = 0.5f, kMaxDistance = 50.0f, kMaxLightSize = 30.0f;
    constexpr float kScale = 3.0f, kLightFactor = 2.5f;
    constexpr float kTolerance = 1e-4f;  // relative
    graded::Random random(kSeed + 5, graded::Random::Floats::Bits);
    struct Claim {
        std::string what;
        glm::vec3 a, b;       // (dR, dB, L) of two calls
        float factor;         // w(b) = factor w(a), or w(a) = factor when b.x == 0
    };
    std::vector<Claim> claims;
    for (int i = 0; i < kCases; ++i) {
        const float dB = random.logUniform(kMinDistance, kMaxDistance), L = random.uniform(0.1f, kMaxLightSize);
        const float dR = dB * random.uniform(1.0f, 4.0f);
        claims.push_back({"the blocker touching the receiver (dR = dB) casts no penumbra, w = 0", {dB, dB, L}, {}, 0.0f});
        claims.push_back({"a receiver twice as far as the blocker (dR = 2 dB) gets a penumbra as wide as the light, w = L",
                          {2.0f * dB, dB, L}, {}, L});
        claims.push_back({"w grows linearly with the light's size: w(dR, dB, " + str(kLightFactor) + " L) = " +
                              str(kLightFactor) + " w(dR, dB, L)",
                          {dR, dB, L}, {dR, dB, kLightFactor * L}, kLightFactor});
        claims.push_back({"only the ratio of the distances counts: w(" + str(kScale) + " dR, " + str(kScale) +
                              " dB, L) = w(dR, dB, L)",
                          {dR, dB, L}, {kScale * dR, kScale * dB, L}, 1.0f});
    }
    std::vector<GpuCase> cases;
    for (const Claim& c : claims) {
        cases.push_back({{glm::vec4(c.a, 0.0f)}});
        cases.push_back({{glm::vec4(c.b.x > 0.0f ? c.b : c.a, 0.0f)}});
    }
    const auto got = graded::runStudent({kFile}, kPenumbraBody, cases);
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < claims.size(); ++i) {
        const float a = got[2 * i].x, b = got[2 * i + 1].x;
        const bool paired = claims[i].b.x > 0.0f;
        const float want = paired ? claims[i].factor * a : claims[i].factor, have = paired ? b : a;
        const bool ok = std::isfinite(a) && std::isfinite(b) &&
                        std::abs(have - want) <= kTolerance * std::max(1.0f, std::abs(want));
        if (!ok && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    const Claim& c = claims[shown];
    std::string example = "penumbraWidth" + str(c.a) + " = " + str(got[2 * shown].x);
    if (c.b.x > 0.0f) example += ", penumbraWidth" + str(c.b) + " = " + str(got[2 * shown + 1].x);
    ADD_FAILURE() << "PCSS, the penumbra (半影) from similar triangles: " << wrong << " of " << claims.size()
                  << " claims fail. For example " << c.what << ", but yours: " << example << " (dR, dB, L)."
                  << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\nThe light of size L at distance 0, the blocker at dB, the receiver at dR (parallel planes): "
                     "w / L = (dR - dB) / dB, so w = (dR - dB) L / dB.";
}

// ---------------------------------------------------------------- PCSS: the penumbra measured across an edge

GRADED_TEST(Lab08, PcssPenumbraGrowsLinearly, 3) {
    // Edge maps (blockers left of a column, the floor right of it) seen from a spot light with
    // near and far planes kSpotNearFar: across the edge PCSS's V runs from 0 to 1 over the
    // penumbra, w near / dR texels wide (w = (dR - dB) L / dB at the receiver, PCF's radius half
    // of it): it grows linearly with (dR - dB) / dB and with the light's size L. A point light
    // (L = 0) gives a hard edge. The width is measured where 0 < V < 1 on a scan across the edge.
    constexpr float kSearchTexels = 24.0f;  // the blocker search: wide enough to reach every edge the scan crosses
    constexpr float kScanReach = 20.0f, kScanStep = 0.05f;  // texels
    constexpr float kWidthTolerance = 0.05f;                // relative
    constexpr float kWidthFloor = 2.0f * kScanStep;         // texels: the scan's own resolution
    const std::vector<int> kBlockerLevels = {106, 159, 203};  // dB about 3, 4 and 5.5 (near 2, far 10)
    const std::vector<float> kLightSizes = {12.0f, 24.0f, 36.0f};  // texels at the near plane; 0: a point light
    const float z = receiverDepth(kEdgeFloorLevel);
    const float dR = lightDistance(z, kSpotNearFar);
    struct Setup {
        int blockerLevel;
        float lightSize, expectedWidth;  // texels
        size_t first;                    // its first case
    };
    std::vector<Setup> setups;
    std::vector<GpuCase> cases;
    std::vector<GpuTexture> textures;
    std::string body;
    for (size_t b = 0; b < kBlockerLevels.size(); ++b) {
        DepthMap map = makeEdgeMap(kBlockerLevels[b]);
        GpuTexture t = map.texture();
        t.sampler = kMapSampler + std::to_string(b);
        textures.push_back(t);
        body += (b ? " else " : "") + std::string("if (in2.x == ") + std::to_string(b) + ".0) result = vec4(pcss(" +
                t.sampler + ", in0.xyz, in0.w, in1.x, in1.y, in1.zw));";
        const float dB = lightDistance(levelDepth(kBlockerLevels[b]), kSpotNearFar);
        for (const float L : {0.0f, kLightSizes[0], kLightSizes[1], kLightSizes[2]}) {
            setups.push_back({kBlockerLevels[b], L, (dR - dB) / dB * L * kSpotNearFar.x / dR, cases.size()});
            for (float x = -kScanReach; x <= kScanReach; x += kScanStep) {
                const glm::vec2 xy = glm::vec2(float(kEdgeColumn) + x, 0.5f * float(kEdgeMapHeight)) / map.size();
                GpuCase c = pcssCase({xy, z}, kLevelBias, kSearchTexels, L, kSpotNearFar);
                c.in[2].x = float(b);
                cases.push_back(c);
            }
        }
    }
    const auto got = graded::runStudent({kFile}, body, cases, textures);
    const size_t perSetup = (setups.size() > 1 ? setups[1].first : cases.size()) - setups[0].first;
    std::string failures;
    for (const Setup& s : setups) {
        int partial = 0, notNumbers = 0;
        bool hardWrong = false;
        for (size_t i = s.first; i < s.first + perSetup; ++i) {
            const float v = got[i].x, x = coordsOf(cases[i]).x * float(kEdgeMapWidth) - float(kEdgeColumn);
            if (!std::isfinite(v)) ++notNumbers;
            else if (v > 0.0f && v < 1.0f) ++partial;
            if (s.lightSize == 0.0f && std::abs(x) > kScanStep / 2.0f && v != (x < 0.0f ? 0.0f : 1.0f)) hardWrong = true;
        }
        const float width = float(partial) * kScanStep;
        const std::string setup = "blocker depth " + str(levelDepth(s.blockerLevel)) + " (dB " +
                                  str(lightDistance(levelDepth(s.blockerLevel), kSpotNearFar)) + "), L = " +
                                  texels(s.lightSize);
        if (notNumbers) failures += "\n  " + setup + ": " + std::to_string(notNumbers) + " results are not numbers";
        else if (s.lightSize == 0.0f && hardWrong)
            failures += "\n  " + setup + " (a point light): not a hard edge (V must be 0 left of the edge, 1 right of it)";
        else if (s.lightSize > 0.0f && std::abs(width - s.expectedWidth) > std::max(kWidthFloor, kWidthTolerance * s.expectedWidth))
            failures += "\n  " + setup + ": the penumbra is " + texels(width) + " wide, expected " + texels(s.expectedWidth);
    }
    if (failures.empty()) return;
    ADD_FAILURE() << "PCSS (percentage-closer soft shadows): across a straight shadow edge, seen from a spot light "
                     "(near "
                  << str(kSpotNearFar.x) << ", far " << str(kSpotNearFar.y) << "), the receiver at depth " << str(z)
                  << " (dR " << str(dR) << "), the penumbra (半影, 0 < V < 1) must be w near / dR texels wide, w = "
                  << "(dR - dB) L / dB: linear in (dR - dB) / dB and in the light's size L. Yours:" << failures
                  << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\n点光源不可能出现软阴影: L = 0 is a point light, a hard edge. dR and dB are DISTANCES from the "
                     "light, lightDistance() of the map's depths (a spot light's depths are not linear in distance); "
                     "PCF's radius is kPenumbraToRadius * penumbraWidth(dR, dB, L) * near / dR texels: half the "
                     "penumbra, since PCF of radius r blends over 2 r.";
}

// ---------------------------------------------------------------- where the hard shadows are: ray casting

GRADED_TEST(Lab08, HardShadowsMatchRayCast, 7) {
    // The ray-traced reference (下节课: 光线追踪) is the oracle: for each floor pixel, the ray
    // from the camera through its centre meets the floor at p, and p is in shadow when the
    // segment from p to the light crosses an object (ray_cast.h). Your one-test-per-pixel
    // shadows (a pixel reads as shadowed when it is the floor's ka Ia alone) must agree on at
    // least kAgreeShare of the floor's pixels, away from the exact shadow's edges (kEdgeBandTexels
    // texels either side are left out: the map's texels and the bias move an edge that much).
    constexpr float kAgreeShare = 0.99f;
    constexpr int kLeastPixels = 2000;
    std::vector<FloorScene> scenes;
    const sandbox::Image withShadows = studentView("with_shadows"), soft = studentView("soft");
    scenes.push_back({"the default directional light (the with_shadows view)", withShadows, wholeImage(withShadows),
                      sm::kEye, sm::kTarget, directionalLightPosition(sm::kLightDirection)});
    scenes.push_back({"the spot light, a perspective light camera (the soft view's hard panel, top left)", soft,
                      panelOf(soft, sm::kSoftLayout, 0), sm::kEye, sm::kTarget, sm::kSpotPosition});
    for (const LightDirection& d : randomLightDirections()) {
        const sandbox::Image image = renderView(kLab, "with_shadows", Shaders::Student, d.settings);
        scenes.push_back({"the directional light from " + str(d.towardsLight) + " (with_shadows --set " + d.settings.sets[0] + ")",
                          image, wholeImage(image), sm::kEye, sm::kTarget, directionalLightPosition(d.towardsLight)});
    }
    std::string failures;
    for (const FloorScene& s : scenes) {
        const MaskCount count = compareWithRayCast(s);
        ASSERT_GE(count.counted, kLeastPixels) << "grader: too few floor pixels in " << s.name;
        if (float(count.counted - count.wrong()) >= kAgreeShare * float(count.counted)) continue;
        failures += "\n  " + s.name + ": " + std::to_string(count.wrong()) + " of " + std::to_string(count.counted) +
                    " floor pixels wrong (" + std::to_string(count.shadowedAsLit) + " lit where the ray to the light "
                    "is blocked, " + std::to_string(count.litAsShadowed) + " in shadow where it is not), e.g. " +
                    floorPointName(s, count.example) + (count.exampleInShadow ? ": in shadow" : ": lit") +
                    " by ray casting, yours " + graded::str(graded::rgb(s.image, s.panel.x + count.example.x,
                                                                       s.panel.y + count.example.y));
    }
    if (failures.empty()) return;
    ADD_FAILURE() << "Hard shadows: 不在阴影中的点能同时被光源和相机看到 — a floor point is lit when nothing lies between it and "
                     "the light, which a ray cast from it decides exactly. Your shadow map (one shadowTest per pixel) "
                     "must agree on "
                  << str(100.0f * kAgreeShare) << " % of the floor's pixels away from the shadows' edges (a band of "
                  << str(kEdgeBandTexels) << " texels left out), and it does not for" << failures
                  << " (the floor in shadow is ka Ia = " << graded::str(floorAmbientLevels()) << ")."
                  << likelyLine(diagnosis(ShadowViewSeen{"hard shadows"}))
                  << "\nOnly the spot light wrong: its camera is perspective (w != 1), the directional light's "
                     "orthographic. Shadows everywhere or nowhere: the comparison or the coordinates.\n"
                  << graded::compareWithReference(kLab, "with_shadows");
}

// ---------------------------------------------------------------- acne and its bias

GRADED_TEST(Lab08, NoAcneWithBias, 3) {
    // The acne view, on the floor's lit part (by ray casting, away from the shadows' edges):
    // with bias 0 (top left) the floor shadows itself in stripes, 阴影贴图的问题: 涉及浮点深度值的相等
    // 比较 — that proves the view shows acne; with the constant bias (top right) and your
    // slope-scaled bias (bottom left) no lit pixel may be in shadow.
    constexpr float kLeastAcneShare = 0.2f;   // bias 0: at least this share of the lit floor in shadow
    constexpr float kMostAcneShare = kAcneMostShare;  // with a bias: at most this (lab08_inputs.h)
    constexpr int kNoBiasPanel = kAcneNoBiasPanel, kConstantPanel = kAcneConstantPanel, kSlopePanel = kAcneSlopePanel;
    constexpr int kLeastPixels = 4000;
    static_assert(kEdgeBandTexels == kAcneBandTexels, "the acne view's lit floor as the other view tests see it");
    const sandbox::Image image = studentAcneView();
    // The lit floor (by ray casting, away from the shadows' edges) in shadow (lab08_inputs.h).
    const auto acneShare = [&](int index, int& counted, FloorPixel& example) {
        return acneShareOf(image, index, counted, example);
    };
    std::string failures;
    int counted = 0;
    FloorPixel example{-1, -1, glm::vec3(0.0f)};
    const float noBias = acneShare(kNoBiasPanel, counted, example);
    ASSERT_GE(counted, kLeastPixels) << "grader: too little lit floor in the acne view";
    if (noBias < kLeastAcneShare)
        failures += "\n  with bias 0 (top left) only " + str(100.0f * noBias) + " % of the lit floor is in shadow, not "
                    "the acne of at least " + str(100.0f * kLeastAcneShare) + " % that a depth compared with itself "
                    "gives: your shadowTest hardly ever puts the floor in its own shadow (does it compare at all?)";
    for (const auto& [index, name] : {std::pair{kConstantPanel, "the constant bias (top right)"},
                                      std::pair{kSlopePanel, "your slope-scaled bias (bottom left)"}}) {
        const float share = acneShare(index, counted, example);
        if (share <= kMostAcneShare) continue;
        const Panel panel = panelOf(image, sm::kAcneLayout, index);
        failures += "\n  with " + std::string(name) + " " + str(100.0f * share) + " % of the lit floor is in shadow "
                    "(acne), e.g. " + graded::pixelName(panel.x + example.x, panel.y + example.y, image.height) +
                    " (the floor at world (" + str(example.point.x) + ", 0, " + str(example.point.z) + "))";
    }
    if (failures.empty()) return;
    ADD_FAILURE() << "Shadow acne (自遮挡): the map stores the depth of the floor itself, so comparing the floor's depth "
                     "with it is a comparison of equal floats; a bias moves the point towards the light so that the "
                     "floor does not shadow itself. On the floor's lit part (by ray casting):"
                  << failures << " (at most " << str(100.0f * kMostAcneShare) << " % allowed)."
                  << likelyLine(diagnosis(ShadowViewSeen{"acne"}))
                  << "\nThe shadow test is coords.z - bias > the map's depth: the bias is SUBTRACTED from the point's "
                     "depth (towards the light), and slopeScaledBias adds slopeBias tan(theta) to the constant bias.\n"
                  << graded::compareWithReference(kLab, "acne");
}

GRADED_TEST(Lab08, ShadowTouchesPoleFoot, 2) {
    // Peter panning: too large a bias lifts the shadow off the object that casts it. In the acne
    // view, the floor points next to the pole's foot (within kFootTexels texels of it) in its
    // exact shadow must be in shadow with the constant bias (top right) and your slope-scaled bias
    // (bottom left); with the far too large bias (bottom right) they are lit: that proves the
    // test sees peter panning.
    constexpr float kFootTexels = 24.0f;
    constexpr float kTouchingShare = 0.9f;  // of the probes in shadow, at least
    constexpr int kLeastProbes = 30;
    constexpr int kConstantPanel = 1, kSlopePanel = 2, kTooLargePanel = 3;
    const sm::Box& pole = sm::kBoxes[1];
    const sandbox::Image image = studentAcneView();
    const glm::vec3 light = directionalLightPosition(sm::kLightDirection);
    const float reach = kFootTexels * texelWidth();
    const auto nearFoot = [&](const glm::vec3& p) {
        const glm::vec2 off = glm::max(glm::abs(glm::vec2(p.x, p.z) - glm::vec2(pole.centre.x, pole.centre.z)) -
                                           glm::vec2(pole.halfSize.x, pole.halfSize.z),
                                       0.0f);
        return glm::length(off) <= reach;
    };
    const auto shadowedShare = [&](int index, int& probes) {
        const Panel panel = panelOf(image, sm::kAcneLayout, index);
        int shadowed = 0;
        probes = 0;
        for (const FloorPixel& f : FloorView(panel, sm::kAcneEye, sm::kAcneTarget).interior()) {
            if (!nearFoot(f.point) || !inShadow(f.point, light)) continue;
            ++probes;
            shadowed += looksShadowed(graded::rgb(image, panel.x + f.x, panel.y + f.y));
        }
        return probes ? float(shadowed) / float(probes) : 0.0f;
    };
    int probes = 0;
    const float tooLarge = shadowedShare(kTooLargePanel, probes);
    ASSERT_GE(probes, kLeastProbes) << "grader: too few floor pixels at the pole's foot in the acne view";
    std::string failures;
    for (const auto& [index, name] : {std::pair{kConstantPanel, "the constant bias (top right)"},
                                      std::pair{kSlopePanel, "your slope-scaled bias (bottom left)"}}) {
        const float share = shadowedShare(index, probes);
        if (share < kTouchingShare)
            failures += "\n  with " + std::string(name) + " only " + str(100.0f * share) + " % of the " +
                        std::to_string(probes) + " floor pixels in the pole's shadow at its foot are in shadow";
    }
    if (failures.empty() && tooLarge >= kTouchingShare)
        failures += "\n  even with the far too large bias " + str(sm::kPeterPanningBias) + " (bottom right) the shadow "
                    "touches the foot: is your bias applied to the point's depth at all?";
    if (failures.empty()) return;
    ADD_FAILURE() << "Peter panning: a bias moves the point towards the light, and too much of it lifts the shadow off "
                     "the object that casts it. In the acne view the pole's shadow must start at its foot (within "
                  << str(kFootTexels) << " texels)." << failures << likelyLine(diagnosis(ShadowViewSeen{"peter panning"}))
                  << "\nbias = constantBias + slopeBias tan(theta), with n . l clamped to at least kMinCosine: on the "
                     "floor, facing the light, the bias stays small.\n"
                  << graded::compareWithReference(kLab, "acne");
}

// ---------------------------------------------------------------- soft shadows against the area light's

GRADED_TEST(Lab08, PcssMatchesRayTraced, 3) {
    // The ray_traced view: the area light's shadow traced (left, kRaySamplesPerSide^2 rays per
    // pixel), your PCSS (middle) and |V_PCSS - V_traced| as grey (right). On the floor where the
    // traced shadow is (V_traced < 1: the umbra 本影 and the penumbra 半影, by this test's own
    // rays), the mean difference must stay within kMeanError: hard shadows (one test) are off by
    // about half in the penumbra.
    constexpr float kMeanError = 0.045f;
    constexpr int kDifferencePanel = 2;
    constexpr int kLeastProbes = 500;
    const sandbox::Image image = studentView("ray_traced");
    const Panel panel = panelOf(image, sm::kRayTracedLayout, kDifferencePanel);
    sandbox::scene::Lighting spot = sandbox::scene::kDefaultLighting;
    spot.light.position = sm::kSpotPosition;
    const sm::AreaLight area = sm::areaLight(spot, sm::kDefaultLightSize);
    double sum = 0.0;
    int probes = 0;
    for (const FloorPixel& f : FloorView(panel, sm::kEye, sm::kTarget).interior()) {
        if (sm::tracedVisibility(f.point, sm::kFloorObject, area) >= 1.0f) continue;
        ++probes;
        sum += double(graded::rgb(image, panel.x + f.x, panel.y + f.y).x) / double(kMaxLevel);
    }
    ASSERT_GE(probes, kLeastProbes) << "grader: too little of the floor in the traced shadow";
    const float mean = float(sum / double(probes));
    if (mean <= kMeanError) return;
    ADD_FAILURE() << "Soft shadows: 如果有软阴影，一定是因为光源有一定大小 — the spot light is a square of side "
                  << str(sm::kDefaultLightSize) << " here, and PCSS must approximate its traced shadow (the ray_traced "
                  << "view, left: " << sm::kRaySamplesPerSide * sm::kRaySamplesPerSide << " rays per pixel). On the "
                  << probes << " floor pixels in the traced umbra (本影) and penumbra (半影), your PCSS (middle) differs "
                  << "from it by " << str(mean) << " on average (the right panel's grey), more than " << str(kMeanError)
                  << "." << likelyLine(diagnosis(ShadowViewSeen{"pcss"}))
                  << "\nPCSS: the blockers' average depth (blockerDepth), their distance dB and the receiver's dR "
                     "(lightDistance), the penumbra w = (dR - dB) L / dB, and PCF of radius r = w near / (2 dR) "
                     "texels (it blends over 2 r, the penumbra's width).\n"
                  << graded::compareWithReference(kLab, "ray_traced");
}

// ---------------------------------------------------------------- every view against the reference

GRADED_TEST(Lab08, ImageWithShadows, 1) {
    expectViewMatchesReference("with_shadows", "hard shadows, one shadowTest per pixel at your shadowCoordinates with "
                                               "your slope-scaled bias");
}
GRADED_TEST(Lab08, ImageCompare, 1) {
    expectViewMatchesReference("compare", "阴影测试阶段, 绿色表示二者的值大致相等: green where your shadowTest says the "
                                          "light sees the point, the scene where it does not");
}
GRADED_TEST(Lab08, ImageResult, 1) {
    expectViewMatchesReference("result", "the shadows filtered by your pcf");
}
GRADED_TEST(Lab08, ImageSoft, 1) {
    expectViewMatchesReference("soft", "the spot light: hard, PCF and your PCSS with its umbra (本影) and penumbra (半影) "
                                       "marked, against the ray-traced area light");
}

}  // namespace public_lab08_shadow_mapping
