// Lab 07 — 凹凸贴图 Bump mapping, the GLSL part's public graded tests (37 of its 60 points).
// Each function on the GPU by the properties that define it: heightDifferences against the
// texels of random height maps (GL_NEAREST, uv inside texels: u + 1/w is the next texel, the
// first one past the last column); tangentSpaceNormal and bumpNormal perpendicular to the
// bumped surface's slopes; tangentFrame against frames built from the answer; decodeNormal
// along 2c - 1; displacedPosition along the normal by kn h. Then the lecture's claims on the
// views (no strength is flat shading; the mortar is dark on the side away from the light;
// displacement moves the outline, bump mapping does not) and every view the GLSL changes
// against the reference. The C++ oracles of the formulas, and the likely mistake behind a
// failure here (diagnosis.h), are hidden (lab07_bump_glsl.cpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "07_bump_mapping/scene.h"
#include "camera/camera.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab07_inputs.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab07_bump_mapping {

namespace {

using namespace grading;
using namespace lab07;
using graded::expectOk;

const std::string kFile = bm::kBumpFile;
// Unit vectors and their dot products, to float rounding on the GPU.
constexpr float kUnitTolerance = 1e-4f;

std::string likelyLine(const std::string& likely) { return likely.empty() ? "" : "\nLikely mistake: " + likely; }

// How many of `count` cases `broken` finds wrong ("" when right, else why), the first of them and why.
struct Verdict {
    int wrong = 0;
    size_t shown = 0;
    std::string why;
};
Verdict judge(size_t count, const std::function<std::string(size_t)>& broken) {
    Verdict v;
    for (size_t i = 0; i < count; ++i) {
        const std::string why = broken(i);
        if (!why.empty() && v.wrong++ == 0) v.shown = i, v.why = why;
    }
    return v;
}

// "" when v is a unit vector, else why not.
std::string notUnit(const glm::vec3& v, const std::string& name) {
    if (!finite(glm::vec4(v, 0.0f))) return name + " is not a number";
    const float length = glm::length(v);
    if (std::abs(length - 1.0f) > kUnitTolerance) return "|" + name + "| = " + str(length) + ", not 1";
    return "";
}
// "" when n is perpendicular to the slope s (to float rounding), else why not.
std::string notPerpendicular(const glm::vec3& n, const glm::vec3& s, const std::string& slope) {
    const float d = glm::dot(n, s);
    if (std::abs(d) <= kUnitTolerance * glm::length(s)) return "";
    return "n . " + slope + " = " + str(d) + ": not perpendicular to the bumped surface's slope " + slope;
}

// The texels of a nearest case: the one uv is inside and its neighbours towards +u and +v (wrapping).
struct TexelSteps {
    glm::ivec2 texel, size;
    float h, hu, hv;  // heights: here, one texel along +u, one along +v
    bool wraps;       // the last column or row: the next texel is the first
};
TexelSteps stepsOf(const GpuCase& c, const std::vector<GpuTexture>& maps) {
    const sandbox::Image& map = maps[mapOf(c)].image;
    TexelSteps s;
    s.size = {map.width, map.height};
    s.texel = texelOf(uvOf(c), s.size);
    s.h = texelHeight(map, s.texel.x, s.texel.y);
    s.hu = texelHeight(map, s.texel.x + 1, s.texel.y);
    s.hv = texelHeight(map, s.texel.x, s.texel.y + 1);
    s.wraps = s.texel.x == s.size.x - 1 || s.texel.y == s.size.y - 1;
    return s;
}
glm::vec2 texelDifferences(const GpuCase& c, const std::vector<GpuTexture>& maps) {
    const TexelSteps s = stepsOf(c, maps);
    return khOf(c) * knOf(c) * glm::vec2(s.hu - s.h, s.hv - s.h);
}
std::string describeHeightCase(const GpuCase& c, const std::vector<GpuTexture>& maps) {
    const TexelSteps s = stepsOf(c, maps);
    const auto texel = [](int x, int y) { return "(" + std::to_string(x) + ", " + std::to_string(y) + ")"; };
    return "uv = (" + str(uvOf(c).x) + ", " + str(uvOf(c).y) + ") on a " + std::to_string(s.size.x) + " x " +
           std::to_string(s.size.y) + " height map (GL_NEAREST, GL_REPEAT), inside texel " +
           texel(s.texel.x, s.texel.y) + ", kh = " + str(khOf(c)) + ", kn = " + str(knOf(c)) +
           ": h(u, v) = " + str(s.h) + ", h(u + 1/w, v) = " + str(s.hu) + " (texel " +
           texel((s.texel.x + 1) % s.size.x, s.texel.y) + "), h(u, v + 1/h) = " + str(s.hv) + " (texel " +
           texel(s.texel.x, (s.texel.y + 1) % s.size.y) + ")";
}
constexpr const char* kDifferencesHint =
    "The lecture's finite differences, one texel apart: dU = kh kn (h(u + 1/w, v) - h(u, v)), dV = kh kn (h(u, v + "
    "1/h) - h(u, v)), w x h = textureSize(map, 0), h the red channel read with texture(). The map repeats "
    "(GL_REPEAT): past the last column u + 1/w reads the first one.";

// The cases of the bump-normal tests: the nearest maps' cases, each with a frame.
struct BumpCases {
    HeightCases heights;
    std::vector<Frame> frames;
};
BumpCases makeBumpCases(std::uint32_t seed) {
    BumpCases c{makeNearestHeightCases(seed), {}};
    graded::Random random(seed + 2, graded::Random::Floats::Bits);
    for (GpuCase& k : c.heights.cases) {
        c.frames.push_back(makeFrame(random));
        putFrame(k, c.frames.back());
    }
    return c;
}
std::vector<glm::vec4> runBumpNormal(const BumpCases& c) {
    return graded::runStudent({kFile}, bumpNormalBody(c.heights.maps.size()), c.heights.cases, c.heights.maps);
}
std::string describeFrame(const Frame& f) {
    return "normal = " + str(f.normal) + ", tangent = " + str(f.tangent) + " (the frame T = " + str(f.t) +
           ", B = " + str(f.b) + ", N = " + str(f.n) + ")";
}

// A view against the reference, both rendered as lab07_inputs.h says.
void expectViewMatchesReference(const std::string& view, const std::string& whatItShows) {
    const sandbox::Image expected = labView(view, Shaders::Reference), yours = labView(view, Shaders::Student);
    expectOk(imagesMatch(view, expected, yours), "\nThe " + view + " view shows " + whatItShows + ".");
}

int brightness(const sandbox::Image& image, glm::ivec2 pixel) {
    const glm::ivec3 c = graded::rgb(image, pixel.x, pixel.y);
    return c.x + c.y + c.z;
}

}  // namespace

