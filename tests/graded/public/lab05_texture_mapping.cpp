// Lab 05 — 纹理映射 Texture mapping, the GLSL part's public graded tests (38 of its 60 points).
// textureKd and bilinear on the GPU against GL's own texture(), on test textures of odd sizes
// at uv inside and outside [0, 1]: GL is the oracle. perspectiveVarying and perspectiveCorrect
// together on triangles built from the world-space weights their uv must come from; the
// perspective view's uv, pixel by pixel, against the floor ray-cast through each pixel's
// centre (public/lab05_views.h); the baked sphere against the live one (ambient and diffuse do
// not depend on the viewer); every view against the reference render. The C++ oracles of
// the formulas, and naming the likely mistake behind a failure here (diagnosis.h), are hidden
// (lab05_texture_mapping.cpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "05_texture_mapping/scene.h"
#include "diagnosis.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab05_inputs.h"
#include "public/lab05_views.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/panels.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab05_texture_mapping {

namespace {

using namespace grading;
using namespace lab05;
using graded::expectOk;

// llvmpipe's GL_LINEAR weighs the texels with 8 bits of the fraction (a weight is off by up
// to 1/256, so each of the two lerps by up to 1/256 of the texels' difference): 2 levels, and
// one for its 8-bit result. A bilinear() that is right by the formula is within it; the mistakes are
// off by a good share of a texel's difference at most uv.
constexpr float kGlLinearTolerance = 3.0f / float(kMaxLevel);
// textureKd calls texture() as GL's own lookup does: the same value.
constexpr float kSameLookup = 1e-6f;

std::string levels(const glm::vec4& c, int channels) {
    std::string s = "(";
    for (int i = 0; i < channels; ++i) s += (i ? ", " : "") + std::to_string(int(std::lround(c[i] * kMaxLevel)));
    return s + ")/255";
}

// The student's `call` at every case against GL's texture() at the same uv, `channels` of
// them (rgb, or rgba), within `tolerance`; the hidden diagnosis names the likely mistake.
using Call = std::function<std::string(const std::string& sampler)>;  // a vec4 expression of uv
void expectMatchesGl(const std::string& function, const Call& call, int channels, float tolerance,
                     const std::string& hint) {
    const auto [textures, cases] = makeTextureCases();
    const auto yours = graded::runStudent({tmap::kTextureMappingFile}, perTexture(textures.size(), call), cases, textures);
    const auto gl = graded::runStudent({}, perTexture(textures.size(), [](const std::string& s) {
        return "texture(" + s + ", uv)";
    }), cases, textures);
    int wrong = 0;
    size_t shown = 0;
    float worst = -1.0f;
    for (size_t i = 0; i < cases.size(); ++i) {
        float off = finite(yours[i]) ? 0.0f : INFINITY;
        for (int c = 0; c < channels; ++c) off = std::max(off, std::abs(yours[i][c] - gl[i][c]));
        if (!(off <= tolerance)) {
            ++wrong;
            if (off > worst) worst = off, shown = i;
        }
    }
    if (wrong == 0) return;
    const GpuCase& c = cases[shown];
    const glm::ivec2 size = kTextureSizes[textureOf(c)];
    std::string message = function + " differs from GL's texture() for " + std::to_string(wrong) + " of " +
                          std::to_string(cases.size()) + " texture coordinates. The most at uv = (" +
                          str(uvOf(c).x) + ", " + str(uvOf(c).y) + ") on a " + std::to_string(size.x) + " x " +
                          std::to_string(size.y) + " texture (" +
                          (textures[0].filter == TexelFilter::Linear ? "GL_LINEAR" : "GL_NEAREST") +
                          ", GL_REPEAT): texture() gives " + levels(gl[shown], channels) + ", yours " +
                          (finite(yours[shown]) ? levels(yours[shown], channels) : str(yours[shown])) + ".";
    const std::string likely = diagnosis(TextureSeen{textures, cases, yours});
    if (!likely.empty()) message += "\nLikely mistake: " + likely;
    ADD_FAILURE() << message << "\n" << hint;
}

// A view against the reference, both rendered as lab05_views.h says.
void expectViewMatchesReference(const std::string& view, const std::string& whatItShows) {
    const sandbox::Image expected = labView(view, Shaders::Reference), yours = labView(view, Shaders::Student);
    expectOk(imagesMatch(view, expected, yours), "\nThe " + view + " view shows " + whatItShows + ".");
}

}  // namespace

