// Lab 05 — 纹理映射 Texture mapping, the GLSL part's hidden graded tests (22 of its 60 points):
// textureKd and bilinear against a C++ oracle of the GL spec's GL_LINEAR (GL 3.3 core, 3.8.11:
// i0 = floor(u W - 0.5), alpha = frac(u W - 0.5), GL_REPEAT: i mod W), perspectiveVarying and
// perspectiveCorrect against their formulas, and the bake view's baked texels against
// ka Ia + kd I / r^2 max(0, n·l) at the sphere point under each texel (ks = 0). This file also
// names the likely mistake behind a failure of the public tests (public/lab05_texture_mapping.cpp,
// 38 points; their diagnoses, grading/diagnosis.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "05_texture_mapping/scene.h"
#include "blinn_phong_oracle.h"
#include "diagnosis.h"
#include "function_check.h"
#include "geometry/mesh.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab05_inputs.h"
#include "public/lab05_views.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab05_texture_mapping {

namespace {

using namespace grading;
using namespace lab05;
using graded::expectOk;

// ---------------------------------------------------------------- the GL spec's filtering, in C++

enum class Wrap {
    Repeat,           // GL_REPEAT: i mod size, into 0..size-1
    Clamp,            // clamp(i, 0, size - 1): GL_CLAMP_TO_EDGE's, not the texture's
    IntegerModulo,    // GLSL's i % size, undefined for a negative i: llvmpipe takes i as unsigned,
                      // (2^32 + i) % size, a texel of the texture but the wrong one
};
glm::vec4 fetch(const sandbox::Image& image, glm::ivec2 texel, Wrap wrap) {
    const glm::ivec2 size(image.width, image.height);
    for (int a = 0; a < 2; ++a) {
        int& i = texel[a];
        if (wrap == Wrap::Repeat) i = ((i % size[a]) + size[a]) % size[a];
        else if (wrap == Wrap::Clamp) i = std::clamp(i, 0, size[a] - 1);
        else i = int(std::uint32_t(i) % std::uint32_t(size[a]));
    }
    if (!image.contains(texel.x, texel.y)) return glm::vec4(0.0f);
    return glm::vec4(image.at(texel.x, texel.y)) / float(kMaxLevel);
}

// GL_LINEAR, and the ways it is usually got wrong.
struct Filter {
    float halfTexel = 0.5f;  // st = uv * size - halfTexel: measured from the texel centres
    glm::bvec2 swapped{false};  // per axis: the weight 1 - f on the far texel
    Wrap wrap = Wrap::Repeat;
};
glm::vec4 bilinearOf(const sandbox::Image& image, glm::vec2 uv, const Filter& filter = {}) {
    const glm::vec2 st = uv * glm::vec2(image.width, image.height) - filter.halfTexel;
    const glm::vec2 i0 = glm::floor(st);
    glm::vec2 f = st - i0;
    f = glm::mix(f, 1.0f - f, glm::vec2(filter.swapped));
    const glm::ivec2 a(i0), b = a + 1;
    const auto t = [&](int x, int y) { return fetch(image, {x, y}, filter.wrap); };
    return glm::mix(glm::mix(t(a.x, a.y), t(b.x, a.y), f.x), glm::mix(t(a.x, b.y), t(b.x, b.y), f.x), f.y);
}
// GL_NEAREST: the texel that contains uv.
glm::vec4 nearestOf(const sandbox::Image& image, glm::vec2 uv) {
    return fetch(image, glm::ivec2(glm::floor(uv * glm::vec2(image.width, image.height))), Wrap::Repeat);
}
glm::vec2 flippedV(glm::vec2 uv) { return {uv.x, 1.0f - uv.y}; }

// Exact texels (k/255) blended in float: the GPU and this oracle agree to float rounding.
constexpr float kExact = 1e-4f;
// GL's own GL_LINEAR on llvmpipe (8-bit weights) against the exact formula: see the public file.
constexpr float kGlLinearTolerance = 3.0f / float(kMaxLevel);

// ---------------------------------------------------------------- likely mistakes of the texture functions

// A typical wrong lookup at a case (its texture and uv), RGBA.
struct TextureSuspect {
    std::string mistake;
    std::function<glm::vec4(const sandbox::Image&, glm::vec2)> lookup;
};
float largestDifference(const glm::vec4& a, const glm::vec4& b, int channels) {
    float most = 0.0f;
    for (int c = 0; c < channels; ++c) most = std::max(most, std::abs(a[c] - b[c]));
    return std::isfinite(most) ? most : INFINITY;
}
// Of the suspects that explain at least graded::kExplainedShare of the cases the oracle
// (GL_LINEAR, within `tolerance`) rejects, the one that explains the most; "" when none does.
std::string likelyTextureMistake(const TextureSeen& seen, const std::vector<TextureSuspect>& suspects, int channels,
                                 float tolerance) {
    std::vector<size_t> wrong;
    for (size_t i = 0; i < seen.cases.size(); ++i) {
        const sandbox::Image& image = seen.textures[textureOf(seen.cases[i])].image;
        if (!(largestDifference(bilinearOf(image, uvOf(seen.cases[i])), seen.got[i], channels) <= tolerance))
            wrong.push_back(i);
    }
    std::string likely;
    size_t best = 0;
    for (const TextureSuspect& s : suspects) {
        size_t explained = 0;
        for (const size_t i : wrong) {
            const sandbox::Image& image = seen.textures[textureOf(seen.cases[i])].image;
            explained += largestDifference(s.lookup(image, uvOf(seen.cases[i])), seen.got[i], channels) <= tolerance;
        }
        if (!wrong.empty() && explained > best && explained >= graded::kExplainedShare * float(wrong.size()))
            best = explained, likely = s.mistake;
    }
    return likely;
}

const std::string kVFlipped =
    "v flipped (1 - v): uv (0, 0) is the texture's BOTTOM-left texel, as the image was uploaded (row 0 first); "
    "flipping v reads the texture upside down.";
const std::vector<TextureSuspect> kTextureKdSuspects = {
    {"textureKd returns uv as a colour, the starter's TODO: return texture(albedo, uv).rgb.",
     [](const sandbox::Image&, glm::vec2 uv) { return glm::vec4(uv, 0.0f, 0.0f); }},
    {"the nearest texel (texelFetch at floor(uv * size)) instead of texture(): texture() filters as the sampler "
     "says (GL_LINEAR here, trilinear in the lab), texelFetch never does.",
     nearestOf},
    {kVFlipped, [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, flippedV(uv)); }},
};
// (in x, in y or both: one mistake)
const std::string kSwapped =
    "the weights swapped: f belongs to the far texel (i0 + 1), 1 - f to the near one: mix(t00, t10, f.x) = "
    "t00 (1 - f.x) + t10 f.x, and the same in y.";
