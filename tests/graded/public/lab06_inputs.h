#pragma once
// Lab 06's GLSL inputs, shared by its public and hidden graded tests: directions (random, of any
// length, and exactly on the cube's face edges and corners), unit normals and view vectors, the
// cube faces whose every texel has a colour of its own (so a colour names its face and texel),
// and the views as the tests render them. Nothing here computes a face, (s, t), uv or r the
// student's way. Every direction and vector is in WORLD space.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "06_environment_mapping/scene.h"
#include "app/app.h"
#include "graded_random.h"
#include "harness.h"
#include "texture/texture.h"

namespace lab06 {

namespace em = environment_mapping;
using grading::GpuCase;
using grading::GpuTexture;

constexpr const char* kLab = "06_environment_mapping";
constexpr std::uint32_t kSeed = 606;
constexpr int kMaxLevel = 255;  // of an 8-bit channel
constexpr int kFaces = sandbox::CubeMap::kFaces;
inline const std::array<const char*, kFaces> kFaceNames = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// ---------------------------------------------------------------- directions

constexpr int kRandomDirections = 1024;
constexpr float kDirectionExtent = 1.0f;             // components in [-1, 1] ...
constexpr float kMinLength = 0.05f, kMaxLength = 20.0f;  // ... times a length in this range
constexpr int kEdgeDirectionsPerEdge = 6;            // random third components per face edge
constexpr float kEdgeThirdShare = 0.95f;             // the third component within this share of the tie

// A direction of any length: in0.xyz.
inline glm::vec3 directionOf(const GpuCase& c) { return glm::vec3(c.in[0]); }

// Random directions, then every axis, face edge and corner exactly (two or three components of
// equal size: the tie rule decides the face), each at several lengths.
inline std::vector<GpuCase> makeDirections() {
    graded::Random random(kSeed, graded::Random::Floats::Bits);
    std::vector<glm::vec3> d;
    for (int i = 0; i < kRandomDirections; ++i) {
        glm::vec3 p = random.point(kDirectionExtent);
        while (glm::length(p) < kMinLength) p = random.point(kDirectionExtent);
        d.push_back(p * random.logUniform(1.0f, kMaxLength));
    }
    const std::array<float, 3> kLengths = {1.0f, 0.3f, 7.0f};
    for (const float k : kLengths) {
        for (int axis = 0; axis < 3; ++axis)
            for (const float sign : {1.0f, -1.0f}) {
                glm::vec3 a(0.0f);
                a[axis] = sign * k;
                d.push_back(a);
            }
        for (int a = 0; a < 3; ++a)  // edges: |d_a| = |d_b| = k, the third smaller (or zero)
            for (int b = a + 1; b < 3; ++b) {
                const int c = 3 - a - b;
                for (int e = 0; e <= kEdgeDirectionsPerEdge; ++e)
                    for (const glm::vec2 signs : {glm::vec2(1, 1), glm::vec2(1, -1), glm::vec2(-1, 1), glm::vec2(-1, -1)}) {
                        glm::vec3 p(0.0f);
                        p[a] = signs.x * k;
                        p[b] = signs.y * k;
                        p[c] = e == 0 ? 0.0f : random.uniform(-kEdgeThirdShare, kEdgeThirdShare) * k;
                        d.push_back(p);
                    }
            }
        for (int corner = 0; corner < 8; ++corner)  // corners: all three equal
            d.push_back(k * glm::vec3(corner & 1 ? -1 : 1, corner & 2 ? -1 : 1, corner & 4 ? -1 : 1));
    }
    for (const glm::vec3 named : {glm::vec3(1, 1, 0.3f), glm::vec3(1, 1, 1), glm::vec3(-1, 0, 1)}) d.push_back(named);
    std::vector<GpuCase> cases;
    for (const glm::vec3& p : d) cases.push_back({{glm::vec4(p, 0.0f)}});
    return cases;
}

// ---------------------------------------------------------------- faces whose texels name themselves

// kIdFaceSize square faces: texel (x, y) of face f (texture.h's face convention, row 0 at the
// bottom) has the colour (x, y, kFaceLevel0 + f kFaceLevelStep) / 255, so a colour read back
// names the face and texel it came from.
constexpr int kIdFaceSize = 64;
constexpr int kFaceLevel0 = 40, kFaceLevelStep = 40;
static_assert(kIdFaceSize <= kMaxLevel + 1, "x and y must fit a channel");

struct Texel {
    int face = -1, x = -1, y = -1;  // face -1: the colour is no texel of the faces
    bool operator==(const Texel& o) const { return face == o.face && x == o.x && y == o.y; }
};
inline std::array<sandbox::Image, kFaces> makeIdFaces() {
    std::array<sandbox::Image, kFaces> faces;
    for (int f = 0; f < kFaces; ++f) {
        faces[size_t(f)] = sandbox::Image(kIdFaceSize, kIdFaceSize);
        for (int y = 0; y < kIdFaceSize; ++y)
            for (int x = 0; x < kIdFaceSize; ++x) {
                const std::size_t at = (std::size_t(y) * kIdFaceSize + std::size_t(x)) * 4;
                auto& p = faces[size_t(f)].pixels;
                p[at] = std::uint8_t(x), p[at + 1] = std::uint8_t(y), p[at + 2] = std::uint8_t(kFaceLevel0 + f * kFaceLevelStep);
                p[at + 3] = std::uint8_t(kMaxLevel);
            }
    }
    return faces;
}
inline Texel texelOf(const glm::vec4& colour) {
    if (!std::isfinite(colour.x + colour.y + colour.z)) return {};
    const glm::ivec3 l(glm::round(glm::vec3(colour) * float(kMaxLevel)));
    const int f = (l.z - kFaceLevel0) / kFaceLevelStep;
    if (l.z < kFaceLevel0 || (l.z - kFaceLevel0) % kFaceLevelStep || f >= kFaces || l.x >= kIdFaceSize || l.y >= kIdFaceSize ||
        l.x < 0 || l.y < 0)
        return {};
    return {f, l.x, l.y};
}
inline std::string str(const Texel& t) {
    if (t.face < 0) return "a colour that is no texel of the faces";
    return std::string("face ") + kFaceNames[size_t(t.face)] + " texel (" + std::to_string(t.x) + ", " + std::to_string(t.y) +
           ") (s = " + grading::str((float(t.x) + 0.5f) / kIdFaceSize) +
           ", t = " + grading::str(1.0f - (float(t.y) + 0.5f) / kIdFaceSize) + ")";
}
constexpr const char* kFaceArraySampler = "uFaces";
constexpr const char* kCubeSampler = "uCube";

// What the cube-lookup test saw, for the hidden diagnosis: each direction, the texel the
// student's cubeLookup read and the one GL's samplerCube read.
struct CubeLookupSeen {
    std::vector<GpuCase> cases;
    std::vector<Texel> yours, gl;
};

// ---------------------------------------------------------------- unit normals and view vectors

constexpr int kReflectCases = 1024;
// A case: in0.xyz = n, in1.xyz = v, both unit (scene.h: v from the surface towards the camera),
// n . v of either sign (the silhouette, and a normal that faces away).
inline std::vector<GpuCase> makeReflectCases() {
    graded::Random random(kSeed + 1, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    for (int i = 0; i < kReflectCases; ++i) cases.push_back({{glm::vec4(random.unit(), 0.0f), glm::vec4(random.unit(), 0.0f)}});
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)})  // straight back, grazing
        for (const glm::vec3 v : {n, glm::vec3(n.y, n.z, n.x), -n})
            cases.push_back({{glm::vec4(n, 0.0f), glm::vec4(v, 0.0f)}});
    return cases;
}
inline glm::vec3 normalOf(const GpuCase& c) { return glm::vec3(c.in[0]); }
inline glm::vec3 viewOf(const GpuCase& c) { return glm::vec3(c.in[1]); }

struct GlslSeen {  // what a function test saw: its cases and the student's results
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
};

// ---------------------------------------------------------------- views

// Every view the GLSL depends on, rendered together (renderViews: one set-up of the lab per
// process, most of a render's time), at one size with square single panels.
inline const sandbox::RenderSettings kViews{256, 256};
inline const std::vector<std::string> kViewsTogether = {"mirror_cube", "mirror_latlong", "mirror_probe", "faces", "metal"};

inline sandbox::Image labView(const std::string& view, grading::Shaders which) {
    grading::renderViews(kLab, kViewsTogether, which, kViews);
    return grading::renderView(kLab, view, which, kViews);
}
inline sandbox::Image studentView(const std::string& view) { return labView(view, grading::Shaders::Student); }

}  // namespace lab06
