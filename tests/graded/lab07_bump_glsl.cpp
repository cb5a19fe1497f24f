// Lab 07 — 凹凸贴图 Bump mapping, the GLSL part's hidden graded tests (23 of its 60 points):
// heightDifferences on GL_LINEAR maps at any uv against the formula read through the GL spec's
// GL_LINEAR, tangentSpaceNormal, tangentFrame (any normal and tangent, not only frames built
// from the answer), bumpNormal, decodeNormal and displacedPosition against their formulas in
// double (lab07_glsl_oracle.h). This file also names the likely mistake behind a failure of the
// public tests (public/lab07_bump_mapping.cpp, 37 points; their diagnoses, grading/diagnosis.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "07_bump_mapping/scene.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_random.h"
#include "graded_support.h"
#include "harness.h"
#include "lab07_glsl_oracle.h"
#include "likely_mistake.h"
#include "public/lab07_inputs.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab07_bump_glsl {

namespace {

using namespace grading;
using namespace lab07;
using graded::expectOk;
using graded::Suspect;
namespace oracle = lab07_oracle;

const std::string kFile = bm::kBumpFile;

glm::vec4 asResult(const glm::dvec3& v) { return glm::vec4(glm::vec3(v), 0.0f); }
glm::vec4 asResult(const glm::dvec2& v) { return glm::vec4(glm::vec2(v), 0.0f, 0.0f); }

// ---------------------------------------------------------------- the differences, right and wrong

glm::dvec2 sizeOf(const sandbox::Image& map) { return {map.width, map.height}; }

// A case's (dU, dV): its map read by `lookup` (texture() with the map's filter), a step of
// step(map) in uv, times strength(case). The lecture's step is one texel, its strength kh kn.
using MapLookup = std::function<double(const sandbox::Image&, glm::dvec2)>;
using Step = std::function<glm::dvec2(const sandbox::Image&)>;
using Strength = std::function<double(const GpuCase&)>;
const Step kTexelStep = [](const sandbox::Image& map) { return 1.0 / sizeOf(map); };
const Strength kKhKn = [](const GpuCase& c) { return double(khOf(c)) * double(knOf(c)); };
glm::dvec2 differencesOf(const GpuCase& c, const std::vector<GpuTexture>& maps, const MapLookup& lookup,
                         const Step& step = kTexelStep, const Strength& strength = kKhKn) {
    const sandbox::Image& map = maps[mapOf(c)].image;
    return oracle::heightDifferences([&](glm::dvec2 uv) { return lookup(map, uv); }, glm::dvec2(uvOf(c)), step(map),
                                     strength(c));
}
std::string describeHeightCase(const GpuCase& c) {
    const glm::ivec2 size = kHeightSizes[mapOf(c)];
    return "uv = (" + str(uvOf(c).x) + ", " + str(uvOf(c).y) + ") on a " + std::to_string(size.x) + " x " +
           std::to_string(size.y) + " map, kh = " + str(khOf(c)) + ", kn = " + str(knOf(c));
}
// The right (dU, dV) on GL_NEAREST maps (the public tests' and bumpNormal's cases).
using Differences = std::function<glm::dvec2(const GpuCase&)>;
Differences nearestDifferences(const std::vector<GpuTexture>& maps) {
    return [maps](const GpuCase& c) { return differencesOf(c, maps, oracle::nearestHeight); };
}
FunctionCheck differenceCheck(const std::vector<GpuTexture>& maps) {
    return {"heightDifferences", [right = nearestDifferences(maps)](const GpuCase& c) { return asResult(right(c)); },
            describeHeightCase, "dU = kh kn (h(u + 1/w, v) - h(u, v)), dV = kh kn (h(u, v + 1/h) - h(u, v))."};
}

// texelFetch at ivec2(uv * size) (truncated towards 0) and at the texels one further, with no
// wrap: past the map's edge llvmpipe reads 0.
glm::dvec2 fetchedWithoutWrap(const GpuCase& c, const std::vector<GpuTexture>& maps) {
    const sandbox::Image& map = maps[mapOf(c)].image;
    const glm::ivec2 here(glm::dvec2(uvOf(c)) * sizeOf(map));
    const auto height = [&](glm::ivec2 t) {
        return map.contains(t.x, t.y) ? double(map.at(t.x, t.y).r) / oracle::kMaxLevel : 0.0;
    };
    const double h = height(here);
    return kKhKn(c) * glm::dvec2(height(here + glm::ivec2(1, 0)) - h, height(here + glm::ivec2(0, 1)) - h);
}

// A typical wrong (dU, dV) of a case on GL_NEAREST maps, and how bumpNormal names it where
// another link's mistake gives the same normal.
struct DifferenceSuspect {
    std::string mistake;
    Differences differences;
    std::string inBumpNormal = "";  // "" when it is `mistake`
};
const std::string kZeroDifferences =
    "no bump at all, (dU, dV) = (0, 0) everywhere: the step is 1 instead of one texel, 1/w and 1/h (u + 1 is the "
    "same point of a repeating map, a whole repetition further), or the starter's TODO is still there.";
const std::string kSwappedOrTB =
    "dU and dV swapped, or T and B in each other's column (the same normal comes out): dU is the step along u and "
    "goes with T, the first column of mat3(T, B, N).";
const std::string kLeansTowardsTheRise =
    "the normal leans towards the rise, not away from it: n_t = normalize(-dU, -dV, 1) with dU = kh kn (h(u + 1/w, "
    "v) - h(u, v)): a sign flipped in either.";
std::vector<DifferenceSuspect> differenceSuspects(const std::vector<GpuTexture>& maps) {
    const Differences right = nearestDifferences(maps);
    const auto strengthOnly = [maps](const Strength& by) {
        return [maps, by](const GpuCase& c) { return differencesOf(c, maps, oracle::nearestHeight, kTexelStep, by); };
    };
    return {
        {"dU and dV swapped: dU is the step along u, h(u + 1/w, v) - h(u, v), the first component.",
         [right](const GpuCase& c) {
             const glm::dvec2 d = right(c);
             return glm::dvec2(d.y, d.x);
         },
         kSwappedOrTB},
        {"the difference's sign: dU = kh kn (h(u + 1/w, v) - h(u, v)), the height one texel further on minus the "
         "height here, positive where the surface rises along +u.",
         [right](const GpuCase& c) { return -right(c); }, kLeansTowardsTheRise},
        {kZeroDifferences, [](const GpuCase&) { return glm::dvec2(0.0); }},
        {"the steps' sizes swapped: u steps 1/w (the map's width, textureSize(map, 0).x) and v steps 1/h (its height).",
         [maps](const GpuCase& c) {
             return differencesOf(c, maps, oracle::nearestHeight,
                                  [](const sandbox::Image& map) { return 1.0 / glm::dvec2(map.height, map.width); });
         }},
        {"kn left out: dU = kh kn (h(u + 1/w, v) - h(u, v)), kn the bumps' height and kh the texels per world unit.",
         strengthOnly([](const GpuCase& c) { return double(khOf(c)); })},
        {"kh left out: dU = kh kn (h(u + 1/w, v) - h(u, v)), kh the texels per world unit and kn the bumps' height.",
         strengthOnly([](const GpuCase& c) { return double(knOf(c)); })},
        {"kh and kn left out: dU = kh kn (h(u + 1/w, v) - h(u, v)).", strengthOnly([](const GpuCase&) { return 1.0; })},
        {"the step does not wrap: texelFetch(map, ivec2(uv * size) + ...) reads past the map's edge (outside [0, 1], "
         "and in the last column or row). GL_REPEAT is what texture() does: read the heights with texture(map, uv + "
         "vec2(1.0 / w, 0.0)).",
         [maps](const GpuCase& c) { return fetchedWithoutWrap(c, maps); }},
    };
}
std::vector<Suspect<GpuCase>> asSuspects(const std::vector<DifferenceSuspect>& all) {
    std::vector<Suspect<GpuCase>> suspects;
    for (const DifferenceSuspect& s : all)
        suspects.push_back({s.mistake, [f = s.differences](const GpuCase& c) { return glm::vec3(asResult(f(c))); }});
    return suspects;
}

// ---------------------------------------------------------------- tangent-space normals, right and wrong

// d = (dU, dV) of a tangentSpaceNormal case: in0.xy.
glm::dvec2 dOf(const GpuCase& c) { return glm::dvec2(glm::vec2(c.in[0])); }
const std::vector<Suspect<GpuCase>> kTangentNormalSuspects = {
    {"tangentSpaceNormal returns the starter's (0, 0, 1): the TODO.",
     [](const GpuCase&) { return glm::vec3(0, 0, 1); }},
    {"the gradient's sign: n_t = (dU, dV, 1) leans the normal towards the rise; the surface rising along +u tilts "
     "its normal back, towards -u: n_t = normalize(-dU, -dV, 1).",
     [](const GpuCase& c) { return glm::vec3(glm::normalize(glm::dvec3(dOf(c), 1.0))); }},
    {"n_t not normalised: (-dU, -dV, 1) is longer than 1 wherever there is a slope; normalize it.",
     [](const GpuCase& c) { return glm::vec3(glm::dvec3(-dOf(c), 1.0)); }},
    {"dU and dV swapped: n_t = normalize(-dU, -dV, 1), x along u.",
     [](const GpuCase& c) {
         const glm::dvec2 d = dOf(c);
         return glm::vec3(oracle::tangentSpaceNormal({d.y, d.x}));
     }},
};

// ---------------------------------------------------------------- tangent frames, right and wrong

using FrameRule = std::function<glm::dmat3(const glm::dvec3& normal, const glm::dvec4& tangent)>;
struct FrameSuspect {
    std::string mistake;
    FrameRule frame;
};
const FrameRule kRightFrame = [](const glm::dvec3& n, const glm::dvec4& t) { return oracle::tangentFrame(n, t); };
// The right frame's columns in another order.
FrameRule reordered(glm::ivec3 order) {
    return [order](const glm::dvec3& n, const glm::dvec4& t) {
        const glm::dmat3 m = oracle::tangentFrame(n, t);
        return glm::dmat3(m[order.x], m[order.y], m[order.z]);
    };
}
const std::vector<FrameSuspect> kFrameSuspects = {
    {"tangentFrame returns the starter's T = (1, 0, 0) and B = (0, 1, 0): the TODO.",
     [](const glm::dvec3& n, const glm::dvec4&) {
         return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::normalize(n));
     }},
    {"TBN's columns in the wrong order, (B, T, N): mat3(T, B, N), T the first column (x of TANGENT space is +u).",
     reordered({1, 0, 2})},
    {"TBN's columns in the wrong order, (N, T, B): mat3(T, B, N), N the last (z of TANGENT space is the normal).",
     reordered({2, 0, 1})},
    {"TBN's columns in the wrong order, (T, N, B): mat3(T, B, N), B the second column.", reordered({0, 2, 1})},
    {"TBN's columns in the wrong order, (N, B, T): mat3(T, B, N).", reordered({2, 1, 0})},
    {"TBN's columns in the wrong order, (B, N, T): mat3(T, B, N).", reordered({1, 2, 0})},
    {"T, B and N as the rows, not the columns (the transpose: it turns WORLD into TANGENT space): mat3(T, B, N) "
     "takes them as columns.",
     [](const glm::dvec3& n, const glm::dvec4& t) { return glm::transpose(oracle::tangentFrame(n, t)); }},
    {"no re-orthogonalisation (Gram-Schmidt): the interpolated tangent is no longer perpendicular to N; take away "
     "its part along N, T = normalize(t - (t . N) N), before B = w cross(N, T).",
     [](const glm::dvec3& normal, const glm::dvec4& tangent) {
         const glm::dvec3 n = glm::normalize(normal), t = glm::normalize(glm::dvec3(tangent));
         return glm::dmat3(t, tangent.w * glm::cross(n, t), n);
     }},
    {"the handedness ignored: B = tangent.w cross(N, T); where the texture is mirrored (w = -1) B = cross(N, T) "
     "points along -v, and the bumps there are lit from the wrong side.",
     [](const glm::dvec3& n, const glm::dvec4& t) {
         glm::dmat3 m = oracle::tangentFrame(n, t);
         m[1] = glm::cross(m[2], m[0]);
         return m;
     }},
    {"B = w cross(T, N): the cross product's order; B = w cross(N, T) (T x B = N in a right-handed frame).",
     [](const glm::dvec3& n, const glm::dvec4& t) {
         glm::dmat3 m = oracle::tangentFrame(n, t);
         m[1] = -m[1];
         return m;
     }},
    {"N not normalised: the interpolated normal is no longer unit length; N = normalize(normal).",
     [](const glm::dvec3& n, const glm::dvec4& t) {
         glm::dmat3 m = oracle::tangentFrame(n, t);
         m[2] = n;
         return m;
     }},
};
glm::dmat3 frameOf(const GpuCase& c, const FrameRule& rule) {
    return rule(glm::dvec3(normalOf(c)), glm::dvec4(tangentOf(c)));
}
// Per column case (lab07_inputs.h): the column it asks for.
std::vector<Suspect<GpuCase>> columnSuspects() {
    std::vector<Suspect<GpuCase>> suspects;
    for (const FrameSuspect& s : kFrameSuspects)
        suspects.push_back(
            {s.mistake, [rule = s.frame](const GpuCase& c) { return glm::vec3(frameOf(c, rule)[columnOf(c)]); }});
    return suspects;
}
const FunctionCheck kFrameCheck{
    "tangentFrame", [](const GpuCase& c) { return asResult(frameOf(c, kRightFrame)[columnOf(c)]); },
    [](const GpuCase& c) {
        return "normal = " + str(normalOf(c)) + ", tangent = " + str(tangentOf(c)) + ", column " +
               std::to_string(columnOf(c)) + " (" + kColumnNames[size_t(columnOf(c))] + ")";
    },
    "TBN = mat3(T, B, N): N = normalize(normal), T = normalize(t - (t . N) N) with t = tangent.xyz (Gram-Schmidt), "
    "B = tangent.w cross(N, T)."};