const std::vector<TextureSuspect> kBilinearSuspects = {
    {"the nearest texel (GL_NEAREST, the starter's): bilinear() blends the FOUR texels around uv.", nearestOf},
    {"no half-texel offset: st = uv * size, not uv * size - 0.5. The texels' CENTRES are at i + 0.5, so the image "
     "shifts by half a texel (at a texel's centre you blend it half with its neighbour).",
     [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, uv, {0.0f, {false, false}, Wrap::Repeat}); }},
    {kSwapped,
     [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, uv, {0.5f, {true, true}, Wrap::Repeat}); }},
    {kSwapped,
     [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, uv, {0.5f, {true, false}, Wrap::Repeat}); }},
    {kSwapped,
     [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, uv, {0.5f, {false, true}, Wrap::Repeat}); }},
    {"the indices clamped to the edge instead of wrapped: GL_REPEAT takes i mod size, so texel -1 is the last one "
     "and uv outside [0, 1] repeats the texture.",
     [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, uv, {0.5f, {false, false}, Wrap::Clamp}); }},
    {"% on negative indices: in GLSL i % n is undefined for a negative i (this GPU reads another texel). Use the "
     "float mod(), positive for negative numbers: ivec2(mod(i, size)).",
     [](const sandbox::Image& image, glm::vec2 uv) {
         return bilinearOf(image, uv, {0.5f, {false, false}, Wrap::IntegerModulo});
     }},
    {kVFlipped, [](const sandbox::Image& image, glm::vec2 uv) { return bilinearOf(image, flippedV(uv)); }},
};