// ---------------------------------------------------------------- height -> the differences

GRADED_TEST(Lab07, HeightDifferencesAreTexelSteps, 6) {
    const HeightCases c = makeNearestHeightCases(kSeed);
    const auto got = graded::runStudent({kFile}, heightDifferencesBody(c.maps.size()), c.cases, c.maps);
    int atTheEdge = 0;
    const Verdict v = judge(c.cases.size(), [&](size_t i) {
        const glm::vec2 want = texelDifferences(c.cases[i], c.maps);
        if (finite(got[i]) && closeEnough(want.x, got[i].x) && closeEnough(want.y, got[i].y)) return std::string();
        atTheEdge += stepsOf(c.cases[i], c.maps).wraps;
        return std::string("wrong");
    });
    if (v.wrong == 0) return;
    const GpuCase& k = c.cases[v.shown];
    const glm::vec2 want = texelDifferences(k, c.maps);
    ADD_FAILURE() << "凹凸贴图 Bump mapping, height -> normal: heightDifferences is wrong for " << v.wrong << " of "
                  << c.cases.size() << " texture coordinates (" << atTheEdge
                  << " of them in the last column or row, where the next texel is the first). For example "
                  << describeHeightCase(k, c.maps) << ": expected (dU, dV) = (" << str(want.x) << ", " << str(want.y)
                  << "), yours (" << str(got[v.shown].x) << ", " << str(got[v.shown].y) << ")."
                  << likelyLine(diagnosis(GlslSeen{c.cases, got, c.maps})) << "\n"
                  << kDifferencesHint;
}

// ---------------------------------------------------------------- the differences -> the normal

