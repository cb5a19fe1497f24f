#pragma once
// Lab 07's GLSL inputs, shared by its public and hidden graded tests: test height maps (random
// texels, small non-square sizes, GL_REPEAT, no mipmaps), texture coordinates inside texels,
// tangent frames built from the answer (an orthonormal T0, B0, N0 and a handedness w, handed to
// the student as a normal of any length and a tangent leaning out of the tangent plane),
// colours of tangent-space normals, moves of displacement, the views as the tests render them,
// and where the wall's and the limb's pixels are (scene.h). Nothing here takes a difference,
// builds a frame or decodes a normal the student's way.
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "07_bump_mapping/scene.h"
#include "app/app.h"
#include "camera/camera.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "image/image.h"
#include "scene/camera_uniforms.h"
#include "scene/panels.h"

namespace lab07 {

namespace bm = bump_mapping;
using grading::GpuCase;
using grading::GpuTexture;
using grading::TexelFilter;

constexpr const char* kLab = "07_bump_mapping";
constexpr std::uint32_t kSeed = 707;
constexpr int kMaxLevel = 255;  // of an 8-bit channel

// ---------------------------------------------------------------- height maps and uv

// Non-square (w != h catches 1/w and 1/h swapped), odd and tiny (the last column is soon
// reached), no side 1 (there the next texel is the texel itself).
inline const std::array<glm::ivec2, 4> kHeightSizes = {{{7, 5}, {16, 4}, {3, 10}, {64, 32}}};
constexpr int kCasesPerHeightMap = 256;  // 4 rows of the harness's 64
// uv inside a texel, this share of a texel away from its edges, so that with GL_NEAREST
// u + 1/w is exactly in the next texel whatever the rounding.
constexpr float kInsideTexelMargin = 0.25f;
// Repetitions of the map left and right of [0, 1]: the lab's surfaces run past 1 (scene.h).
constexpr int kMostRepetitions = 2;
// kh and kn of a case, log-uniform, neither near 1, so that leaving one out shows.
constexpr float kLeastKh = 2.0f, kMostKh = 64.0f;
constexpr float kLeastKn = 0.005f, kMostKn = 0.5f;

inline std::string heightSampler(size_t map) { return "uHeight" + std::to_string(map); }

// One map per kHeightSizes, every channel (not only red) a random level.
inline std::vector<GpuTexture> makeHeightMaps(graded::Random& random, TexelFilter filter) {
    return graded::randomTextures(random, {kHeightSizes.begin(), kHeightSizes.end()}, heightSampler, filter);
}

// The layout of a height case: in0 = (u, v, the map's index, 0), in1 = (kh, kn, 0, 0).
inline glm::vec2 uvOf(const GpuCase& c) { return glm::vec2(c.in[0]); }  // texture space
inline size_t mapOf(const GpuCase& c) { return size_t(c.in[0].z); }
inline float khOf(const GpuCase& c) { return c.in[1].x; }
inline float knOf(const GpuCase& c) { return c.in[1].y; }

// A point inside texel (x, y) of a w x h map, in one of the repetitions around [0, 1].
inline glm::vec2 insideTexel(graded::Random& random, glm::ivec2 texel, glm::ivec2 size) {
    const glm::vec2 within(random.uniform(kInsideTexelMargin, 1.0f - kInsideTexelMargin),
                           random.uniform(kInsideTexelMargin, 1.0f - kInsideTexelMargin));
    const glm::vec2 repetition(float(random.index(2 * kMostRepetitions + 1) - kMostRepetitions),
                               float(random.index(2 * kMostRepetitions + 1) - kMostRepetitions));
    return repetition + (glm::vec2(texel) + within) / glm::vec2(size);
}

// Per map: every texel of the last column and of the last row (where the step wraps to the
// first), then random texels, kCasesPerHeightMap in all; kh and kn random.
inline std::vector<GpuCase> makeHeightCases(graded::Random& random) {
    std::vector<GpuCase> cases;
    for (size_t m = 0; m < kHeightSizes.size(); ++m) {
        const glm::ivec2 size = kHeightSizes[m];
        std::vector<glm::ivec2> texels;
        for (int y = 0; y < size.y; ++y) texels.push_back({size.x - 1, y});
        for (int x = 0; x + 1 < size.x; ++x) texels.push_back({x, size.y - 1});
        while (int(texels.size()) < kCasesPerHeightMap) texels.push_back({random.index(size.x), random.index(size.y)});
        for (const glm::ivec2 texel : texels) {
            const glm::vec2 uv = insideTexel(random, texel, size);
            cases.push_back(
                {{glm::vec4(uv, float(m), 0.0f),
                  glm::vec4(random.logUniform(kLeastKh, kMostKh), random.logUniform(kLeastKn, kMostKn), 0.0f, 0.0f)}});
        }
    }
    return cases;
}

// A GLSL body that sets result = call(the case's sampler), call a vec4 expression of it.
template <class Call>
std::string perHeightMap(size_t maps, const Call& call) {
    std::string body = "int k = int(in0.z);\n    ";
    for (size_t m = 0; m < maps; ++m)
        body += (m ? " else " : "") + std::string("if (k == ") + std::to_string(m) +
                ") result = " + call(heightSampler(m)) + ";";
    return body;
}
// heightDifferences of a height case; bumpNormal of a height case with a frame (putFrame).
inline std::string heightDifferencesBody(size_t maps) {
    return perHeightMap(maps, [](const std::string& s) {
        return "vec4(heightDifferences(" + s + ", in0.xy, in1.x, in1.y), 0.0, 0.0)";
    });
}
inline std::string bumpNormalBody(size_t maps) {
    return perHeightMap(maps, [](const std::string& s) {
        return "vec4(bumpNormal(" + s + ", in0.xy, in1.x, in1.y, in2.xyz, in3), 0.0)";
    });
}

// GL_NEAREST maps and height cases from a seed: uv inside texels, so the heights read are exact.
struct HeightCases {
    std::vector<GpuTexture> maps;
    std::vector<GpuCase> cases;
};
inline HeightCases makeNearestHeightCases(std::uint32_t seed) {
    graded::Random texels(seed, graded::Random::Floats::Bits), uvs(seed + 1, graded::Random::Floats::Bits);
    HeightCases c{makeHeightMaps(texels, TexelFilter::Nearest), {}};
    c.cases = makeHeightCases(uvs);
    return c;
}

// The height of texel (x, y) of a map, GL_REPEAT: its red channel in [0, 1].
inline float texelHeight(const sandbox::Image& map, int x, int y) {
    x = ((x % map.width) + map.width) % map.width;
    y = ((y % map.height) + map.height) % map.height;
    return float(map.at(x, y).r) / float(kMaxLevel);
}
// The texel of a w x h map that uv is inside (GL_NEAREST, GL_REPEAT).
inline glm::ivec2 texelOf(glm::vec2 uv, glm::ivec2 size) {
    const glm::ivec2 i(glm::floor(uv * glm::vec2(size)));
    return ((i % size) + size) % size;
}

// ---------------------------------------------------------------- tangent frames

// An orthonormal frame in WORLD space, as the answer: N0 the unit normal, T0 the unit tangent
// (along +u) in the tangent plane, B0 = w cross(N0, T0) (+v), and how the student gets it: the
// interpolated normal (N0 at any length) and tangent (xyz = a T0 + lean a N0, out of the
// tangent plane; w the handedness, -1 where the texture is mirrored).
struct Frame {
    glm::vec3 t, b, n;
    glm::vec3 normal;
    glm::vec4 tangent;
};
constexpr float kLeastLength = 0.2f, kMostLength = 5.0f;  // of the normal and the tangent
constexpr float kMostLean = 1.5f;                         // the tangent up to atan(1.5), 56 degrees, out of the plane
inline Frame makeFrame(graded::Random& random) {
    Frame f;
    f.n = random.unit();
    f.t = random.perpendicular(f.n);
    const float w = random.chance(0.5f) ? 1.0f : -1.0f;
    f.b = w * glm::cross(f.n, f.t);
    f.normal = f.n * random.logUniform(kLeastLength, kMostLength);
    const float a = random.logUniform(kLeastLength, kMostLength);
    f.tangent = glm::vec4(a * f.t + random.uniform(-kMostLean, kMostLean) * a * f.n, w);
    return f;
}
// The layout of a frame in a case: in2 = (normal, any), in3 = tangent.
inline void putFrame(GpuCase& c, const Frame& f) {
    c.in[2] = glm::vec4(f.normal, c.in[2].w);
    c.in[3] = f.tangent;
}
inline glm::vec3 normalOf(const GpuCase& c) { return glm::vec3(c.in[2]); }
inline glm::vec4 tangentOf(const GpuCase& c) { return c.in[3]; }

constexpr int kFrames = 1024;
inline const std::array<const char*, 3> kColumnNames = {"T", "B", "N"};
// A frame case asks for one column (in2.w = 0, 1, 2: T, B, N): each frame three times.
inline int columnOf(const GpuCase& c) { return int(c.in[2].w); }

// ---------------------------------------------------------------- normal-map colours

// Colours as a normal map stores them, c = n_t * 0.5 + 0.5 in 8 bits, and blends of a few
// (what a mipmapped or bilinear lookup returns: 2 c - 1 shorter than 1), never near grey.
constexpr int kStoredColours = 768, kBlendedColours = 256;
constexpr int kMostBlended = 4;       // colours averaged into one
constexpr float kBlendSpread = 0.8f;  // how far the blended normals are apart
constexpr float kLeastDecodedLength = 0.2f;
inline glm::vec3 stored(const glm::vec3& tangentSpaceNormal) {
    return glm::round((tangentSpaceNormal * 0.5f + 0.5f) * float(kMaxLevel)) / float(kMaxLevel);
}
// A case: in0 = (c, 0).
inline std::vector<GpuCase> makeColourCases(graded::Random& random) {
    std::vector<GpuCase> cases;
    for (int i = 0; i < kStoredColours; ++i) cases.push_back({{glm::vec4(stored(random.unit()), 0.0f)}});
    while (int(cases.size()) < kStoredColours + kBlendedColours) {
        const glm::vec3 centre = random.unit();
        const int count = 2 + random.index(kMostBlended - 1);
        glm::vec3 sum(0.0f);
        for (int k = 0; k < count; ++k) sum += stored(glm::normalize(centre + kBlendSpread * random.unit()));
        const glm::vec3 c = sum / float(count);
        if (glm::length(2.0f * c - 1.0f) >= kLeastDecodedLength) cases.push_back({{glm::vec4(c, 0.0f)}});
    }
    return cases;
}
inline glm::vec3 colourOf(const GpuCase& c) { return glm::vec3(c.in[0]); }

// ---------------------------------------------------------------- displacement

constexpr int kDisplacements = 1024;
constexpr float kPositionExtent = 3.0f;                    // world units
constexpr float kLeastNormal = 0.1f, kMostNormal = 10.0f;  // the normal's length
constexpr float kMostDisplacementKn = 2.0f;
constexpr float kFlatShare = 0.05f;  // cases at height 0 (mortar): nothing moves
// A case: in0 = (p, h), in1 = (normal, kn), WORLD space.
inline std::vector<GpuCase> makeDisplacementCases(graded::Random& random) {
    std::vector<GpuCase> cases;
    for (int i = 0; i < kDisplacements; ++i) {
        const float h = random.chance(kFlatShare) ? 0.0f : random.uniform(0.0f, 1.0f);
        cases.push_back({{glm::vec4(random.point(kPositionExtent), h),
                          glm::vec4(random.unit() * random.logUniform(kLeastNormal, kMostNormal),
                                    random.logUniform(kLeastKn, kMostDisplacementKn))}});
    }
    return cases;
}
inline glm::vec3 positionOf(const GpuCase& c) { return glm::vec3(c.in[0]); }
inline float heightOf(const GpuCase& c) { return c.in[0].w; }
inline glm::vec3 displacementNormalOf(const GpuCase& c) { return glm::vec3(c.in[1]); }
inline float displacementKnOf(const GpuCase& c) { return c.in[1].w; }

// What a function test saw, for the hidden diagnoses: its cases, maps and the student's results.
struct GlslSeen {
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
    std::vector<GpuTexture> maps;
};

// ---------------------------------------------------------------- views

// Every view the GLSL changes, rendered together (renderViews: one set-up of the lab per
// process, most of a render's time), at one size, small because the report writes each image
// test's three PNGs: square two-panel views, the wall's bevels about two pixels wide, the
// displaced limb's bricks eight pixels high.
inline const sandbox::RenderSettings kViews{384, 192};
inline const std::vector<std::string> kViewsTogether = {"bump",         "normals",    "normal_map",
                                                        "displacement", "silhouette", "strength"};

inline sandbox::Image labView(const std::string& view, grading::Shaders which) {
    grading::renderViews(kLab, kViewsTogether, which, kViews);
    return grading::renderView(kLab, view, which, kViews);
}
inline sandbox::Image studentView(const std::string& view) { return labView(view, grading::Shaders::Student); }

// How a panel's camera sees the world: a world point's pixel, and the ray through a pixel's centre.
class PanelCamera {
public:
    PanelCamera(const sandbox::scene::Panel& panel, const sandbox::OrbitCamera& camera)
        : panel_(panel),
          eye_(camera.eye()),
          toClip_(sandbox::scene::fittedProjection(camera.lens(), panel.aspect()) * camera.view()),
          toWorld_(glm::inverse(toClip_)) {}