// The student's `call` on the textures of the public tests, against the GL spec's GL_LINEAR in
// C++, within `tolerance`, `channels` of the result compared.
void expectMatchesSpec(const std::string& function, const std::function<std::string(const std::string&)>& call,
                       int channels, float tolerance, const std::vector<TextureSuspect>& suspects,
                       const std::string& hint) {
    auto [textures, cases] = makeTextureCases();
    TextureSeen seen{std::move(textures), std::move(cases), {}};
    seen.got = graded::runStudent({tmap::kTextureMappingFile}, perTexture(seen.textures.size(), call), seen.cases,
                                  seen.textures);
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < seen.cases.size(); ++i) {
        const glm::vec4 want = bilinearOf(seen.textures[textureOf(seen.cases[i])].image, uvOf(seen.cases[i]));
        if (!(largestDifference(want, seen.got[i], channels) <= tolerance) && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    const GpuCase& c = seen.cases[shown];
    const sandbox::Image& image = seen.textures[textureOf(c)].image;
    const glm::vec2 st = uvOf(c) * glm::vec2(image.width, image.height) - 0.5f;
    std::string message = function + " is wrong for " + std::to_string(wrong) + " of " +
                          std::to_string(seen.cases.size()) + " texture coordinates. For example uv = (" +
                          str(uvOf(c).x) + ", " + str(uvOf(c).y) + ") on a " + std::to_string(image.width) + " x " +
                          std::to_string(image.height) + " texture (GL_REPEAT; st = uv * size - 0.5 = (" + str(st.x) +
                          ", " + str(st.y) + ")): expected " + str(bilinearOf(image, uvOf(c))) + ", yours " +
                          str(seen.got[shown]) + ".";
    const std::string likely = likelyTextureMistake(seen, suspects, channels, tolerance);
    if (!likely.empty()) message += "\nLikely mistake: " + likely;
    ADD_FAILURE() << message << "\n" << hint;
}

// ---------------------------------------------------------------- likely mistakes of perspective correction

// What a wrong pair of perspectiveVarying and perspectiveCorrect gives a point: uv from the
// corners' uv and w blended with its screen weights phi.
using Interpolation = std::function<glm::vec2(const std::array<glm::vec2, 3>& uv, const glm::vec3& w, const glm::vec3& phi)>;
glm::vec2 blended(const std::array<glm::vec2, 3>& uv, const glm::vec3& weights) {
    return weights.x * uv[0] + weights.y * uv[1] + weights.z * uv[2];
}
struct PerspectiveSuspect {
    std::string mistake;
    Interpolation uv;
};
const std::string kAffine =
    "uv interpolated on the screen (affine, the starters' vec3(uv, 1.0) and .xy): the screen's weights are not the "
    "world's, so the texture bends along the triangles' edges. Pass (uv / w, 1 / w) and divide.";
const std::string kNotDivided =
    "uv / w not divided by the interpolated 1 / w: perspectiveCorrect must return interpolated.xy / interpolated.z, "
    "or uv shrinks towards the far end (it is still divided by w).";
const std::string kWNotInverted =
    "w passed instead of 1 / w: perspectiveVarying(uv, w) = (uv / w, 1 / w); what is linear on the screen is 1 / w "
    "(the depth's reciprocal), not w.";
const std::string kDividedTwice =
    "divided by 1 / w twice (or by its square): the blended uv / w over the blended 1 / w is uv already.";
const std::vector<PerspectiveSuspect> kPerspectiveSuspects = {
    {kAffine, [](const auto& uv, const auto&, const glm::vec3& phi) { return blended(uv, phi); }},
    {kNotDivided,
     [](const auto& uv, const glm::vec3& w, const glm::vec3& phi) {
         return phi.x * uv[0] / w.x + phi.y * uv[1] / w.y + phi.z * uv[2] / w.z;
     }},
    {kWNotInverted,
     [](const auto& uv, const glm::vec3& w, const glm::vec3& phi) {
         const glm::vec2 q = phi.x * uv[0] / w.x + phi.y * uv[1] / w.y + phi.z * uv[2] / w.z;
         return q / glm::dot(phi, w);
     }},
    {kDividedTwice,
     [](const auto& uv, const glm::vec3& w, const glm::vec3& phi) {
         const glm::vec2 q = phi.x * uv[0] / w.x + phi.y * uv[1] / w.y + phi.z * uv[2] / w.z;
         const float s = glm::dot(phi, 1.0f / w);
         return q / (s * s);
     }},
};

// ---------------------------------------------------------------- the perspective view, pixel by pixel

// The floor's triangles on the screen of one panel: each corner's pixel position and clip w,
// so each pixel's screen weights, for the suspects above.
struct ScreenTriangle {
    std::array<glm::vec2, 3> pixel;  // panel pixels (screen space), row 0 at the bottom
    glm::vec3 w;                     // clip-space w of each corner
    std::array<glm::vec2, 3> uv;     // texture space
};
std::vector<ScreenTriangle> floorOnScreen(const sandbox::scene::Panel& panel) {
    const glm::mat4 toClip = sandbox::scene::fittedProjection(sandbox::scene::kLens, panel.aspect()) *
                             sandbox::OrbitCamera(tmap::kFloorEye, tmap::kFloorTarget, sandbox::scene::kLens).view();
    constexpr std::array<std::array<int, 3>, 2> kTriangles = {{{0, 1, 2}, {0, 2, 3}}};  // scene.h
    std::vector<ScreenTriangle> triangles;
    for (const auto& corners : kTriangles) {
        ScreenTriangle t;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = tmap::kFloorCorners[size_t(corners[size_t(k)])];
            const glm::vec4 clip = toClip * glm::vec4(p, 1.0f);
            const glm::vec2 ndc = glm::vec2(clip) / clip.w;
            t.pixel[size_t(k)] = (ndc * 0.5f + 0.5f) * glm::vec2(panel.width, panel.height);
            t.w[k] = clip.w;
            t.uv[size_t(k)] = tmap::floorUv(p);
        }
        triangles.push_back(t);
    }
    return triangles;
}
// 2D barycentric weights of p in the triangle (a, b, c): signed areas.
glm::vec3 weightsIn(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
    const float area = cross(b - a, c - a);
    return glm::vec3(cross(b - p, c - p), cross(c - p, a - p), cross(a - p, b - p)) / area;
}
constexpr float kInsideSlack = -1e-4f;  // a pixel on the shared diagonal is in both

