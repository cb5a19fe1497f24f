#pragma once
// Lab 05's GLSL inputs, shared by its public and hidden graded tests: the test textures (odd
// sizes, random texels, GL_REPEAT, no mipmaps), texture coordinates inside and outside [0, 1],
// and the triangles of the perspective test, built from the WORLD-space weights their uv must
// come from. Nothing here filters a texture or interpolates uv the student's way.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "05_texture_mapping/scene.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"

namespace lab05 {

namespace tmap = texture_mapping;
using grading::GpuCase;
using grading::GpuTexture;
using grading::TexelFilter;

constexpr const char* kLab = "05_texture_mapping";
constexpr std::uint32_t kSeed = 505;

// ---------------------------------------------------------------- test textures and uv

// Odd sizes, one side 1 and non-square ones: a W x H texture with W != H catches u and v
// swapped, an odd W a wrap written for powers of two.
inline const std::array<glm::ivec2, 5> kTextureSizes = {{{5, 3}, {7, 9}, {1, 4}, {16, 8}, {3, 11}}};
constexpr int kCasesPerTexture = 256;  // 4 rows of the harness's 64
// uv of a case: inside [0, 1] for a share of them, else in [kMinUv, kMaxUv], negative
// included, where GL_REPEAT wraps.
constexpr float kInsideShare = 0.5f;
constexpr float kMinUv = -2.5f, kMaxUv = 3.5f;
constexpr int kMaxLevel = 255;  // of an 8-bit channel

inline std::string samplerName(size_t texture) { return "uTexture" + std::to_string(texture); }

// One texture per kTextureSizes, every channel (alpha too) a random level.
inline std::vector<GpuTexture> makeTextures(graded::Random& random, TexelFilter filter) {
    return graded::randomTextures(random, {kTextureSizes.begin(), kTextureSizes.end()}, samplerName, filter);
}

// A case: in0 = (u, v, the texture's index, 0).
inline std::vector<GpuCase> makeUvCases(graded::Random& random, size_t textures) {
    std::vector<GpuCase> cases;
    for (size_t t = 0; t < textures; ++t)
        for (int i = 0; i < kCasesPerTexture; ++i) {
            const bool inside = random.chance(kInsideShare);
            const float lo = inside ? 0.0f : kMinUv, hi = inside ? 1.0f : kMaxUv;
            cases.push_back({{glm::vec4(random.uniform(lo, hi), random.uniform(lo, hi), float(t), 0.0f)}});
        }
    return cases;
}
inline glm::vec2 uvOf(const GpuCase& c) { return glm::vec2(c.in[0]); }  // texture space
inline size_t textureOf(const GpuCase& c) { return size_t(c.in[0].z); }

// A GLSL body that sets result = call(the case's sampler) at uv, e.g.
// perTexture(n, [](auto& s) { return "bilinear(" + s + ", uv)"; }).
inline std::string perTexture(size_t textures, const std::function<std::string(const std::string&)>& call) {
    std::string body = "vec2 uv = in0.xy;\n    int k = int(in0.z);\n    ";
    for (size_t t = 0; t < textures; ++t)
        body += (t ? " else " : "") + std::string("if (k == ") + std::to_string(t) + ") result = " +
                call(samplerName(t)) + ";";
    return body;
}

// The textures (GL_LINEAR) and the cases of every texture test: the public ones against GL's
// texture(), the hidden ones against the GL spec's formula.
struct TextureCases {
    std::vector<GpuTexture> textures;
    std::vector<GpuCase> cases;
};
inline TextureCases makeTextureCases() {
    graded::Random texels(kSeed, graded::Random::Floats::Bits), uvs(kSeed + 1, graded::Random::Floats::Bits);
    TextureCases c{makeTextures(texels, TexelFilter::Linear), {}};
    c.cases = makeUvCases(uvs, c.textures.size());
    return c;
}

// What a texture test saw, for the hidden diagnoses (grading/diagnosis.h).
struct TextureSeen {
    std::vector<GpuTexture> textures;
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
};

// ---------------------------------------------------------------- perspective-correct interpolation

// A point of a triangle seen in perspective: the corners' uv and clip-space w, the point's
// weights in the WORLD (b: the triangle's own barycentric weights, what uv is linear in) and
// on the SCREEN (phi: what the rasteriser interpolates with). Clip space is linear in the
// world (clip = sum_i b_i clip_i) and the screen is clip.xy / clip.w, so
// phi_i = b_i w_i / sum_j b_j w_j. The uv the point must get is sum_i b_i uv_i.
struct PerspectivePoint {
    std::array<glm::vec2, 3> uv;  // the corners', texture space
    glm::vec3 w;                  // the corners' clip-space w (view-space depth, -z)
    glm::vec3 world, screen;      // the point's barycentric weights in the world and on the screen
    glm::vec2 uvInTheWorld() const { return world.x * uv[0] + world.y * uv[1] + world.z * uv[2]; }
};
constexpr int kPerspectiveCases = 1024;
constexpr float kMinW = 0.1f, kMaxW = 100.0f;  // the lab's near and far planes (scene::kLens)
constexpr float kUvExtent = 8.0f;              // uv of a corner in [-extent, extent]: a floor's tiles

inline std::vector<PerspectivePoint> makePerspectivePoints(graded::Random& random) {
    std::vector<PerspectivePoint> points;
    while (int(points.size()) < kPerspectiveCases) {
        PerspectivePoint p;
        for (glm::vec2& uv : p.uv) uv = {random.uniform(-kUvExtent, kUvExtent), random.uniform(-kUvExtent, kUvExtent)};
        p.w = {random.logUniform(kMinW, kMaxW), random.logUniform(kMinW, kMaxW), random.logUniform(kMinW, kMaxW)};
        p.world = {random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f)};
        p.world /= p.world.x + p.world.y + p.world.z;
        const glm::vec3 projected = p.world * p.w;
        p.screen = projected / (projected.x + projected.y + projected.z);
        points.push_back(p);
    }
    return points;
}
// A case: in_k = (uv_k, w_k, phi_k) for corner k.
inline GpuCase encode(const PerspectivePoint& p) {
    GpuCase c;
    for (int k = 0; k < 3; ++k) c.in[size_t(k)] = glm::vec4(p.uv[size_t(k)], p.w[k], p.screen[k]);
    return c;
}
// The rasteriser's part, in GLSL: each corner's perspectiveVarying, blended with the screen
// weights (a `noperspective` varying), then perspectiveCorrect.
constexpr const char* kPerspectiveBody =
    "vec3 blended = in0.w * perspectiveVarying(in0.xy, in0.z) + in1.w * perspectiveVarying(in1.xy, in1.z)"
    " + in2.w * perspectiveVarying(in2.xy, in2.z);\n"
    "    result = vec4(perspectiveCorrect(blended), 0.0, 0.0);";

struct PerspectiveSeen {
    std::vector<PerspectivePoint> points;
    std::vector<glm::vec4> got;
};

}  // namespace lab05