// ---------------------------------------------------------------- the chain, right and wrong

// normalize(TBN n_t) of a bump case (lab07_inputs.h) from its differences and a frame rule.
glm::dvec3 chainOf(const GpuCase& c, const glm::dvec2& d, const FrameRule& frame) {
    return oracle::toWorld(frameOf(c, frame), oracle::tangentSpaceNormal(d));
}
// Every way of getting one link wrong: the differences' mistakes with the right frame (n_t's
// sign flipped gives the normal of the differences' sign flipped), the frame's with the right
// differences.
std::vector<Suspect<GpuCase>> chainSuspects(const std::vector<GpuTexture>& maps) {
    const Differences right = nearestDifferences(maps);
    std::vector<Suspect<GpuCase>> suspects;
    for (const DifferenceSuspect& s : differenceSuspects(maps))
        suspects.push_back({s.inBumpNormal.empty() ? s.mistake : s.inBumpNormal, [d = s.differences](const GpuCase& c) {
                                return glm::vec3(chainOf(c, d(c), kRightFrame));
                            }});
    for (const FrameSuspect& s : kFrameSuspects)
        suspects.push_back(
            {s.mistake, [right, rule = s.frame](const GpuCase& c) { return glm::vec3(chainOf(c, right(c), rule)); }});
    return suspects;
}
FunctionCheck bumpCheck(const std::vector<GpuTexture>& maps) {
    const Differences right = nearestDifferences(maps);
    return {"bumpNormal", [right](const GpuCase& c) { return asResult(chainOf(c, right(c), kRightFrame)); },
            [](const GpuCase& c) {
                return describeHeightCase(c) + ", normal = " + str(normalOf(c)) + ", tangent = " + str(tangentOf(c));
            },
            "bumpNormal = normalize(TBN n_t), n_t = tangentSpaceNormal(heightDifferences(map, uv, kh, kn)), TBN = "
            "tangentFrame(normal, tangent)."};
}