// ---------------------------------------------------------------- the bake view

// The sphere point under a texel of the baked texture: the kBakeTessellation sphere's triangle
// that covers the texel centre in TEXTURE space, its corners interpolated with the centre's
// weights there (the normal re-normalised).
struct BakedPoint {
    glm::vec3 position, normal;  // world space
    float edgeTexels;            // how far the centre is from the triangle's nearest edge, in texels
};
class BakedSphere {
public:
    BakedSphere()
        : mesh_(sandbox::makeUVSphere(sandbox::scene::kSphere.radius, tmap::kBakeTessellation.segments,
                                      tmap::kBakeTessellation.rings)),
          cells_(size_t(kColumns * kRows)) {
        for (size_t t = 0; t + 2 < mesh_.indices.size(); t += 3) {  // each triangle in the cells its box touches
            const std::array<glm::vec2, 3> c = corners(t);
            const glm::ivec2 lo = cellOf(glm::min(c[0], glm::min(c[1], c[2])));
            const glm::ivec2 hi = cellOf(glm::max(c[0], glm::max(c[1], c[2])));
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) cells_[size_t(y * kColumns + x)].push_back(t);
        }
    }
    std::optional<BakedPoint> under(int x, int y) const {
        const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);  // in texels
        const glm::ivec2 cell = cellOf(centre);
        for (const size_t t : cells_[size_t(cell.y * kColumns + cell.x)]) {
            const std::array<glm::vec2, 3> corner = corners(t);
            const glm::vec3 phi = weightsIn(centre, corner[0], corner[1], corner[2]);
            if (!std::isfinite(phi.x) || std::min({phi.x, phi.y, phi.z}) < 0.0f) continue;
            float edge = INFINITY;  // weight k times the corner's height over the opposite edge
            for (int k = 0; k < 3; ++k) {
                const glm::vec2 a = corner[size_t((k + 1) % 3)], b = corner[size_t((k + 2) % 3)];
                const glm::vec2 along = glm::normalize(b - a), toCorner = corner[size_t(k)] - a;
                edge = std::min(edge, phi[k] * std::abs(toCorner.x * along.y - toCorner.y * along.x));
            }
            const auto at = [&](const std::vector<glm::vec3>& v) {
                return oracle::barycentric(v[mesh_.indices[t]], v[mesh_.indices[t + 1]], v[mesh_.indices[t + 2]], phi);
            };
            return BakedPoint{at(mesh_.positions), oracle::renormalised(at(mesh_.normals)), edge};
        }
        return std::nullopt;
    }

