// Lab 06 — 环境光贴图 Environment mapping, the GLSL part's public graded tests (36 of its 60
// points). cubeLookup (your cubeFace and cubeFaceUv) against GL's own samplerCube on the same
// faces, every texel a colour of its own: GL is the oracle. reflectDirection by the mirror's
// properties; latLongUv and mirrorBallUv by known directions and by going back from the
// conventions' own directions (texture.h's latLongDirection, scene.h's probe); the views by the
// lecture's claims and against the reference render. The C++ oracles of the formulas, and the
// likely mistake behind a failure here (diagnosis.h), are hidden (lab06_environment_glsl.cpp).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "06_environment_mapping/environments.h"
#include "06_environment_mapping/scene.h"
#include "camera/camera.h"
#include "diagnosis.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab06_inputs.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/camera_uniforms.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab06_environment_mapping {

namespace {

using namespace grading;
using namespace lab06;
using graded::expectOk;

const std::string kFile = em::kEnvironmentFile;

std::string likelyLine(const std::string& likely) { return likely.empty() ? "" : "\nLikely mistake: " + likely; }

// How far a uv result is from `want` (u around the circle when `wrapU`: 0 and 1 are the same
// meridian; u not at all when `anyU`, a pole); Inf for a NaN or Inf.
float uvError(const glm::vec4& got, glm::vec2 want, bool wrapU, bool anyU = false) {
    if (!finite(got)) return INFINITY;
    float du = std::abs(got.x - want.x);
    if (wrapU) du = std::min(du, std::abs(1.0f - du));
    return std::max(anyU ? 0.0f : du, std::abs(got.y - want.y));
}

// A view against the reference, both rendered as lab06_inputs.h says.
void expectViewMatchesReference(const std::string& view, const std::string& whatItShows) {
    const sandbox::Image expected = labView(view, Shaders::Reference), yours = labView(view, Shaders::Student);
    expectOk(imagesMatch(view, expected, yours), "\nThe " + view + " view shows " + whatItShows + ".");
}

}  // namespace

// ---------------------------------------------------------------- the cube map by hand

GRADED_TEST(Lab06, CubeLookupIsGlCubeMap, 10) {
    const std::vector<GpuCase> cases = makeDirections();
    const std::array<sandbox::Image, kFaces> faces = makeIdFaces();
    const std::vector<GpuTexture> textures = {cubeTexture(kFaceArraySampler, faces, TextureShape::FaceArray),
                                              cubeTexture(kCubeSampler, faces, TextureShape::Cube)};
    const auto yours = graded::runStudent({kFile}, std::string("result = cubeLookup(") + kFaceArraySampler + ", in0.xyz);",
                                          cases, textures);
    const auto gl = graded::runStudent({}, std::string("result = texture(") + kCubeSampler + ", in0.xyz);", cases, textures);
    CubeLookupSeen seen{cases, {}, {}};
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        seen.yours.push_back(texelOf(yours[i]));
        seen.gl.push_back(texelOf(gl[i]));
        ASSERT_GE(seen.gl.back().face, 0) << "grader: GL's samplerCube read no texel of the faces";
        if (!(seen.yours.back() == seen.gl.back()) && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    ADD_FAILURE() << "立方体贴图 Cube map: your cubeLookup (cubeFace, then cubeFaceUv) reads another texel than GL's "
                     "samplerCube for "
                  << wrong << " of " << cases.size() << " directions (every texel of the six faces has a colour of its own, "
                  << "nearest filtering). For example d = " << str(directionOf(cases[shown])) << ": GL reads "
                  << lab06::str(seen.gl[shown]) << ", yours " << lab06::str(seen.yours[shown]) << "."
                  << likelyLine(diagnosis(seen))
                  << "\nThe face is that of the largest |component| (ties: Z before Y before X), its sign the "
                     "component's; then GL's table: s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2, e.g. +X: sc = -z, "
                     "tc = -y. A direction need not have unit length.";
}

// ---------------------------------------------------------------- the mirror direction

GRADED_TEST(Lab06, ReflectDirectionIsAMirror, 6) {
    constexpr float kTolerance = 1e-4f;  // float rounding, for unit vectors
    const std::vector<GpuCase> cases = makeReflectCases();
    const auto got = graded::runStudent({kFile}, "result = vec4(reflectDirection(in0.xyz, in1.xyz), 0.0);", cases);
    int wrong = 0;
    size_t shown = 0;
    std::string why;
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::vec3 n = normalOf(cases[i]), v = viewOf(cases[i]), r(got[i]);
        std::string broken;
        if (!finite(got[i])) broken = "it is not a number";
        else if (std::abs(glm::length(r) - 1.0f) > kTolerance) broken = "|r| = " + str(glm::length(r)) + ", not 1";
        else if (std::abs(glm::dot(r, n) - glm::dot(v, n)) > kTolerance)
            broken = "r . n = " + str(glm::dot(r, n)) + " but v . n = " + str(glm::dot(v, n)) + " (the angle of "
                     "reflection must equal the angle of incidence, on the same side)";
        else if (glm::length(glm::cross(r + v, n)) > kTolerance)
            broken = "r + v = " + str(r + v) + " is not along n (r must stay in the plane of n and v, mirrored "
                     "about n)";
        if (!broken.empty() && wrong++ == 0) shown = i, why = broken;
    }
    if (wrong == 0) return;
    const GpuCase& c = cases[shown];
    ADD_FAILURE() << "The mirror direction: reflectDirection(n, v) is not v mirrored about n for " << wrong << " of "
                  << cases.size() << " unit n and v. For example n = " << str(normalOf(c)) << ", v = " << str(viewOf(c))
                  << ": yours r = " << str(glm::vec3(got[shown])) << ", and " << why << "."
                  << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\nr = 2 (n . v) n - v, with v from the surface TOWARDS the camera: unit, r . n = v . n, and r + v "
                     "along n. (GLSL's reflect(I, n) wants I = -v, from the camera.)";
}