// ---------------------------------------------------------------- normal maps and displacement, right and wrong

glm::dvec3 colourD(const GpuCase& c) { return glm::dvec3(colourOf(c)); }
const std::vector<Suspect<GpuCase>> kDecodeSuspects = {
    {"the normal map not decoded: a colour c in [0, 1] stores n_t * 0.5 + 0.5; back with 2 c - 1, then normalise.",
     [](const GpuCase& c) { return colourOf(c); }},
    {"the normal map not decoded, only normalised: normalize(c) is still in [0, 1] per component (never pointing "
     "towards -u or -v); decode first, normalize(2 c - 1).",
     [](const GpuCase& c) { return glm::vec3(glm::normalize(colourD(c))); }},
    {"decoded without normalising: 2 c - 1 of an 8-bit or filtered colour is not unit length; normalize(2 c - 1).",
     [](const GpuCase& c) { return glm::vec3(2.0 * colourD(c) - 1.0); }},
};
const FunctionCheck kDecodeCheck{"decodeNormal",
                                 [](const GpuCase& c) { return asResult(oracle::decodeNormal(colourD(c))); },
                                 [](const GpuCase& c) { return "c = " + str(colourOf(c)); },
                                 "n_t = normalize(2 c - 1): each component of c in [0, 1] back to [-1, 1], then unit."};