private:
    static constexpr int kCellTexels = 16;
    static constexpr int kColumns = tmap::kBakeWidth / kCellTexels, kRows = tmap::kBakeHeight / kCellTexels;
    std::array<glm::vec2, 3> corners(size_t t) const {
        const glm::vec2 size(tmap::kBakeWidth, tmap::kBakeHeight);
        return {mesh_.uvs[mesh_.indices[t]] * size, mesh_.uvs[mesh_.indices[t + 1]] * size,
                mesh_.uvs[mesh_.indices[t + 2]] * size};
    }
    static glm::ivec2 cellOf(glm::vec2 texels) {
        return glm::clamp(glm::ivec2(glm::floor(texels / float(kCellTexels))), glm::ivec2(0), glm::ivec2(kColumns - 1, kRows - 1));
    }
    sandbox::MeshData mesh_;
    std::vector<std::vector<size_t>> cells_;  // the triangles that may cover each cell
};

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab05, TextureKdIsTheTexture, TextureSeen, seen) {
    return likelyTextureMistake(seen, kTextureKdSuspects, 3, kGlLinearTolerance);
}
GRADED_DIAGNOSIS(Lab05, BilinearMatchesGlLinear, TextureSeen, seen) {
    return likelyTextureMistake(seen, kBilinearSuspects, 4, kExact);
}
GRADED_DIAGNOSIS(Lab05, PerspectiveIsWorldLinear, PerspectiveSeen, seen) {
    constexpr float kSuspectTolerance = 1e-3f;  // relative to max(1, |uv|)
    size_t wrong = 0;
    std::vector<size_t> explained(kPerspectiveSuspects.size(), 0);
    for (size_t i = 0; i < seen.points.size(); ++i) {
        const PerspectivePoint& p = seen.points[i];
        const auto near = [&](glm::vec2 want) {
            return glm::length(glm::vec2(seen.got[i]) - want) <= kSuspectTolerance * std::max(1.0f, glm::length(want));
        };
        if (near(p.uvInTheWorld())) continue;
        ++wrong;
        for (size_t s = 0; s < kPerspectiveSuspects.size(); ++s) explained[s] += near(kPerspectiveSuspects[s].uv(p.uv, p.w, p.screen));
    }
    const auto best = std::max_element(explained.begin(), explained.end());
    if (wrong == 0 || *best < graded::kExplainedShare * float(wrong)) return "";
    return kPerspectiveSuspects[size_t(best - explained.begin())].mistake;
}
GRADED_DIAGNOSIS(Lab05, PerspectiveViewIsPerspectiveCorrect, FloorSeen, seen) {
    constexpr int kSuspectLevels = 3;
    const sandbox::scene::Panel panel =
        sandbox::scene::panelAt(tmap::kPerspectiveLayout, kViews.width, kViews.height, kYourPanel);
    const std::vector<ScreenTriangle> triangles = floorOnScreen(panel);
    std::vector<size_t> explained(kPerspectiveSuspects.size(), 0);
    for (size_t i = 0; i < seen.wrong.size(); ++i) {
        const glm::vec2 centre(float(seen.wrong[i].x) + 0.5f, float(seen.wrong[i].y) + 0.5f);
        for (const ScreenTriangle& t : triangles) {
            const glm::vec3 phi = weightsIn(centre, t.pixel[0], t.pixel[1], t.pixel[2]);
            if (std::min({phi.x, phi.y, phi.z}) < kInsideSlack) continue;
            for (size_t s = 0; s < kPerspectiveSuspects.size(); ++s) {
                const glm::vec2 c = glm::clamp(kPerspectiveSuspects[s].uv(t.uv, t.w, phi) / tmap::kFloorTiles, 0.0f, 1.0f);
                const glm::ivec3 off = glm::abs(seen.yours[i] - glm::ivec3(glm::round(glm::vec3(c, 0.0f) * float(kMaxLevel))));
                explained[s] += std::max({off.x, off.y, off.z}) <= kSuspectLevels;
            }
            break;
        }
    }
    const auto best = std::max_element(explained.begin(), explained.end());
    if (seen.wrong.empty() || *best < graded::kExplainedShare * float(seen.wrong.size())) return "";
    return kPerspectiveSuspects[size_t(best - explained.begin())].mistake;
}