// ---------------------------------------------------------------- the lat-long map

GRADED_TEST(Lab06, LatLongUvGoesBack, 5) {
    // (u, v) -> latLongDirection (texture.h's convention), at any length -> your latLongUv: the
    // same (u, v). Then the directions the lecture names, and the poles (u anything, no NaN).
    // Of u and v: llvmpipe's asin is off by up to ~4e-4 radians near +-1 (1e-4 of v); the mistakes are far off.
    constexpr float kTolerance = 1e-3f;
    constexpr float kPoleMargin = 0.01f;   // v this far from the poles, where u is ill-defined
    constexpr int kCases = 1024;
    graded::Random random(kSeed + 2, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    std::vector<glm::vec2> want;
    for (int i = 0; i < kCases; ++i) {
        const glm::vec2 uv(random.uniform(0.0f, 1.0f), random.uniform(kPoleMargin, 1.0f - kPoleMargin));
        cases.push_back({{glm::vec4(sandbox::latLongDirection(uv) * random.logUniform(kMinLength, kMaxLength), 0.0f)}});
        want.push_back(uv);
    }
    const std::vector<std::pair<glm::vec3, glm::vec2>> known = {
        {{0, 0, -1}, {0.5f, 0.5f}},   {{1, 0, 0}, {0.75f, 0.5f}},    {{-3, 0, 0}, {0.25f, 0.5f}},
        {{0, 0, 0.2f}, {0.0f, 0.5f}}, {{0, 5, 0}, {-1.0f, 1.0f}},    {{0, -0.5f, 0}, {-1.0f, 0.0f}},  // -1: u anything
        {{1, 1, 0}, {0.75f, 0.75f}},  {{0, -1, -1}, {0.5f, 0.25f}}};
    for (const auto& [d, uv] : known) cases.push_back({{glm::vec4(d, 0.0f)}}), want.push_back(uv);
    const auto got = graded::runStudent({kFile}, "result = vec4(latLongUv(in0.xyz), 0.0, 0.0);", cases);
    int wrong = 0;
    size_t shown = 0;
    float worst = 0.0f;
    for (size_t i = 0; i < cases.size(); ++i) {
        const float off = uvError(got[i], want[i], true, want[i].x < 0.0f);
        if (off <= kTolerance) continue;
        ++wrong;
        if (off > worst) shown = i, worst = off;  // the worst first, a NaN (Inf) first of all
    }
    if (wrong == 0) return;
    const bool anyU = want[shown].x < 0.0f;
    ADD_FAILURE() << "球面环境贴图 The lat-long map: latLongUv(d) is wrong for " << wrong << " of " << cases.size()
                  << " directions. The most at d = " << str(directionOf(cases[shown])) << ": expected (u, v) = ("
                  << (anyU ? std::string("any u") : str(want[shown].x)) << ", " << str(want[shown].y) << "), yours ("
                  << str(got[shown].x) << ", " << str(got[shown].y) << ")."
                  << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\nWith d normalised: u = atan(d.x, -d.z) / (2 pi) + 0.5 (0.5 straight ahead, -Z; 0.75 +X), v = "
                     "asin(d.y) / pi + 0.5 (0 straight down, 1 straight up). Straight up or down u is anything, but a "
                     "number.";
}

// ---------------------------------------------------------------- the mirror-ball probe

GRADED_TEST(Lab06, MirrorBallUvGoesBack, 5) {
    // The probe's pixel (s, t) shows r = 2 (n . z) n - z, n = (2s - 1, 2t - 1, sqrt(1 - ...)) (scene.h):
    // from (s, t) inside the ball to r, at any length, your mirrorBallUv(r) must give (s, t) back.
    constexpr float kTolerance = 2e-4f;  // of s and t
    constexpr float kInside = 0.9f;      // of the ball's radius: near the rim going back is ill-conditioned
    constexpr float kRimTolerance = 1e-3f;
    constexpr int kCases = 1024;
    graded::Random random(kSeed + 3, graded::Random::Floats::Bits);
    const glm::vec3 z(0.0f, 0.0f, 1.0f);
    std::vector<GpuCase> cases;
    std::vector<glm::vec2> want;
    for (int i = 0; i < kCases; ++i) {
        glm::vec2 p(random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 1.0f));
        while (glm::length(p) > kInside) p = {random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 1.0f)};
        const glm::vec3 n(p, std::sqrt(1.0f - glm::dot(p, p)));
        const glm::vec3 r = 2.0f * glm::dot(n, z) * n - z;
        cases.push_back({{glm::vec4(r * random.logUniform(kMinLength, kMaxLength), 0.0f)}});
        want.push_back(p * 0.5f + 0.5f);
    }
    cases.push_back({{glm::vec4(0, 0, 3, 0)}}), want.push_back({0.5f, 0.5f});  // straight back: the centre
    const size_t behind = cases.size();
    cases.push_back({{glm::vec4(0, 0, -2, 0)}}), want.push_back({0.5f, 1.0f});  // straight away: the rim
    const auto got = graded::runStudent({kFile}, "result = vec4(mirrorBallUv(in0.xyz), 0.0, 0.0);", cases);
    int wrong = 0;
    size_t shown = 0;
    float worst = 0.0f;
    for (size_t i = 0; i < cases.size(); ++i) {
        const bool rimOff = !finite(got[i]) || std::abs(glm::length(2.0f * glm::vec2(got[i]) - 1.0f) - 1.0f) > kRimTolerance;
        const float off = i == behind ? (rimOff ? INFINITY : 0.0f) : uvError(got[i], want[i], false);
        if (off <= kTolerance) continue;
        ++wrong;
        if (off > worst) shown = i, worst = off;  // the worst first, a NaN (Inf) first of all
    }
    if (wrong == 0) return;
    ADD_FAILURE() << "The mirror-ball probe: mirrorBallUv(r) is wrong for " << wrong << " of " << cases.size()
                  << " directions. The most at r = " << str(directionOf(cases[shown])) << ": expected (s, t) = "
                  << (shown == behind ? std::string("a point of the rim, e.g. (0.5, 1), not NaN")
                                      : "(" + str(want[shown].x) + ", " + str(want[shown].y) + ")")
                  << ", yours (" << str(got[shown].x) << ", " << str(got[shown].y) << ")."
                  << likelyLine(diagnosis(GlslSeen{cases, got}))
                  << "\nThe ball's normal is half-way between r and z = +Z: with r normalised, m = 2 sqrt(r.x^2 + r.y^2 "
                     "+ (r.z + 1)^2), (s, t) = (r.x / m + 0.5, r.y / m + 0.5); r = -Z (m = 0) is the whole rim.";
}