glm::dvec3 displaced(const GpuCase& c, const glm::dvec3& along, double height, double kn) {
    return glm::dvec3(positionOf(c)) + kn * height * along;
}
glm::dvec3 unitNormalOf(const GpuCase& c) { return glm::normalize(glm::dvec3(displacementNormalOf(c))); }
const std::vector<Suspect<GpuCase>> kDisplacementSuspects = {
    {"displacedPosition returns the starter's p: the TODO, nothing moves.",
     [](const GpuCase& c) { return positionOf(c); }},
    {"displacement along the unnormalised normal: the normal given need not be unit length; p' = p + kn h "
     "normalize(normal).",
     [](const GpuCase& c) {
         return glm::vec3(displaced(c, glm::dvec3(displacementNormalOf(c)), heightOf(c), displacementKnOf(c)));
     }},
    {"kn left out: p' = p + kn h n, kn the height of the bumps in world units (h is only in [0, 1]).",
     [](const GpuCase& c) { return glm::vec3(displaced(c, unitNormalOf(c), heightOf(c), 1.0)); }},
    {"h left out: p' = p + kn h n, h the height map's value at the vertex.",
     [](const GpuCase& c) { return glm::vec3(displaced(c, unitNormalOf(c), 1.0, displacementKnOf(c))); }},
    {"moved inwards: p' = p + kn h n, out along the normal (the heights are above the surface).",
     [](const GpuCase& c) { return glm::vec3(displaced(c, -unitNormalOf(c), heightOf(c), displacementKnOf(c))); }},
};
// How far p' moved along n against kn h: the same, p' = p + kn h n.
const FunctionCheck kDisplacementCheck = withPlot(
    {"displacedPosition",
     [](const GpuCase& c) {
         return asResult(oracle::displacedPosition(glm::dvec3(positionOf(c)), glm::dvec3(displacementNormalOf(c)),
                                                   heightOf(c), displacementKnOf(c)));
     },
     [](const GpuCase& c) {
         return "p = " + str(positionOf(c)) + ", normal = " + str(displacementNormalOf(c)) + ", h = " + str(heightOf(c)) +
                ", kn = " + str(displacementKnOf(c));
     },
     "p' = p + kn h n, n = normalize(normal)."},
    {"kn h", "(p' − p) · n", "p' yours, n = normalize(normal); kn h when right", sameInEveryChannel([](const GpuCase& c) { return displacementKnOf(c) * heightOf(c); }),
     [](const GpuCase& c, const glm::vec4& result, int) {
         return float(glm::dot(glm::dvec3(glm::vec3(result)) - glm::dvec3(positionOf(c)), unitNormalOf(c)));
     },
     {kWholeResult}});