GRADED_TEST(Lab07, TangentSpaceNormalIsPerpendicularToSlopes, 3) {
    // The height surface rises dU over a step along u and dV along v (TANGENT space, z up): its
    // slopes are (1, 0, dU) and (0, 1, dV), and its unit normal, pointing out, is perpendicular to both.
    constexpr int kCases = 1024;
    constexpr float kMostSlope = 4.0f, kGentleSlope = 0.1f;
    constexpr float kGentleShare = 0.25f;
    graded::Random random(kSeed + 10, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases = {{{glm::vec4(0.0f)}}};
    while (int(cases.size()) < kCases) {
        const float most = random.chance(kGentleShare) ? kGentleSlope : kMostSlope;
        cases.push_back({{glm::vec4(random.uniform(-most, most), random.uniform(-most, most), 0.0f, 0.0f)}});
    }
    const auto got = graded::runStudent({kFile}, "result = vec4(tangentSpaceNormal(in0.xy), 0.0);", cases);
    const auto slopes = [&](size_t i) {
        const glm::vec2 d(cases[i].in[0]);
        return std::pair{glm::vec3(1.0f, 0.0f, d.x), glm::vec3(0.0f, 1.0f, d.y)};
    };
    const Verdict v = judge(cases.size(), [&](size_t i) {
        const glm::vec3 n(got[i]);
        const auto [alongU, alongV] = slopes(i);
        std::string why = notUnit(n, "n_t");
        if (why.empty() && n.z <= 0.0f)
            why = "n_t.z = " + str(n.z) + ": the normal must point out of the surface, z > 0";
        if (why.empty()) why = notPerpendicular(n, alongU, "(1, 0, dU)");
        if (why.empty()) why = notPerpendicular(n, alongV, "(0, 1, dV)");
        return why;
    });
    if (v.wrong == 0) return;
    const glm::vec2 d(cases[v.shown].in[0]);
    ADD_FAILURE() << "凹凸贴图 Bump mapping, the perturbed normal: tangentSpaceNormal(d) is not the unit normal of the "
                     "bumped surface for "
                  << v.wrong << " of " << cases.size() << " differences d = (dU, dV). For example d = (" << str(d.x)
                  << ", " << str(d.y) << "): yours n_t = " << str(glm::vec3(got[v.shown])) << ", and " << v.why << "."
                  << likelyLine(diagnosis(GlslSeen{cases, got, {}}))
                  << "\nWhere the surface rises along +u (dU > 0) its normal leans back, towards -u: n_t = "
                     "normalize(-dU, -dV, 1) in TANGENT space.";
}

// ---------------------------------------------------------------- the tangent frame

GRADED_TEST(Lab07, TangentFrameIsTheSurfaceFrame, 5) {
    graded::Random random(kSeed + 20, graded::Random::Floats::Bits);
    std::vector<Frame> frames;
    std::vector<GpuCase> cases;
    for (int i = 0; i < kFrames; ++i) {
        frames.push_back(makeFrame(random));
        for (int column = 0; column < 3; ++column) {
            GpuCase c;
            c.in[2].w = float(column);
            putFrame(c, frames.back());
            cases.push_back(c);
        }
    }
    const auto got = graded::runStudent({kFile}, "result = vec4(tangentFrame(in2.xyz, in3)[int(in2.w)], 0.0);", cases);
    std::array<int, 3> wrongColumn{};
    int wrongMirrored = 0;
    const Verdict v = judge(frames.size(), [&](size_t f) {
        const std::array<glm::vec3, 3> want = {frames[f].t, frames[f].b, frames[f].n};
        bool wrong = false;
        for (size_t k = 0; k < want.size(); ++k) {
            const glm::vec4& yours = got[3 * f + k];
            const bool off = !finite(yours) || glm::length(glm::vec3(yours) - want[k]) > kUnitTolerance;
            wrongColumn[k] += off;
            wrong = wrong || off;
        }
        wrongMirrored += wrong && frames[f].tangent.w < 0.0f;
        return wrong ? "wrong" : "";
    });
    if (v.wrong == 0) return;
    const Frame& f = frames[v.shown];
    const auto column = [&](int k) { return str(glm::vec3(got[3 * v.shown + size_t(k)])); };
    ADD_FAILURE() << "The tangent frame: tangentFrame(normal, tangent) is not the matrix of columns T, B, N for "
                  << v.wrong << " of " << frames.size() << " frames (" << wrongMirrored
                  << " of them mirrored, w = -1). Wrong columns: T in " << wrongColumn[0] << ", B in " << wrongColumn[1]
                  << ", N in " << wrongColumn[2] << " frames. For example " << describeFrame(f)
                  << ": yours has T = " << column(0) << ", B = " << column(1) << ", N = " << column(2) << "."
                  << likelyLine(diagnosis(GlslSeen{cases, got, {}}))
                  << "\nN is the unit normal; T the tangent brought back into the tangent plane (Gram-Schmidt: "
                     "tangent.xyz - (tangent.xyz . N) N, normalised); B = tangent.w cross(N, T), so that (T, B, N) is "
                     "right-handed where w = 1 and mirrored where w = -1. mat3(T, B, N): T is column 0.";
}

// ---------------------------------------------------------------- the chain: height -> normal

GRADED_TEST(Lab07, BumpNormalIsPerpendicularToTheBumps, 3) {
    // In the frame (T0, B0, N0) the bumped surface rises dU along T0 and dV along B0 per texel
    // step: its WORLD-space slopes are T0 + dU N0 and B0 + dV N0, and bumpNormal is its unit normal.
    const BumpCases c = makeBumpCases(kSeed + 30);
    const auto got = runBumpNormal(c);
    const auto slopes = [&](size_t i) {
        const glm::vec2 d = texelDifferences(c.heights.cases[i], c.heights.maps);
        const Frame& f = c.frames[i];
        return std::pair{f.t + d.x * f.n, f.b + d.y * f.n};
    };
    const Verdict v = judge(got.size(), [&](size_t i) {
        const glm::vec3 n(got[i]);
        const auto [alongT, alongB] = slopes(i);
        std::string why = notUnit(n, "n");
        if (why.empty() && glm::dot(n, c.frames[i].n) <= 0.0f)
            why = "n . N = " + str(glm::dot(n, c.frames[i].n)) + ": the bumped normal must point out of the surface";
        if (why.empty()) why = notPerpendicular(n, alongT, "T + dU N");
        if (why.empty()) why = notPerpendicular(n, alongB, "B + dV N");
        return why;
    });
    if (v.wrong == 0) return;
    const GpuCase& k = c.heights.cases[v.shown];
    const glm::vec2 d = texelDifferences(k, c.heights.maps);
    ADD_FAILURE()
        << "凹凸贴图 Bump mapping, height -> normal: bumpNormal is not the unit normal of the bumped surface for "
        << v.wrong << " of " << got.size() << " points. For example " << describeHeightCase(k, c.heights.maps)
        << ", so (dU, dV) = (" << str(d.x) << ", " << str(d.y) << "), and " << describeFrame(c.frames[v.shown])
        << ": yours n = " << str(glm::vec3(got[v.shown])) << ", and " << v.why << "."
        << likelyLine(diagnosis(GlslSeen{c.heights.cases, got, c.heights.maps}))
        << "\nbumpNormal = normalize(TBN n_t): the tangent-space normal n_t = normalize(-dU, -dV, 1) of "
           "heightDifferences turned into WORLD space by tangentFrame, T along +u, B along +v.";
}

GRADED_TEST(Lab07, FlatWithoutStrength, 2) {
    // kh kn = 0: no bump, so the normal is the interpolated one, normalised: flat shading exactly.
    constexpr float kFlatTolerance = 1e-6f;  // two normalisations' float rounding
    BumpCases c = makeBumpCases(kSeed + 40);
    for (size_t i = 0; i < c.heights.cases.size(); ++i) c.heights.cases[i].in[1][int(i % 2)] = 0.0f;  // kh, or kn
    const auto got = runBumpNormal(c);
    const Verdict v = judge(got.size(), [&](size_t i) {
        const bool same = finite(got[i]) && glm::length(glm::vec3(got[i]) - c.frames[i].n) <= kFlatTolerance;
        return same ? "" : "it is not normalize(normal)";
    });
    if (v.wrong == 0) return;
    const GpuCase& k = c.heights.cases[v.shown];
    ADD_FAILURE()
        << "No strength, no bump: with kh kn = 0 bumpNormal must be the surface's own normal, normalize(normal) "
           "(flat shading exactly, the strength view's first sphere), but it is not for "
        << v.wrong << " of " << got.size() << " points (kh = 0 in half of them, kn = 0 in the others). For "
        << "example kh = " << str(khOf(k)) << ", kn = " << str(knOf(k)) << ", " << describeFrame(c.frames[v.shown])
        << ": expected " << str(c.frames[v.shown].n) << ", yours " << str(glm::vec3(got[v.shown])) << "."
        << likelyLine(diagnosis(GlslSeen{c.heights.cases, got, c.heights.maps}))
        << "\nWith dU = dV = 0 the tangent-space normal is (0, 0, 1), and TBN (0, 0, 1) is N, the third "
           "column: both kh and kn multiply the differences.";
}

// ---------------------------------------------------------------- normal maps

GRADED_TEST(Lab07, DecodeNormalUndoesTheEncoding, 3) {
    graded::Random random(kSeed + 50, graded::Random::Floats::Bits);
    const std::vector<GpuCase> cases = makeColourCases(random);
    const auto got = graded::runStudent({kFile}, "result = vec4(decodeNormal(in0.rgb), 0.0);", cases);
    const Verdict v = judge(cases.size(), [&](size_t i) {
        const glm::vec3 n(got[i]), along = 2.0f * colourOf(cases[i]) - 1.0f;
        std::string why = notUnit(n, "n_t");
        if (!why.empty()) return why;
        if (glm::length(glm::cross(n, along)) > kUnitTolerance * glm::length(along) || glm::dot(n, along) <= 0.0f)
            return "it does not point along 2c - 1 = " + str(along);
        return std::string();
    });
    if (v.wrong == 0) return;
    const glm::vec3 colour = colourOf(cases[v.shown]);
    ADD_FAILURE()
        << "Normal maps: decodeNormal(c) is not the unit tangent-space normal stored as c = n_t * 0.5 + 0.5 for "
        << v.wrong << " of " << cases.size() << " colours (" << kStoredColours << " texels of 8 bits, "
        << kBlendedColours << " blends of a few, as a filtered lookup returns). For example c = " << str(colour)
        << ": yours " << str(glm::vec3(got[v.shown])) << ", and " << v.why << "."
        << likelyLine(diagnosis(GlslSeen{cases, got, {}}))
        << "\nEach component in [-1, 1] is stored in [0, 1]: back with 2 c - 1, then normalised (8 bits and "
           "filtering leave it not quite unit): normalize(2 c - 1).";
}

// ---------------------------------------------------------------- displacement

GRADED_TEST(Lab07, DisplacedPositionMovesAlongTheNormal, 3) {
    constexpr float kMoveTolerance = 1e-4f;  // relative to kn h, with a floor of float rounding at |p| <= 3
    constexpr float kMoveFloor = 1e-5f;
    graded::Random random(kSeed + 60, graded::Random::Floats::Bits);
    const std::vector<GpuCase> cases = makeDisplacementCases(random);
    const auto got =
        graded::runStudent({kFile}, "result = vec4(displacedPosition(in0.xyz, in1.xyz, in0.w, in1.w), 0.0);", cases);
    const auto move = [&](size_t i) { return glm::vec3(got[i]) - positionOf(cases[i]); };
    const Verdict v = judge(cases.size(), [&](size_t i) {
        if (!finite(got[i])) return std::string("p' is not a number");
        const glm::vec3 m = move(i), n = glm::normalize(displacementNormalOf(cases[i]));
        const float want = displacementKnOf(cases[i]) * heightOf(cases[i]);
        const float tolerance = std::max(kMoveFloor, kMoveTolerance * want);
        if (std::abs(glm::length(m) - want) > tolerance)
            return "it moved by |p' - p| = " + str(glm::length(m)) + ", but kn h = " + str(want);
        if (glm::length(m - want * n) > 2.0f * tolerance)
            return "it moved by " + str(m) + ", not along the normal's direction " + str(n);
        return std::string();
    });
    if (v.wrong == 0) return;
    const GpuCase& k = cases[v.shown];
    ADD_FAILURE() << "Displacement mapping really moves the surface: displacedPosition(p, normal, h, kn) = p' is not p "
                     "moved by kn h along the normal for "
                  << v.wrong << " of " << cases.size() << " vertices. For example p = " << str(positionOf(k))
                  << ", normal = " << str(displacementNormalOf(k)) << " (length "
                  << str(glm::length(displacementNormalOf(k))) << "), h = " << str(heightOf(k))
                  << ", kn = " << str(displacementKnOf(k)) << ": yours p' = " << str(glm::vec3(got[v.shown]))
                  << ", and " << v.why << "." << likelyLine(diagnosis(GlslSeen{cases, got, {}}))
                  << "\np' = p + kn h n with n the UNIT normal: the normal given need not be unit length, and only its "
                     "direction counts; a height 0 (the mortar) stays where it is.";
}

// ---------------------------------------------------------------- the views, in the lecture's words

GRADED_TEST(Lab07, MortarDarkAwayFromLight, 3) {
    // The bump view's wall (scene.h, bump_inputs.cpp): the light is above and to the left of every
    // point of it, so in each groove of mortar the bevel facing away from the light (the one on the
    // groove's left, which faces right; the one above, which faces down) must be darker than the
    // one facing it, on both halves, though the right half's u runs along -x (its tangent w = -1).
    constexpr int kContrast = 12;        // levels of r + g + b the lit bevel is brighter by, at least
    constexpr float kRightShare = 0.8f;  // of each kind of line's pairs (a few may meet the highlight)
    const glm::vec3 light = sandbox::scene::kDefaultLightPosition;
    ASSERT_TRUE(light.x < -bm::kWallSize / 2.0f && light.y > bm::kWallSize / 2.0f && light.z > 0.0f)
        << "grader: the light is no longer above, to the left and in front of the whole wall";
    // The bevels' centres, in texels of a brick's cell (texture/procedural.h's makeBricksHeight).
    const sandbox::BrickPattern& bricks = bm::kBricks;
    const float size = float(bm::kHeightMapSize), cellWidth = size / float(bricks.bricksPerRow),
                cellHeight = size / float(bricks.rows);
    const float rising =
        float(bricks.mortarWidth) + float(bricks.bevelWidth) / 2.0f;      // after the mortar, along +u or +v
    const float fallingU = cellWidth - float(bricks.bevelWidth) / 2.0f;   // a brick's end, before the mortar
    const float fallingV = cellHeight - float(bricks.bevelWidth) / 2.0f;  // a brick's top
    // Where two courses, offset by half a brick, both are mid-brick: between their vertical bevels.
    const float bothMidBrick = (float(bricks.mortarWidth) + cellWidth / 2.0f) / 2.0f;
    const int courses = int(bm::kWallTiles) * bricks.rows;

    const sandbox::Image image = studentView("bump");
    const PanelCamera camera(sandbox::scene::panelAt(bm::kBumpLayout, image.width, image.height, 0),
                             sandbox::OrbitCamera(bm::kWallEye, bm::kTarget, sandbox::scene::kLens));
    // A point of the wall by its texel coordinates (x along u of one tile, y along v from v = 0).
    const auto pixel = [&](float x, float y, WallHalf half) {
        return camera.pixelOf(wallPoint({x / size, y / size}, half));
    };
    const auto offset = [&](int course) { return course % 2 == 1 ? cellWidth / 2.0f : 0.0f; };  // running bond

    MortarSeen seen;
    std::array<std::optional<std::pair<glm::ivec2, glm::ivec2>>, kMortarLines>
        example;  // the first wrong pair: (away, towards)
    const auto pair = [&](MortarLine kind, glm::ivec2 away, glm::ivec2 towards) {
        const size_t k = size_t(kind);
        const int contrast = brightness(image, towards) - brightness(image, away);
        ++seen.pairs[k];
        seen.darkAway[k] += contrast >= kContrast;
        seen.darkTowards[k] += -contrast >= kContrast;
        if (contrast < kContrast && !example[k]) example[k] = {away, towards};
    };
    for (const WallHalf half : {WallHalf::Left, WallHalf::Right}) {
        const bool left = half == WallHalf::Left;
        const MortarLine vertical = left ? MortarLine::VerticalLeftHalf : MortarLine::VerticalRightHalf;
        const MortarLine horizontal = left ? MortarLine::HorizontalLeftHalf : MortarLine::HorizontalRightHalf;
        for (int course = 0; course < courses; ++course) {
            const float middle = (float(course) + 0.5f) * cellHeight;
            // Vertical lines inside the tile: the brick's end before the mortar, its neighbour's start after.
            for (float line = cellWidth - offset(course); line < size; line += cellWidth) {
                const glm::ivec2 before = pixel(line - cellWidth + fallingU, middle, half),
                                 after = pixel(line + rising, middle, half);
                // Along +u the bevel before the line faces +u; +u is +x on the left half (away from the light), -x on
                // the right.
                pair(vertical, left ? before : after, left ? after : before);
            }
            if (course + 1 == courses) continue;
            // The horizontal line above this course: its bricks' tops (facing up, lit) below, the next course's bottoms
            // above.
            const float line = float(course + 1) * cellHeight;
            for (float x = bothMidBrick; x < size; x += cellWidth / 2.0f) {
                const float u = std::fmod(x - offset(course) + size, size);
                pair(horizontal, pixel(u, line + rising, half), pixel(u, line - cellHeight + fallingV, half));
            }
        }
    }
    std::string failures;
    for (int k = 0; k < kMortarLines; ++k) {
        if (seen.darkAway[size_t(k)] >= kRightShare * float(seen.pairs[size_t(k)])) continue;
        const auto [away, towards] = *example[size_t(k)];
        failures += "\n  " + std::string(kMortarLineNames[size_t(k)]) + ": " +
                    std::to_string(seen.darkAway[size_t(k)]) + " of " + std::to_string(seen.pairs[size_t(k)]) +
                    " (the lit side darker at " + std::to_string(seen.darkTowards[size_t(k)]) + "); e.g. facing away " +
                    graded::pixelName(away.x, away.y, image.height) + " " +
                    graded::str(graded::rgb(image, away.x, away.y)) + ", facing the light " +
                    graded::pixelName(towards.x, towards.y, image.height) + " " +
                    graded::str(graded::rgb(image, towards.x, towards.y));
    }
    if (failures.empty()) return;
    ADD_FAILURE()
        << "凹凸贴图 Bump mapping, height -> normal -> shading: the light is above and to the left of the "
           "bump view's wall, so each mortar line must be darker on the side facing away from the light: "
           "of the two bevels of a groove the one on its left (it faces right) and the one above it (it faces "
           "down) must be darker, by "
        << kContrast << " levels of r + g + b at least, at " << int(kRightShare * 100.0f)
        << " % of the pairs of each kind. They are not:" << failures << likelyLine(diagnosis(seen))
        << "\nThe right half of the wall is the left one mirrored (u along -x, tangent w = -1): its grooves "
           "must be lit the same way.\n"
        << graded::compareWithReference(kLab, "bump");
}

GRADED_TEST(Lab07, DisplacementMovesTheOutline, 2) {
    // The silhouette view's right panel: the displaced fine sphere near its lit limb. Every point
    // moved out by kn h, h in [0, 1], so its outline lies between the smooth sphere's and that of
    // the sphere kn larger, and where the bricks (h = 1) meet the limb it reaches the larger one.
    // (Bump mapping leaves the outline alone: the left panel runs no GLSL of yours that could move it.)
    constexpr int kClearLevels = 2;        // a pixel this close to the background colour shows nothing
    constexpr float kLeastCovered = 0.5f;  // of the pixels between the two outlines (mortar and bevels dip)
    const sandbox::Image image = studentView("silhouette");
    const sandbox::scene::Panel panel = sandbox::scene::panelAt(bm::kSilhouetteLayout, image.width, image.height, 1);
    const PanelCamera camera(panel, sandbox::OrbitCamera(bm::kLimbEye, bm::kLimbTarget, bm::kLimbLens));
    const glm::ivec3 background(glm::round(sandbox::scene::kClearColour * float(kMaxLevel)));
    const float smooth = bm::kSphereRadius, raised = bm::kSphereRadius + bm::kKn;
    // Whether the rays through the 3x3 pixels around (x, y) all meet, or all miss, the sphere of `radius`.
    const auto around = [&](int x, int y, float radius, bool meet) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (camera.rayMeets(x + dx, y + dy, bm::kTarget, radius) != meet) return false;
        return true;
    };
    int between = 0, covered = 0, outside = 0, holes = 0;
    glm::ivec2 outsideAt(-1), holeAt(-1);
    for (int y = 1; y + 1 < panel.height; ++y)
        for (int x = 1; x + 1 < panel.width; ++x) {
            const glm::ivec3 c = graded::rgb(image, panel.x + x, panel.y + y), off = glm::abs(c - background);
            const bool shows = std::max({off.x, off.y, off.z}) > kClearLevels;
            if (around(x, y, raised, false)) {
                if (shows && outside++ == 0) outsideAt = {panel.x + x, panel.y + y};
            } else if (around(x, y, smooth, true)) {
                if (!shows && holes++ == 0) holeAt = {panel.x + x, panel.y + y};
            } else if (around(x, y, smooth, false) && around(x, y, raised, true)) {
                ++between;
                covered += shows;
            }
        }
    ASSERT_GT(between, 0) << "grader: no pixel of the silhouette view lies between the two outlines";
    std::string failures;
    if (outside)
        failures += "\n  " + std::to_string(outside) +
                    " pixels show the sphere beyond the outline of the sphere kn larger "
                    "(moved too far: by more than kn), e.g. " +
                    graded::pixelName(outsideAt.x, outsideAt.y, image.height);
    if (holes)
        failures += "\n  " + std::to_string(holes) +
                    " pixels inside the smooth sphere's outline show the background "
                    "(moved inwards: against the normal), e.g. " +
                    graded::pixelName(holeAt.x, holeAt.y, image.height);
    if (covered < kLeastCovered * float(between))
        failures += "\n  of the " + std::to_string(between) + " pixels between the two outlines only " +
                    std::to_string(covered) +
                    " show the sphere: the outline is (nearly) the smooth sphere's, as if "
                    "nothing moved";
    if (failures.empty()) return;
    ADD_FAILURE() << "Displacement mapping moves the vertices, so the outline changes (bump mapping, "
                     "添加曲面细节而不添加更多三角形, "
                     "does not): in the silhouette view the displaced sphere (right) moved each vertex by kn h along "
                     "its normal (your displacedPosition), kn = "
                  << str(bm::kKn)
                  << ", h in [0, 1], so its outline must lie between the smooth sphere's and the sphere "
                  << "kn larger, and reach the larger one where the bricks meet the limb. It does not:" << failures
                  << "\n"
                  << graded::compareWithReference(kLab, "silhouette");
}