// ---------------------------------------------------------------- the formulas

GRADED_TEST(Lab05, TextureKdMatchesFormula, 4) {
    expectMatchesSpec(
        "textureKd", [](const std::string& s) { return "vec4(textureKd(" + s + ", uv), 0.0)"; }, 3, kGlLinearTolerance,
        kTextureKdSuspects,
        "textureKd(albedo, uv) = texture(albedo, uv).rgb: with GL_LINEAR and GL_REPEAT, the four texels nearest uv "
        "(measured from the texel centres, st = uv * size - 0.5), blended bilinearly.");
}

GRADED_TEST(Lab05, BilinearMatchesFormula, 7) {
    expectMatchesSpec(
        "bilinear", [](const std::string& s) { return "bilinear(" + s + ", uv)"; }, 4, kExact, kBilinearSuspects,
        "双线性插值: st = uv * size - 0.5, i0 = floor(st), f = st - i0; t_ab = texelFetch(image, ivec2(mod(i0 + (a, b), "
        "size)), 0); bilinear = lerp(lerp(t00, t10, f.x), lerp(t01, t11, f.x), f.y).");
}

GRADED_TEST(Lab05, PerspectiveVaryingMatchesFormula, 3) {
    graded::Random random(kSeed + 3, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    for (int i = 0; i < kPerspectiveCases; ++i)
        cases.push_back({{glm::vec4(random.uniform(-kUvExtent, kUvExtent), random.uniform(-kUvExtent, kUvExtent),
                                    random.logUniform(kMinW, kMaxW), 0.0f)}});
    const auto uv = [](const GpuCase& c) { return glm::vec2(c.in[0]); };
    const auto w = [](const GpuCase& c) { return c.in[0].z; };
    const auto got = graded::runStudent({tmap::kTextureMappingFile}, "result = vec4(perspectiveVarying(in0.xy, in0.z), 0.0);", cases);
    // Each component over what it divides, (u, v, 1): 1 / w for all three.
    const FunctionCheck check = withPlot(
        {"perspectiveVarying", [&](const GpuCase& c) { return glm::vec4(uv(c) / w(c), 1.0f / w(c), 0.0f); },
         [&](const GpuCase& c) { return "uv = (" + str(uv(c).x) + ", " + str(uv(c).y) + "), w = " + str(w(c)); },
         "perspectiveVarying(uv, w) = vec3(uv / w, 1 / w): what the rasteriser may interpolate on the screen "
         "(noperspective) is linear there only divided by w."},
        {"w", "yours ÷ (u, v, 1)", "each component; 1 / w when right", sameInEveryChannel(w),
         channelOver([&](const GpuCase& c) { return glm::vec3(uv(c), 1.0f); }), kRgbChannels, AxisScale::Log,
         AxisScale::Log});
    expectOk(graded::matchesOracleOrSuspect(
        check,
        {{kAffine, [&](const GpuCase& c) { return glm::vec3(uv(c), 1.0f); }},
         {kWNotInverted, [&](const GpuCase& c) { return glm::vec3(uv(c) / w(c), w(c)); }},
         {"uv * w and w: the projection DIVIDES by w, so uv / w and 1 / w are what is linear on the screen.",
          [&](const GpuCase& c) { return glm::vec3(uv(c) * w(c), w(c)); }}},
        cases, got, graded::MostOf::WrongResults));
}

GRADED_TEST(Lab05, PerspectiveCorrectMatchesFormula, 3) {
    graded::Random random(kSeed + 4, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    for (int i = 0; i < kPerspectiveCases; ++i) {
        const float inverseW = 1.0f / random.logUniform(kMinW, kMaxW);
        const glm::vec2 uv(random.uniform(-kUvExtent, kUvExtent), random.uniform(-kUvExtent, kUvExtent));
        cases.push_back({{glm::vec4(uv * inverseW, inverseW, 0.0f)}});
    }
    const auto q = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const auto got = graded::runStudent({tmap::kTextureMappingFile}, "result = vec4(perspectiveCorrect(in0.xyz), 0.0, 0.0);", cases);
    // uv over the interpolated uv / w: w, the inverse of the interpolated 1 / w.
    const FunctionCheck check = withPlot(
        {"perspectiveCorrect", [&](const GpuCase& c) { return glm::vec4(glm::vec2(q(c)) / q(c).z, 0.0f, 0.0f); },
         [&](const GpuCase& c) { return "the interpolated (uv / w, 1 / w) = " + str(q(c)); },
         "perspectiveCorrect(interpolated) = interpolated.xy / interpolated.z: the blended uv / w over the blended "
         "1 / w."},
        {"the interpolated 1 / w", "yours ÷ the interpolated uv / w", "each component; w when right",
         sameInEveryChannel([&](const GpuCase& c) { return q(c).z; }), channelOver(q), {0, 1}, AxisScale::Log,
         AxisScale::Log});
    expectOk(graded::matchesOracleOrSuspect(
        check,
        {{kNotDivided, [&](const GpuCase& c) { return glm::vec3(glm::vec2(q(c)), 0.0f); }},
         {kDividedTwice, [&](const GpuCase& c) { return glm::vec3(glm::vec2(q(c)) / (q(c).z * q(c).z), 0.0f); }},
         {"multiplied by the interpolated 1 / w instead of divided by it.",
          [&](const GpuCase& c) { return glm::vec3(glm::vec2(q(c)) * q(c).z, 0.0f); }}},
        cases, got, graded::MostOf::WrongResults));
}

// ---------------------------------------------------------------- baking

GRADED_TEST(Lab05, BakedTexelsMatchFormula, 5) {
    // The bake view as ImageBake renders it (ks = 0: ambient and diffuse): its left panel shows the baked texture
    // kBakeMinification times smaller, so each pixel centre falls halfway between two texels
    // each way (f = 0.5) and GL_LINEAR shows the mean of those four texels.
    constexpr int kProbeStep = 1;            // every pixel of the panel
    constexpr float kEdgeTexels = 0.5f;      // each texel's centre this far inside its triangle at least
    constexpr glm::vec2 kProbeUvMin{0.02f, 0.1f}, kProbeUvMax{0.98f, 0.9f};  // away from the seam and poles
    constexpr int kBakeLevels = 1;           // 8-bit texels, their mean rounded to 8 bits
    constexpr size_t kLeastProbes = 2000;
    const sandbox::Image image = studentView("bake");
    const sandbox::scene::Panel panel = sandbox::scene::panelAt(tmap::kBakeLayout, image.width, image.height, 0);
    // Where the panel letterboxes the texture (textured_draw.h's letterbox).
    const glm::ivec2 shown(tmap::kBakeWidth / kBakeMinification, tmap::kBakeHeight / kBakeMinification);
    const glm::ivec2 at(panel.x + (panel.width - shown.x) / 2, panel.y + (panel.height - shown.y) / 2);
    ASSERT_EQ(panel.width, shown.x) << "grader: the baked texture's panel is not kBakeMinification times smaller";
    const BakedSphere sphere;
    const sandbox::scene::Lighting& l = sandbox::scene::kDefaultLighting;
    const oracle::Material material{l.material.ka, l.material.kd, glm::vec3(0.0f), l.material.p};  // --set ks=0
    // A texel's 8-bit colour: ambient and diffuse at the point under it.
    const auto texel = [&](int x, int y) -> std::optional<glm::ivec3> {
        const std::optional<BakedPoint> p = sphere.under(x, y);
        if (!p || p->edgeTexels < kEdgeTexels) return std::nullopt;
        const glm::vec3 L = oracle::blinnPhong(material, {l.light.position, l.light.intensity}, l.ambientIntensity,
                                               p->position, p->normal, sandbox::scene::kSphereEye);
        return glm::ivec3(glm::round(glm::clamp(L, 0.0f, 1.0f) * float(kMaxLevel)));
    };
    size_t probes = 0, wrong = 0;
    std::string example;
    int worst = kBakeLevels;
    for (int py = 0; py < shown.y; py += kProbeStep)
        for (int px = 0; px < shown.x; px += kProbeStep) {
            const glm::vec2 uv((float(px) + 0.5f) / float(shown.x), (float(py) + 0.5f) / float(shown.y));
            if (glm::any(glm::lessThan(uv, kProbeUvMin)) || glm::any(glm::greaterThan(uv, kProbeUvMax))) continue;
            const glm::ivec2 first = kBakeMinification * glm::ivec2(px, py) + kBakeMinification / 2 - 1;
            glm::vec3 sum(0.0f);
            bool all = true;
            for (int k = 0; k < 4 && all; ++k) {
                const std::optional<glm::ivec3> t = texel(first.x + k % 2, first.y + k / 2);
                all = t.has_value();
                if (all) sum += glm::vec3(*t);
            }
            if (!all) continue;
            ++probes;
            const glm::ivec3 want(glm::round(sum / 4.0f)), yours = graded::rgb(image, at.x + px, at.y + py);
            const glm::ivec3 difference = glm::abs(yours - want);
            const int off = std::max({difference.x, difference.y, difference.z});
            if (off <= kBakeLevels) continue;
            ++wrong;
            if (off > worst) {
                worst = off;
                example = "uv (" + str(uv.x) + ", " + str(uv.y) + "), texels (" + std::to_string(first.x) + ".." +
                          std::to_string(first.x + 1) + ", " + std::to_string(first.y) + ".." +
                          std::to_string(first.y + 1) + "): expected their mean " + graded::str(want) + ", yours " +
                          graded::str(yours);
            }
        }
    ASSERT_GE(probes, kLeastProbes) << "grader: too few pixels of the baked texture to probe";
    if (wrong)
        ADD_FAILURE() << "将着色结果绘制到纹理中 Baking: with ks = 0 each texel of the baked texture must hold "
                         "ka Ia + kd (I / r^2) max(0, n·l) at the sphere point under it; the bake view's left panel shows "
                         "the texture (your textureKd of it, bilinear, a quarter of its size). "
                      << wrong << " of " << probes << " probe pixels differ by more than " << kBakeLevels
                      << "/255; the most at " << example << ". textureKd must read the texture at uv as it is (no 1 - v).";
}

}  // namespace hidden_lab05_texture_mapping