// ---------------------------------------------------------------- kd from the texture

GRADED_TEST(Lab05, TextureKdIsTheTexture, 5) {
    expectMatchesGl("textureKd", [](const std::string& s) { return "vec4(textureKd(" + s + ", uv), 0.0)"; }, 3,
                    kSameLookup,
                    "纹理映射 Texture mapping: 物体表面每一个点都对应纹理上的一个点 — kd at the shading point is the "
                    "texture's colour at its uv, textureKd(albedo, uv) = texture(albedo, uv).rgb: GL filters "
                    "(here GL_LINEAR) and wraps (GL_REPEAT) as the texture says. uv (0, 0) is the image's bottom-left "
                    "texel: no 1 - v.");
}

// ---------------------------------------------------------------- bilinear interpolation by hand

GRADED_TEST(Lab05, BilinearMatchesGlLinear, 8) {
    expectMatchesGl("bilinear", [](const std::string& s) { return "bilinear(" + s + ", uv)"; }, 4, kGlLinearTolerance,
                    "双线性插值 Bilinear interpolation: what GL_LINEAR does, from the four texels nearest uv. Measure "
                    "from the texel CENTRES, st = uv * size - 0.5; the four texels are floor(st) + (0 or 1, 0 or 1), "
                    "weighted by f = st - floor(st) towards +x and +y: lerp(lerp(t00, t10, f.x), lerp(t01, t11, f.x), "
                    "f.y). GL_REPEAT wraps every index into 0..size-1, negative ones too: mod(i, size), not %.");
}

// ---------------------------------------------------------------- perspective-correct interpolation