GRADED_TEST(Lab07, NormalMapShowsTheBumps, 1) {
    // The normal_map view: the sphere bump-mapped from the heights (middle) and normal-mapped from
    // the map baked of them (right) must look alike. They differ by the map's 8 bits and where
    // mipmaps average normals rather than heights (the bevels' edges): ~2 % of the pixels.
    constexpr int kLevels = 24;
    constexpr float kAllowedShare = 0.1f;
    constexpr int kClearLevels = 2;  // a pixel this close to the background colour shows nothing
    constexpr int kLeastRange = 24;  // of r + g + b over a lit sphere: it is hundreds
    const sandbox::Image image = studentView("normal_map");
    const auto panel = [&](int i) {
        return sandbox::scene::panelAt(bm::kNormalMapLayout, image.width, image.height, i);
    };
    const sandbox::scene::Panel bumped = panel(1), mapped = panel(2);
    const glm::ivec3 background(glm::round(sandbox::scene::kClearColour * float(kMaxLevel)));
    int pixels = 0, wrong = 0, most = kLevels;
    int darkest = 3 * kMaxLevel, brightest = 0;  // r + g + b of the bump-mapped sphere
    glm::ivec2 example(-1);
    for (int y = 0; y < bumped.height; ++y)
        for (int x = 0; x < bumped.width; ++x) {
            const glm::ivec3 b = graded::rgb(image, bumped.x + x, bumped.y + y),
                             m = graded::rgb(image, mapped.x + x, mapped.y + y);
            const glm::ivec3 fromBackground = glm::abs(b - background), off = glm::abs(b - m);
            if (std::max({fromBackground.x, fromBackground.y, fromBackground.z}) <= kClearLevels) continue;
            ++pixels;
            darkest = std::min(darkest, b.x + b.y + b.z), brightest = std::max(brightest, b.x + b.y + b.z);
            const int largest = std::max({off.x, off.y, off.z});
            if (largest <= kLevels) continue;
            ++wrong;
            if (largest > most) most = largest, example = {x, y};
        }
    // Two unlit spheres look alike too, but show nothing.
    if (brightest - darkest < kLeastRange) {
        ADD_FAILURE() << "Normal maps: in the normal_map view the bump-mapped sphere is one flat colour (r + g + b "
                      << darkest << " to " << brightest << "), unlit: its normals are not numbers (NaN), as "
                      << "normalize() of a zero vector gives. A zero tangent does (in ./sandbox check the tangents "
                         "are your computeTangents', the lab's C++ part), and so does a zero vector in your "
                         "tangentFrame or bumpNormal.\n"
                      << graded::compareWithReference(kLab, "normal_map");
        return;
    }
    if (wrong <= kAllowedShare * float(pixels)) return;
    const auto at = [&](const sandbox::scene::Panel& p) { return glm::ivec2(p.x, p.y) + example; };
    ADD_FAILURE()
        << "Normal maps: the normal_map view's right sphere, normal-mapped (the tangent-space normals baked "
           "from the heights, read back by your decodeNormal and turned to WORLD space by your tangentFrame), "
           "must look as the bump-mapped one beside it (the same normals, stored differently), but "
        << wrong << " of its " << pixels << " pixels differ by more than " << kLevels << "/255, the most at "
        << graded::pixelName(at(mapped).x, at(mapped).y, image.height) << ": "
        << graded::str(graded::rgb(image, at(mapped).x, at(mapped).y)) << ", bump-mapped "
        << graded::str(graded::rgb(image, at(bumped).x, at(bumped).y))
        << ". A colour c of the map stores n_t * 0.5 + 0.5: decode it with normalize(2 c - 1).\n"
        << graded::compareWithReference(kLab, "normal_map");
}