// ---------------------------------------------------------------- the views, in the lecture's words

GRADED_TEST(Lab06, MirrorSphereCentreSeesCamera, 3) {
    // The sphere's point nearest the camera lies on the line from the camera through the centre, so
    // it is the centre's pixel; its normal points at the camera, v = n and r = v: it shows the
    // environment in the direction from the sphere towards the camera, in every encoding.
    constexpr int kLevels = 8;  // the faces', the probe's and the panorama's bilinear filtering differ
    const sandbox::Image panorama = em::makeOutdoorPanorama();
    const glm::vec3 back = glm::normalize(em::kMirrorEye - em::kMirrorSphereCentre);
    const glm::ivec3 want(glm::round(glm::vec3(sandbox::sampleLatLong(panorama, back)) * float(kMaxLevel)));
    std::string failures;
    for (const auto& [view, panelIndex, layout] : {std::tuple{"mirror_cube", 0, em::PanelLayout{1, 1}},
                                                   std::tuple{"mirror_latlong", 0, em::PanelLayout{1, 1}},
                                                   std::tuple{"mirror_probe", 1, em::kProbeLayout}}) {
        const sandbox::Image image = studentView(view);
        const sandbox::scene::Panel panel = sandbox::scene::panelAt(layout, image.width, image.height, panelIndex);
        const sandbox::OrbitCamera camera(em::kMirrorEye, em::kMirrorTarget, sandbox::scene::kLens);
        const glm::vec4 clip = sandbox::scene::fittedProjection(sandbox::scene::kLens, panel.aspect()) * camera.view() *
                               glm::vec4(em::kMirrorSphereCentre, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const glm::ivec2 pixel = glm::ivec2(glm::floor((ndc * 0.5f + 0.5f) * glm::vec2(panel.width, panel.height))) +
                                 glm::ivec2(panel.x, panel.y);
        const glm::ivec3 yours = graded::rgb(image, pixel.x, pixel.y), off = glm::abs(yours - want);
        if (std::max({off.x, off.y, off.z}) > kLevels)
            failures += "\n  " + std::string(view) + ": the sphere's centre " + graded::pixelName(pixel.x, pixel.y, image.height) +
                        " shows " + graded::str(yours);
    }
    if (failures.empty()) return;
    ADD_FAILURE() << "A mirror sphere's point facing the camera reflects the view ray straight back (n = v, so r = v): "
                     "its pixel must show the environment in the direction from the sphere towards the camera, "
                  << str(back) << ", which is " << graded::str(want) << " (within " << kLevels << "/255). It does not:"
                  << failures << "\nIn every view: reflectDirection (r = 2 (n . v) n - v points away from the surface, "
                                 "back to the viewer here; reflect(v, n) gives -r, the environment behind the sphere). "
                                 "In one view only: its lookup (cubeLookup, latLongUv or mirrorBallUv).";
}

GRADED_TEST(Lab06, FacesViewMatchesGl, 4) {
    // The room seen from inside: your cubeLookup (left) and GL's samplerCube (right) on the same
    // faces. They sample differently only along the faces' edges (GL filters across them, seamless;
    // the face array clamps at each layer's edge) and where GL's mip levels blur.
    // The room's faces are flat colours with small labels: GL's edges and mips differ at ~1 % of the
    // pixels, a face turned or mirrored (its label elsewhere) at 3 % or more.
    constexpr int kLevels = 24;
    constexpr float kAllowedShare = 0.02f;
    const sandbox::Image image = studentView("faces");
    const auto panel = [&](int i) { return sandbox::scene::panelAt(em::kFacesLayout, image.width, image.height, i); };
    const sandbox::scene::Panel yours = panel(0), gl = panel(1);
    int wrong = 0, pixels = 0;
    glm::ivec2 example(-1);
    for (int y = 0; y < yours.height; ++y)
        for (int x = 0; x < yours.width; ++x) {
            ++pixels;
            const glm::ivec3 off = glm::abs(graded::rgb(image, yours.x + x, yours.y + y) - graded::rgb(image, gl.x + x, gl.y + y));
            if (std::max({off.x, off.y, off.z}) <= kLevels) continue;
            if (wrong++ == 0 || (x == yours.width / 2 && y == yours.height / 2)) example = {x, y};
        }
    if (wrong <= kAllowedShare * float(pixels)) return;
    ADD_FAILURE() << "立方体贴图 The faces view: the labelled room through your cubeLookup (left) must look as through GL's "
                     "samplerCube (right), but "
                  << wrong << " of " << pixels << " pixels differ by more than " << kLevels << "/255 (e.g. "
                  << graded::pixelName(yours.x + example.x, yours.y + example.y, image.height) << ": yours "
                  << graded::str(graded::rgb(image, yours.x + example.x, yours.y + example.y)) << ", GL's "
                  << graded::str(graded::rgb(image, gl.x + example.x, gl.y + example.y))
                  << "). A face that shows in the wrong place is the face rule; a face that is mirrored or turned is "
                     "cubeFaceUv's table.\n"
                  << graded::compareWithReference(kLab, "faces");
}

GRADED_TEST(Lab06, ImageMirrorCube, 1) {
    expectViewMatchesReference("mirror_cube", "the mirror sphere and torus through your reflectDirection and cubeLookup");
}
GRADED_TEST(Lab06, ImageMirrorLatLong, 1) {
    expectViewMatchesReference("mirror_latlong", "the mirrors and the sky through your reflectDirection and latLongUv");
}
GRADED_TEST(Lab06, ImageMirrorProbe, 1) {
    expectViewMatchesReference("mirror_probe", "the probe and the mirrors through your reflectDirection and mirrorBallUv");
}
GRADED_TEST(Lab06, ImageMetal, 1) {
    expectViewMatchesReference("metal", "Blinn-Phong + ks * the environment at your reflectDirection (GL's cube map)");
}

}  // namespace public_lab06_environment_mapping