GRADED_TEST(Lab05, PerspectiveIsWorldLinear, 5) {
    // uv is linear in the WORLD: a point with world weights b has uv = sum b_i uv_i. The
    // rasteriser gives its SCREEN weights phi_i = b_i w_i / sum b_j w_j; blending
    // perspectiveVarying with them and then perspectiveCorrect must give that uv back.
    constexpr float kUvTolerance = 1e-4f;  // relative to max(1, |uv|): float rounding of uv / w and 1 / w
    graded::Random random(kSeed + 2, graded::Random::Floats::Bits);
    const std::vector<PerspectivePoint> points = makePerspectivePoints(random);
    std::vector<GpuCase> cases;
    for (const PerspectivePoint& p : points) cases.push_back(encode(p));
    const auto got = graded::runStudent({tmap::kTextureMappingFile}, kPerspectiveBody, cases);
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::vec2 want = points[i].uvInTheWorld(), yours(got[i]);
        const float scale = std::max(1.0f, glm::length(want));
        const bool close = finite(got[i]) && glm::length(yours - want) <= kUvTolerance * scale;
        if (!close && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    const PerspectivePoint& p = points[shown];
    std::string message = "perspective-correct interpolation (透视校正插值) is wrong at " + std::to_string(wrong) + " of " +
                          std::to_string(points.size()) + " points. For example a triangle with uv " +
                          str(glm::vec3(p.uv[0], 0.0f)) + ", " + str(glm::vec3(p.uv[1], 0.0f)) + ", " +
                          str(glm::vec3(p.uv[2], 0.0f)) + " (z = 0 shown) at clip-space w " + str(p.w) +
                          ", and a point with world weights " + str(p.world) + " (screen weights " + str(p.screen) +
                          "): its uv is sum b_i uv_i = (" + str(p.uvInTheWorld().x) + ", " +
                          str(p.uvInTheWorld().y) + "), yours (" + str(got[shown].x) + ", " + str(got[shown].y) + ").";
    const std::string likely = diagnosis(PerspectiveSeen{points, got});
    if (!likely.empty()) message += "\nLikely mistake: " + likely;
    ADD_FAILURE() << message
                  << "\nThe screen's weights are not the world's: what is linear on the screen is uv / w and 1 / w. "
                     "perspectiveVarying(uv, w) = (uv / w, 1 / w), blended by the rasteriser, and perspectiveCorrect "
                     "divides the blended uv / w by the blended 1 / w.";
}

GRADED_TEST(Lab05, PerspectiveViewIsPerspectiveCorrect, 7) {
    constexpr int kProbeStep = 2;        // every other pixel of the panel
    constexpr int kUvLevels = 1;         // 8-bit colour of uv / tiles, rounded
    constexpr size_t kLeastProbes = 1000;
    // Along the triangles' shared diagonal, away from its ends, the affine panel's squares bend.
    constexpr float kDiagonalBand = 0.3f;        // world units from the diagonal
    constexpr float kDiagonalEndShare = 0.2f;    // of its length, left out at each end
    constexpr int kBendLevels = 6;               // how far the affine uv is off there, at least
    constexpr float kBentShare = 0.5f;           // ... at this share of those pixels
    const sandbox::Image image = studentView("perspective");
    const auto panel = [&](int i) { return sandbox::scene::panelAt(tmap::kPerspectiveLayout, image.width, image.height, i); };
    const FloorView floor(panel(kYourPanel));
    const std::vector<FloorPixel> probes = floor.interior(kProbeStep);
    ASSERT_GE(probes.size(), kLeastProbes) << "grader: too few pixels of the perspective view show the floor";
    const auto pixel = [&](int i, const FloorPixel& f) {
        const sandbox::scene::Panel p = panel(i);
        return graded::rgb(image, p.x + f.x, p.y + f.y);
    };

    // The lecture's claim, first: interpolated on the screen, the texture bends along the diagonal.
    const glm::vec3 from = tmap::kFloorCorners[0], to = tmap::kFloorCorners[2];
    int nearDiagonal = 0, bent = 0;
    for (const FloorPixel& f : probes) {
        const glm::vec3 d = to - from;
        const float t = glm::dot(f.point - from, d) / glm::dot(d, d);
        const float distance = glm::length(f.point - (from + t * d));
        if (distance > kDiagonalBand || t < kDiagonalEndShare || t > 1.0f - kDiagonalEndShare) continue;
        ++nearDiagonal;
        const glm::ivec3 off = glm::abs(pixel(kAffinePanel, f) - uvColourLevels(f.point));
        bent += std::max(off.x, off.y) >= kBendLevels;
    }
    ASSERT_GT(nearDiagonal, 0) << "grader: no probe pixel near the floor's diagonal";
    ASSERT_GE(bent, kBentShare * float(nearDiagonal))
        << "grader: the affine (left) panel does not bend along the diagonal (" << bent << " of " << nearDiagonal
        << " pixels off by " << kBendLevels << " levels or more)";

    FloorSeen seen;
    for (const FloorPixel& f : probes) {
        const glm::ivec3 off = glm::abs(pixel(kYourPanel, f) - uvColourLevels(f.point));
        if (std::max({off.x, off.y, off.z}) <= kUvLevels) continue;
        seen.wrong.push_back(f);
        seen.yours.push_back(pixel(kYourPanel, f));
        seen.affine.push_back(pixel(kAffinePanel, f));
    }
    if (seen.wrong.empty()) return;
    // The example: the pixel that is off the most.
    size_t e = 0;
    int most = -1;
    for (size_t i = 0; i < seen.wrong.size(); ++i) {
        const glm::ivec3 off = glm::abs(seen.yours[i] - uvColourLevels(seen.wrong[i].point));
        if (std::max({off.x, off.y, off.z}) > most) most = std::max({off.x, off.y, off.z}), e = i;
    }
    const FloorPixel& f = seen.wrong[e];
    const glm::vec2 uv = tmap::floorUv(f.point);
    std::string message =
        "透视校正插值 Perspective-correct interpolation: in the perspective view with --set uv_colours=true, the right "
        "panel (your perspectiveCorrect(perspectiveVarying(...))) must show the floor's true uv / tiles as (red, "
        "green). " + std::to_string(seen.wrong.size()) + " of its " + std::to_string(probes.size()) +
        " probe pixels differ by more than " + std::to_string(kUvLevels) + "/255. The most at " +
        graded::pixelName(panel(kYourPanel).x + f.x, panel(kYourPanel).y + f.y, image.height) + ", which shows the floor at world (" +
        str(f.point.x) + ", 0, " + str(f.point.z) + "), uv (" + str(uv.x) + ", " + str(uv.y) + "): expected " +
        graded::str(uvColourLevels(f.point)) + ", yours " + graded::str(seen.yours[e]) + " (the affine panel " +
        graded::str(seen.affine[e]) + ").";
    const std::string likely = diagnosis(seen);
    if (!likely.empty()) message += "\nLikely mistake: " + likely;
    ADD_FAILURE() << message << "\n" << graded::compareWithReference(kLab, "perspective --set uv_colours=true");
}

// ---------------------------------------------------------------- baking

GRADED_TEST(Lab05, BakedDiffuseIsLive, 3) {
    // The views have ks = 0 (public/lab05_views.h): ambient and diffuse alone, which do not
    // depend on the viewer, so the sphere wearing the texture baked for the default camera (the
    // middle panel, your textureKd of it) must look as the live shading (right) from the same camera.
    constexpr int kLiveLevels = 2;  // 8-bit texels blended bilinearly, and the live pixel rounded
    constexpr size_t kLeastPixels = 1000;
    const sandbox::Image image = studentView("bake");
    const auto panel = [&](int i) { return sandbox::scene::panelAt(tmap::kBakeLayout, image.width, image.height, i); };
    const sandbox::scene::Panel baked = panel(1), live = panel(2);
    const glm::ivec3 background(glm::round(sandbox::scene::kClearColour * float(kMaxLevel)));
    const auto sphereAround = [&](const sandbox::scene::Panel& p, int x, int y) {  // the 3x3 pixels around
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (graded::rgb(image, p.x + x + dx, p.y + y + dy) == background) return false;
        return true;
    };
    size_t pixels = 0, wrong = 0;
    int most = kLiveLevels;
    std::string example;
    for (int y = 1; y + 1 < baked.height; ++y)
        for (int x = 1; x + 1 < baked.width; ++x) {
            if (!sphereAround(live, x, y)) continue;
            ++pixels;
            const glm::ivec3 b = graded::rgb(image, baked.x + x, baked.y + y), l = graded::rgb(image, live.x + x, live.y + y);
            const glm::ivec3 off = glm::abs(b - l);
            if (std::max({off.x, off.y, off.z}) <= kLiveLevels) continue;
            ++wrong;
            if (std::max({off.x, off.y, off.z}) > most) {
                most = std::max({off.x, off.y, off.z});
                example = graded::pixelName(baked.x + x, baked.y + y, image.height) + ": baked " + graded::str(b) +
                          ", live " + graded::str(l) + " (at " + graded::pixelName(live.x + x, live.y + y, image.height) +
                          ")";
            }
        }
    ASSERT_GE(pixels, kLeastPixels) << "grader: the bake view's live panel shows too little of the sphere";
    if (wrong)
        ADD_FAILURE() << "将着色结果绘制到纹理中 Baking: ambient and diffuse do not depend on the viewer, so with ks = 0 the "
                         "sphere wearing the baked texture (the bake view's middle panel) must look as the live "
                         "Blinn-Phong (right), seen from the same camera. "
                      << wrong << " of " << pixels << " pixels of the sphere differ by more than " << kLiveLevels
                      << "/255, the most at " << example
                      << ". The middle panel reads the baked texture with your textureKd at the sphere's uv: no 1 - v. "
                         "(In ./sandbox check the texture is baked with your own barycentric() and interpolate(), the "
                         "lab's C++ part: their tests say whether they are right.)"
                      << "\n" << graded::compareWithReference(kLab, "bake --set ks=0");
}

// ---------------------------------------------------------------- every view against the reference

GRADED_TEST(Lab05, ImageSpaces, 2) {
    expectViewMatchesReference("spaces", "the Earth on a sphere from two cameras (your textureKd) and the texture "
                                         "itself with the mesh's uv layout over it");
}
GRADED_TEST(Lab05, ImageTextured, 2) {
    expectViewMatchesReference("textured", "Blinn-Phong with kd = textureKd(texture, uv) and ka = kd: the Earth, and "
                                           "the checkered vase");
}
GRADED_TEST(Lab05, ImagePerspective, 2) {
    expectViewMatchesReference("perspective", "the floor's uv as a colour (--set uv_colours=true): interpolated on "
                                              "the screen (left, bent along the diagonal) and your perspective-correct "
                                              "uv (right)");
}
GRADED_TEST(Lab05, ImageFiltering, 2) {
    expectViewMatchesReference("filtering", "a magnified 8 x 8 letter F: GL_NEAREST | your bilinear() | GL_LINEAR; a "
                                            "minified floor without and with mipmaps, and which mip level is sampled");
}
GRADED_TEST(Lab05, ImageBake, 2) {
    expectViewMatchesReference("bake", "the shading baked into a texture (shown by your textureKd), the sphere "
                                       "wearing it, and the live shading");
}

}  // namespace public_lab05_texture_mapping