const FunctionCheck kTangentNormalCheck{
    "tangentSpaceNormal", [](const GpuCase& c) { return asResult(oracle::tangentSpaceNormal(dOf(c))); },
    [](const GpuCase& c) { return "d = (" + str(c.in[0].x) + ", " + str(c.in[0].y) + ")"; },
    "n_t = normalize(-dU, -dV, 1), TANGENT space."};

std::string likelyOf(const std::vector<Suspect<GpuCase>>& suspects, const GlslSeen& seen, const FunctionCheck& check) {
    return graded::likelyMistake(suspects, seen.cases, seen.got, check.expected, check.relativeTolerance,
                                 graded::MostOf::WrongResults);
}

// ---------------------------------------------------------------- the mortar's likely mistakes

// The share of a kind of line whose lit bevel is the darker one, for a kind to count as lit
// from the wrong side; below kNoContrast of its pairs with any contrast, it is flat.
constexpr float kWrongSide = 0.5f, kNoContrast = 0.2f;
std::string likelyMortarMistake(const MortarSeen& seen) {
    const auto share = [&](MortarLine k, const std::array<int, kMortarLines>& of) {
        return float(of[size_t(k)]) / float(seen.pairs[size_t(k)]);
    };
    const auto wrong = [&](MortarLine k) { return share(k, seen.darkTowards) >= kWrongSide; };
    const auto flat = [&](MortarLine k) { return share(k, seen.darkAway) + share(k, seen.darkTowards) < kNoContrast; };
    const std::array<MortarLine, kMortarLines> kinds = {MortarLine::VerticalLeftHalf, MortarLine::VerticalRightHalf,
                                                        MortarLine::HorizontalLeftHalf,
                                                        MortarLine::HorizontalRightHalf};
    const auto every = [&](const auto& is) { return std::all_of(kinds.begin(), kinds.end(), is); };
    if (every(flat)) return kZeroDifferences;
    if (every(wrong)) return "every groove is lit from the wrong side: " + kLeansTowardsTheRise;
    const auto onlyWrong = [&](std::vector<MortarLine> these) {
        return every(
            [&](MortarLine k) { return wrong(k) == (std::find(these.begin(), these.end(), k) != these.end()); });
    };
    // dU and dV swapped tilt each groove's bevels along it: on the left half towards the light
    // on the side away from it, on the mirrored half (u along -x) the other way.
    if (onlyWrong({MortarLine::VerticalLeftHalf, MortarLine::HorizontalLeftHalf})) return kSwappedOrTB;
    if (onlyWrong({MortarLine::HorizontalRightHalf}))
        return "the handedness ignored: on the mirrored half (tangent w = -1) B = cross(N, T) points down, along -v, "
               "so its horizontal grooves are lit from below. B = tangent.w cross(N, T).";
    return "";
}

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab07, HeightDifferencesAreTexelSteps, GlslSeen, seen) {
    return likelyOf(asSuspects(differenceSuspects(seen.maps)), seen, differenceCheck(seen.maps));
}
GRADED_DIAGNOSIS(Lab07, TangentSpaceNormalIsPerpendicularToSlopes, GlslSeen, seen) {
    return likelyOf(kTangentNormalSuspects, seen, kTangentNormalCheck);
}
GRADED_DIAGNOSIS(Lab07, TangentFrameIsTheSurfaceFrame, GlslSeen, seen) {
    return likelyOf(columnSuspects(), seen, kFrameCheck);
}
GRADED_DIAGNOSIS(Lab07, BumpNormalIsPerpendicularToTheBumps, GlslSeen, seen) {
    return likelyOf(chainSuspects(seen.maps), seen, bumpCheck(seen.maps));
}
GRADED_DIAGNOSIS(Lab07, FlatWithoutStrength, GlslSeen, seen) {
    return likelyOf(chainSuspects(seen.maps), seen, bumpCheck(seen.maps));
}
GRADED_DIAGNOSIS(Lab07, DecodeNormalUndoesTheEncoding, GlslSeen, seen) {
    return likelyOf(kDecodeSuspects, seen, kDecodeCheck);
}
GRADED_DIAGNOSIS(Lab07, DisplacedPositionMovesAlongTheNormal, GlslSeen, seen) {
    return likelyOf(kDisplacementSuspects, seen, kDisplacementCheck);
}
GRADED_DIAGNOSIS(Lab07, MortarDarkAwayFromLight, MortarSeen, seen) { return likelyMortarMistake(seen); }