    // The pixel of the image (row 0 at the bottom) that shows the world point p.
    glm::ivec2 pixelOf(const glm::vec3& p) const {
        const glm::vec4 clip = toClip_ * glm::vec4(p, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return glm::ivec2(glm::floor((ndc * 0.5f + 0.5f) * glm::vec2(panel_.width, panel_.height))) +
               glm::ivec2(panel_.x, panel_.y);
    }
    // Whether the ray from the eye through the centre of panel pixel (x, y) meets the sphere
    // of `radius` around `centre`.
    bool rayMeets(int x, int y, const glm::vec3& centre, float radius) const {
        const glm::vec2 ndc{2.0f * (float(x) + 0.5f) / float(panel_.width) - 1.0f,
                            2.0f * (float(y) + 0.5f) / float(panel_.height) - 1.0f};
        const glm::vec4 farPoint = toWorld_ * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 dir = glm::normalize(glm::vec3(farPoint) / farPoint.w - eye_);
        const glm::vec3 oc = eye_ - centre;
        const float b = glm::dot(oc, dir);
        return b * b - (glm::dot(oc, oc) - radius * radius) >= 0.0f;
    }

private:
    sandbox::scene::Panel panel_;
    glm::vec3 eye_;
    glm::mat4 toClip_, toWorld_;
};

// ---------------------------------------------------------------- the wall (scene.h, bump_inputs.cpp)

// The wall's halves: the left one's u grows along +x, the right one's along -x (mirrored,
// tangent w = -1); v grows along +y on both, u in [0, 1] on each half, v in [0, kWallTiles].
enum class WallHalf { Left, Right };
inline glm::vec3 wallPoint(glm::vec2 uv, WallHalf half) {
    const float x = half == WallHalf::Left ? bm::kTileWorldSize * (uv.x - 1.0f) : bm::kTileWorldSize * (1.0f - uv.x);
    return {x, bm::kTileWorldSize * (uv.y - bm::kWallTiles / 2.0f), 0.0f};
}

// What the mortar test saw, for the hidden diagnosis: per kind of mortar line, of how many
// pairs of bevels beside one the bevel facing away from the light was the darker one.
enum class MortarLine { VerticalLeftHalf, VerticalRightHalf, HorizontalLeftHalf, HorizontalRightHalf };
constexpr int kMortarLines = 4;
inline const std::array<const char*, kMortarLines> kMortarLineNames = {
    "vertical lines, left half", "vertical lines, right half (mirrored u)", "horizontal lines, left half",
    "horizontal lines, right half (mirrored u)"};
struct MortarSeen {
    std::array<int, kMortarLines> pairs{}, darkAway{}, darkTowards{};  // darkTowards: the lit side darker
};

}  // namespace lab07