GRADED_TEST(Lab07, ImageBump, 1) {
    expectViewMatchesReference("bump",
                               "the bricks bump-mapped (your bumpNormal) on the wall, its right half mirrored, "
                               "and on the sphere");
}
GRADED_TEST(Lab07, ImageNormals, 1) {
    expectViewMatchesReference("normals",
                               "the sphere's normals as colours: interpolated (left) and your bumpNormal (right)");
}
GRADED_TEST(Lab07, ImageNormalMap, 1) {
    expectViewMatchesReference("normal_map",
                               "the normal map baked by your tangentSpaceNormal(heightDifferences()), the "
                               "sphere bump-mapped, and normal-mapped (your decodeNormal and tangentFrame)");
}
GRADED_TEST(Lab07, ImageDisplacement, 1) {
    expectViewMatchesReference("displacement",
                               "the sphere bump-mapped (left) and the fine one displaced by your "
                               "displacedPosition (right)");
}
GRADED_TEST(Lab07, ImageSilhouette, 1) {
    expectViewMatchesReference("silhouette",
                               "the bump-mapped and the displaced sphere at the limb: only the displaced "
                               "outline has the bricks");
}
GRADED_TEST(Lab07, ImageStrength, 1) {
    expectViewMatchesReference("strength", "the bump at kh kn times 0, 0.5, 1, 2 and 4 (0: flat shading)");
}

}  // namespace public_lab07_bump_mapping