// ---------------------------------------------------------------- the formulas

GRADED_TEST(Lab07, HeightDifferencesMatchFormula, 5) {
    // GL_LINEAR maps at any uv: the formula read through the GL spec's GL_LINEAR. llvmpipe weighs
    // the texels with 8 bits of the fraction: a difference of two heights is off by up to ~2/255.
    constexpr float kLinearTolerance = 4.0f / float(kMaxLevel);  // of (dU, dV) / (kh kn)
    constexpr float kLeastUv = -2.0f, kMostUv = 3.0f;
    graded::Random texels(kSeed + 100, graded::Random::Floats::Bits), random(kSeed + 101, graded::Random::Floats::Bits);
    const std::vector<GpuTexture> maps = makeHeightMaps(texels, TexelFilter::Linear);
    std::vector<GpuCase> cases;
    for (size_t m = 0; m < maps.size(); ++m)
        for (int i = 0; i < kCasesPerHeightMap; ++i)
            cases.push_back(
                {{glm::vec4(random.uniform(kLeastUv, kMostUv), random.uniform(kLeastUv, kMostUv), float(m), 0.0f),
                  glm::vec4(random.logUniform(kLeastKh, kMostKh), random.logUniform(kLeastKn, kMostKn), 0.0f, 0.0f)}});
    const auto got = graded::runStudent({kFile}, heightDifferencesBody(maps.size()), cases, maps);
    const auto want = [&](size_t i) { return differencesOf(cases[i], maps, oracle::linearHeight); };
    int wrong = 0;
    size_t shown = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::dvec2 off = glm::abs(glm::dvec2(glm::vec2(got[i])) - want(i)) / kKhKn(cases[i]);
        if (!(finite(got[i]) && std::max(off.x, off.y) <= kLinearTolerance) && wrong++ == 0) shown = i;
    }
    if (wrong == 0) return;
    // The likely mistake, from GL_NEAREST maps at uv inside texels, where the formula is exact.
    const HeightCases exact = makeNearestHeightCases(kSeed);
    const auto onNearest =
        graded::runStudent({kFile}, heightDifferencesBody(exact.maps.size()), exact.cases, exact.maps);
    const FunctionCheck check = differenceCheck(exact.maps);
    std::string likely =
        likelyOf(asSuspects(differenceSuspects(exact.maps)), GlslSeen{exact.cases, onNearest, exact.maps}, check);
    if (likely.empty() && agreesWithOracle(check, exact.cases, onNearest))
        likely =
            "heights read with texelFetch (or otherwise unfiltered), not texture(): right on GL_NEAREST maps, "
            "wrong on GL_LINEAR ones, so the map's own filtering (the lab's map is mipmapped) is lost. Read h(u, "
            "v) with texture(map, uv).r.";
    ADD_FAILURE() << "heightDifferences is wrong for " << wrong << " of " << cases.size()
                  << " texture coordinates on GL_LINEAR maps. For example " << describeHeightCase(cases[shown])
                  << ": expected (" << str(float(want(shown).x)) << ", " << str(float(want(shown).y)) << "), yours ("
                  << str(got[shown].x) << ", " << str(got[shown].y) << ")."
                  << (likely.empty() ? "" : "\nLikely mistake: " + likely)
                  << "\ndU = kh kn (h(u + 1/w, v) - h(u, v)), dV = kh kn (h(u, v + 1/h) - h(u, v)), h = texture(map, "
                     "uv).r, w x h = textureSize(map, 0).";
}

GRADED_TEST(Lab07, TangentSpaceNormalMatchesFormula, 3) {
    constexpr int kCases = 1024;
    constexpr float kMostDifference = 10.0f;
    graded::Random random(kSeed + 110, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    for (int i = 0; i < kCases; ++i)
        cases.push_back({{glm::vec4(random.uniform(-kMostDifference, kMostDifference),
                                    random.uniform(-kMostDifference, kMostDifference), 0.0f, 0.0f)}});
    const auto got = graded::runStudent({kFile}, "result = vec4(tangentSpaceNormal(in0.xy), 0.0);", cases);
    expectOk(graded::matchesOracleOrSuspect(kTangentNormalCheck, kTangentNormalSuspects, cases, got,
                                            graded::MostOf::WrongResults));
}

GRADED_TEST(Lab07, TangentFrameMatchesFormula, 5) {
    // Any normal and tangent: of any length, the tangent's part along the normal up to most of it.
    constexpr float kLeastAcross = 0.3f;  // of the tangent's length, perpendicular to the normal
    graded::Random random(kSeed + 120, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    while (int(cases.size()) < 3 * kFrames) {
        const glm::vec3 normal = random.unit() * random.logUniform(kLeastLength, kMostLength);
        const glm::vec3 tangent = random.unit() * random.logUniform(kLeastLength, kMostLength);
        if (glm::length(glm::cross(glm::normalize(normal), tangent)) < kLeastAcross * glm::length(tangent)) continue;
        const float w = random.chance(0.5f) ? 1.0f : -1.0f;
        for (int column = 0; column < 3; ++column)
            cases.push_back(
                {{glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(normal, float(column)), glm::vec4(tangent, w)}});
    }
    const auto got = graded::runStudent({kFile}, "result = vec4(tangentFrame(in2.xyz, in3)[int(in2.w)], 0.0);", cases);
    expectOk(graded::matchesOracleOrSuspect(kFrameCheck, columnSuspects(), cases, got, graded::MostOf::WrongResults));
}

GRADED_TEST(Lab07, BumpNormalMatchesFormula, 4) {
    // The nearest maps' cases (exact heights) with any normal and tangent.
    constexpr float kLeastAcross = 0.3f;
    HeightCases c = makeNearestHeightCases(kSeed + 130);
    graded::Random random(kSeed + 131, graded::Random::Floats::Bits);
    for (GpuCase& k : c.cases) {
        glm::vec3 normal, tangent;
        do {
            normal = random.unit() * random.logUniform(kLeastLength, kMostLength);
            tangent = random.unit() * random.logUniform(kLeastLength, kMostLength);
        } while (glm::length(glm::cross(glm::normalize(normal), tangent)) < kLeastAcross * glm::length(tangent));
        k.in[2] = glm::vec4(normal, 0.0f);
        k.in[3] = glm::vec4(tangent, random.chance(0.5f) ? 1.0f : -1.0f);
    }
    const auto got = graded::runStudent({kFile}, bumpNormalBody(c.maps.size()), c.cases, c.maps);
    expectOk(graded::matchesOracleOrSuspect(bumpCheck(c.maps), chainSuspects(c.maps), c.cases, got,
                                            graded::MostOf::WrongResults));
}

GRADED_TEST(Lab07, DecodeNormalMatchesFormula, 3) {
    constexpr int kCases = 1024;
    graded::Random random(kSeed + 140, graded::Random::Floats::Bits);
    std::vector<GpuCase> cases;
    while (int(cases.size()) < kCases) {
        const glm::vec3 c(random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f));
        if (glm::length(2.0f * c - 1.0f) >= kLeastDecodedLength) cases.push_back({{glm::vec4(c, 0.0f)}});
    }
    const auto got = graded::runStudent({kFile}, "result = vec4(decodeNormal(in0.rgb), 0.0);", cases);
    expectOk(graded::matchesOracleOrSuspect(kDecodeCheck, kDecodeSuspects, cases, got, graded::MostOf::WrongResults));
}

GRADED_TEST(Lab07, DisplacedPositionMatchesFormula, 3) {
    graded::Random random(kSeed + 150, graded::Random::Floats::Bits);
    const std::vector<GpuCase> cases = makeDisplacementCases(random);
    const auto got =
        graded::runStudent({kFile}, "result = vec4(displacedPosition(in0.xyz, in1.xyz, in0.w, in1.w), 0.0);", cases);
    expectOk(graded::matchesOracleOrSuspect(kDisplacementCheck, kDisplacementSuspects, cases, got,
                                            graded::MostOf::WrongResults));
}

}  // namespace hidden_lab07_bump_glsl
