// Lab 07 — 凹凸贴图 Bump mapping, the C++ part's hidden graded tests: computeTangents
// (labs/07_bump_mapping/tangents.h), run as public/lab07_tangents.h says, against tangents.h's
// formula computed here in double precision: per triangle T = f (dv2 E1 − dv1 E2) and
// B = f (du1 E2 − du2 E1), f = 1/det, skipped where det = 0, summed unnormalised per vertex;
// per vertex Gram-Schmidt against the unit normal, w from the sign of cross(N, T)·sumB, the
// fallback where t has no direction. On random meshes (normals that are not the faces', uvs
// stretched, sheared and mirrored, triangles without uv area, unused vertices) and on the
// lab's own meshes. A wrong answer is matched against the typical mistakes, which the message
// then names; so are the answers of the public tests (public/lab07_tangents.cpp), as their
// diagnoses (grading/diagnosis.h). These tests are 16 of the C++ part's 40 points. Every
// vector is in the mesh's OBJECT space.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "07_bump_mapping/tangents.h"
#include "diagnosis.h"
#include "graded_random.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab07_tangents.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab07_tangents {

namespace {

using namespace grading;
using namespace lab07;
using glm::dvec2;

constexpr std::uint32_t kSeed = 20200325;
// The student's unit T, in float, is within ~1e-6 of the formula's in double on these meshes:
// each sum is at least kMinShare of the sum of its terms' lengths, t at least kMinShare of
// sumT, and every triangle's uvs and corners at least kMinSine from collinear, so float
// rounding (6e-8 relative) is amplified at most ~100 times. The mistakes named below move
// some T of each mesh that catches them by 1e-2 or more.
constexpr double kTangentTolerance = 1e-4;
constexpr double kMinShare = 0.2;
constexpr double kMinSine = 0.1;

// ---------------------------------------------------------------- the formula and the mistakes

// tangents.h's rule, and the typical ways to get it wrong (to name them in messages).
enum class Rule {
    Contract,
    NotOrthogonalised,           // T = normalize(sumT)
    NotNormalised,               // T = t, not t/|t|
    TriangleTangentsNormalised,  // each triangle's T and B normalised before summing
    DvExchanged,                 // T = f (dv1 E1 − dv2 E2)
    TAlongV,                     // T and B exchanged
    AbsDeterminant,              // f = 1/|det|
    NotDividedByDeterminant,     // f = 1
    AlwaysRightHanded,           // w = +1
    HandednessFlipped,           // w = −(tangents.h's w)
    GramSchmidtAdds,             // t = sumT + (N·sumT) N
    DetZeroNotSkipped,           // f = 1/0: NaN at the triangle's vertices
    NoFallback,                  // t/|t| where t = 0: NaN, or (0, 0, 0)
    BitangentOfLastFace,         // sumB = B of the last triangle (=, not +=): w from that one
};

// What a rule gives a vertex.
enum class Kind {
    Frame,     // the tangent `t` (unit unless NotNormalised) and handedness `w`
    Fallback,  // any unit T perpendicular to N, w = +1
    Broken,    // NaN or Inf, or what a fallback that catches NaN gives
    Missing,   // NaN, or no direction at all
};
struct Expected {
    Kind kind = Kind::Fallback;
    dvec3 t{0.0};
    float w = 1.0f;
};

struct Sums {
    std::vector<dvec3> t, b;
    std::vector<double> termLengths;  // Σ|T_i| per vertex, for conditioning
    std::vector<bool> broken;         // in a triangle without uv area that the rule does not skip
};

Sums sumsOf(const Mesh& mesh, Rule rule) {
    const std::size_t n = mesh.positions.size();
    Sums sums{std::vector<dvec3>(n, dvec3(0.0)), std::vector<dvec3>(n, dvec3(0.0)), std::vector<double>(n, 0.0),
              std::vector<bool>(n, false)};
    for (std::size_t triangle = 0; triangle < mesh.triangles(); ++triangle) {
        const std::uint32_t* v = &mesh.indices[3 * triangle];
        const double det = uvDeterminant(mesh, triangle);
        if (det == 0.0) {
            if (rule == Rule::DetZeroNotSkipped)
                for (int k = 0; k < 3; ++k) sums.broken[v[k]] = true;
            continue;
        }
        const dvec3 e1 = dvec3(mesh.positions[v[1]]) - dvec3(mesh.positions[v[0]]);
        const dvec3 e2 = dvec3(mesh.positions[v[2]]) - dvec3(mesh.positions[v[0]]);
        const dvec2 d1 = dvec2(mesh.uvs[v[1]]) - dvec2(mesh.uvs[v[0]]);
        const dvec2 d2 = dvec2(mesh.uvs[v[2]]) - dvec2(mesh.uvs[v[0]]);
        const double f = rule == Rule::NotDividedByDeterminant ? 1.0
                         : rule == Rule::AbsDeterminant        ? 1.0 / std::abs(det)
                                                               : 1.0 / det;
        dvec3 t = rule == Rule::DvExchanged ? f * (d1.y * e1 - d2.y * e2) : f * (d2.y * e1 - d1.y * e2);
        dvec3 b = f * (d1.x * e2 - d2.x * e1);
        if (rule == Rule::TAlongV) std::swap(t, b);
        if (rule == Rule::TriangleTangentsNormalised) t = glm::normalize(t), b = glm::normalize(b);
        for (int k = 0; k < 3; ++k) {
            sums.t[v[k]] += t, sums.termLengths[v[k]] += glm::length(t);
            if (rule == Rule::BitangentOfLastFace) sums.b[v[k]] = b;
            else sums.b[v[k]] += b;
        }
    }
    return sums;
}

std::vector<Expected> tangentsBy(const Mesh& mesh, Rule rule = Rule::Contract) {
    const Sums sums = sumsOf(mesh, rule);
    std::vector<Expected> frames(mesh.positions.size());
    for (std::size_t v = 0; v < frames.size(); ++v) {
        if (sums.broken[v]) {
            frames[v].kind = Kind::Broken;
            continue;
        }
        const dvec3 n(mesh.normals[v]), sumT = sums.t[v];
        const dvec3 t = rule == Rule::NotOrthogonalised ? sumT
                        : rule == Rule::GramSchmidtAdds ? sumT + glm::dot(n, sumT) * n
                                                        : sumT - glm::dot(n, sumT) * n;
        const double length = glm::length(t);
        if (!(length > double(kNoDirection) * glm::length(sumT))) {
            frames[v].kind = rule == Rule::NoFallback ? Kind::Missing : Kind::Fallback;
            continue;
        }
        const float w = glm::dot(glm::cross(n, t / length), sums.b[v]) < 0.0 ? -1.0f : 1.0f;
        frames[v] = {Kind::Frame, rule == Rule::NotNormalised ? t : t / length,
                     rule == Rule::AlwaysRightHanded   ? 1.0f
                     : rule == Rule::HandednessFlipped ? -w
                                                       : w};
    }
    return frames;
}

bool follows(const Expected& expected, const vec3& normal, const vec4& got) {
    switch (expected.kind) {
        case Kind::Frame: {
            if (!finite(got) || got.w != expected.w) return false;
            const double tolerance = kTangentTolerance * std::max(1.0, glm::length(expected.t));
            for (int i = 0; i < 3; ++i)
                if (!(std::abs(double(got[i]) - expected.t[i]) <= tolerance)) return false;
            return true;
        }
        case Kind::Fallback:
            return fallbackProblem(normal, got).empty();
        case Kind::Broken:
            return !finite(got) || fallbackProblem(normal, got).empty();
        case Kind::Missing:
            return !finite(got) || glm::length(dvec3(got)) <= kFrameTolerance;
    }
    return false;
}

struct Mistake {
    Rule rule;
    const char* message;
};
const Mistake kMistakes[] = {
    {Rule::NotOrthogonalised,
     "your T is normalize(sumT): it is not made perpendicular to N first. Gram-Schmidt, t = sumT − (N·sumT) N, "
     "then T = t/|t|: a vertex normal is not its triangles' normal (smooth shading averages it), so sumT leans out "
     "of the vertex's tangent plane and TBN would not be orthonormal."},
    {Rule::NotNormalised,
     "your T is t = sumT − (N·sumT) N, not divided by its length: T = t/|t| is a unit vector (TBN is orthonormal)."},
    {Rule::TriangleTangentsNormalised,
     "you normalised each triangle's T (and B) before adding them: tangents.h sums T = f (dv2 E1 − dv1 E2) as it "
     "is, unnormalised: a triangle counts by how far the texture stretches over it, |dP/du|. Only the vertex's t "
     "is normalised, at the end."},
    {Rule::DvExchanged,
     "your dv1 and dv2 are exchanged: T = f (dv2 E1 − dv1 E2), E1 with the OTHER edge's dv. Solve E1 = du1 T + "
     "dv1 B, E2 = du2 T + dv2 B for T: the first times dv2 minus the second times dv1 leaves det T."},
    {Rule::TAlongV,
     "your T and B are exchanged: T = f (dv2 E1 − dv1 E2) is dP/du, along +u of the texture; f (du1 E2 − du2 E1) "
     "is B, dP/dv, along +v."},
    {Rule::AbsDeterminant,
     "you divided by |det|: f = 1/det keeps its sign. Where the texture is mirrored det < 0, and that sign turns T "
     "and B round; the frame is then left-handed (w = −1)."},
    {Rule::NotDividedByDeterminant,
     "your T and B are not divided by det (f = 1/det is missing): where the texture is mirrored det < 0 and f's "
     "sign turns T and B round; its size weights each triangle's T too."},
    {Rule::AlwaysRightHanded,
     "your w is always +1: where the texture is mirrored (as symmetric models share one texture) the frame is "
     "left-handed, w = −1 where cross(N, T)·sumB < 0, so that B = w cross(N, T) points along +v."},
    {Rule::HandednessFlipped,
     "your w has the wrong sign: w = −1 where cross(N, T)·sumB < 0, +1 elsewhere, so that B = w cross(N, T) points "
     "along sumB, +v; yours is the other way round (cross(T, N) for cross(N, T)?)."},
    {Rule::GramSchmidtAdds,
     "your Gram-Schmidt adds N's part instead of taking it away: t = sumT − (N·sumT) N is perpendicular to N."},
    {Rule::DetZeroNotSkipped,
     "you did not skip the triangles without uv area (det = 0: uvs equal or on a line): f = 1/det is infinite "
     "there, and NaN reaches their vertices. Skip them: they add nothing."},
    {Rule::BitangentOfLastFace,
     "your w follows the B of only the last triangle around the vertex: sumB must SUM every triangle's B = f (du1 E2 "
     "− du2 E1), as sumT sums T (each = overwrote it instead of +=). Where a vertex's triangles disagree (a uv "
     "mirror seam), w = −1 only where cross(N, T)·sumB < 0 for the sum."},
    {Rule::NoFallback,
     "you have no fallback where t has no direction: a vertex no triangle with uv area uses (sumT = 0), or whose "
     "normal lies along sumT, gets t/|t| = 0/0 = NaN or no direction. Give it any unit vector perpendicular to N "
     "and w = +1."},
};
const char* const kStarter =
    "your tangents are all (0, 0, 0, 0), the starter's: computeTangents is still to be written (tangents.h).";

// The typical mistake whose tangents these are (kMistakes), "" when none is or they are right.
std::string namedMistake(const Mesh& mesh, const std::vector<vec4>& got) {
    if (got.size() != mesh.positions.size() || got.empty()) return "";
    if (std::all_of(got.begin(), got.end(), [](const vec4& t) { return t == vec4(0.0f); })) return kStarter;
    const std::vector<Expected> right = tangentsBy(mesh);
    std::vector<bool> wrong(got.size());
    std::size_t wrongCount = 0;
    for (std::size_t v = 0; v < got.size(); ++v) wrongCount += wrong[v] = !follows(right[v], mesh.normals[v], got[v]);
    if (wrongCount == 0) return "";
    std::string best;
    std::size_t bestCount = 0;
    for (const Mistake& mistake : kMistakes) {
        const std::vector<Expected> suspect = tangentsBy(mesh, mistake.rule);
        std::size_t all = 0, ofWrong = 0;
        for (std::size_t v = 0; v < got.size(); ++v)
            if (follows(suspect[v], mesh.normals[v], got[v])) ++all, ofWrong += wrong[v];
        if (double(ofWrong) >= graded::kExplainedShare * double(wrongCount) && all > bestCount)
            best = mistake.message, bestCount = all;
    }
    return best;
}

std::string describe(const Expected& expected) {
    if (expected.kind == Kind::Frame)
        return "T = " + str(vec3(expected.t)) + " and w = " + handedness(expected.w) + " (tangents.h's formula)";
    return "the fallback frame (any unit T perpendicular to N, w = +1: t has no direction here)";
}

// Runs the student's computeTangents on the meshes, in one run, and compares with the formula.
void expectFormula(const std::vector<Mesh>& meshes, const std::string& statement) {
    std::vector<std::vector<Expected>> frames;
    for (const Mesh& mesh : meshes) frames.push_back(tangentsBy(mesh));
    expectTangents(
        meshes,
        [&](std::size_t m, const Answers&) -> VertexRule {
            return [&mesh = meshes[m], &want = frames[m]](std::uint32_t v, const vec4& got) {
                return follows(want[v], mesh.normals[v], got) ? std::string() : describe(want[v]);
            };
        },
        statement, namedMistake);
}

// ---------------------------------------------------------------- the meshes

// The grader's own meshes must keep the conditions kTangentTolerance rests on; a mesh that
// does not is a bug of the grader.
Mesh conditioned(Mesh mesh) {
    const auto fail = [&](const std::string& what) {
        throw std::logic_error(mesh.name + ": " + what + " is too close to degenerate for kTangentTolerance");
    };
    for (std::size_t t = 0; t < mesh.triangles(); ++t) {
        const std::uint32_t* v = &mesh.indices[3 * t];
        const double det = uvDeterminant(mesh, t);
        if (det == 0.0) continue;
        const dvec2 d1 = dvec2(mesh.uvs[v[1]]) - dvec2(mesh.uvs[v[0]]),
                    d2 = dvec2(mesh.uvs[v[2]]) - dvec2(mesh.uvs[v[0]]);
        const dvec3 e1 = dvec3(mesh.positions[v[1]]) - dvec3(mesh.positions[v[0]]);
        const dvec3 e2 = dvec3(mesh.positions[v[2]]) - dvec3(mesh.positions[v[0]]);
        if (std::abs(det) < kMinSine * glm::length(d1) * glm::length(d2) ||
            glm::length(glm::cross(e1, e2)) < kMinSine * glm::length(e1) * glm::length(e2))
            fail("triangle " + std::to_string(t));
    }
    const Sums sums = sumsOf(mesh, Rule::Contract);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const dvec3 n(mesh.normals[v]), t = sums.t[v] - glm::dot(n, sums.t[v]) * n;
        if (sums.termLengths[v] == 0.0) continue;  // the fallback, exactly: sumT = 0
        const bool cancelled = glm::length(sums.t[v]) < kMinShare * sums.termLengths[v];
        const bool alongNormal = glm::length(t) < kMinShare * glm::length(sums.t[v]);
        const bool handednessTie =
            std::abs(glm::dot(glm::cross(n, glm::normalize(t)), sums.b[v])) < kMinShare * glm::length(sums.b[v]);
        if (cancelled || alongNormal || handednessTie) fail("vertex " + std::to_string(v));
    }
    return mesh;
}

// Random numbers that are the same with every C++ library, from kSeed + `stream`.
graded::Random makeRandom(std::uint32_t stream) {
    return graded::Random(kSeed + stream, graded::Random::Floats::Bits, graded::Random::Units::Angles);
}

// A patch: a grid of columns x rows cells in a random place and orientation, its corners
// jittered and raised, each cell split along a random diagonal; its uvs a random stretch,
// shear and turn of the grid (u → −u where `mirrored`), jittered on their own; its normals the
// patch's up leaning by up to atan(kMaxLean) in random directions: not the faces' normals.
Mesh patch(graded::Random& random, int columns, int rows, bool mirrored) {
    constexpr float kPlaceExtent = 3.0f, kJitter = 0.2f, kMaxHeight = 0.4f;  // cells
    constexpr float kMaxLean = 0.8f;                                         // tan of the largest lean
    constexpr float kMinUvScale = 0.05f, kMaxUvScale = 0.5f;                 // uv units per cell
    constexpr float kMaxStretch = 3.0f, kMaxShear = 0.4f;                    // v's scale to u's, and u's slant along j
    constexpr float kMaxUvOffset = 3.0f;
    const vec3 up = random.unit(), ex = random.perpendicular(up);
    const vec3 ey = glm::cross(up, ex);  // right-handed: ex × ey = up
    const vec3 origin = random.point(kPlaceExtent);
    const float angle = random.uniform(0.0f, glm::two_pi<float>());
    const float su = random.logUniform(kMinUvScale, kMaxUvScale);
    const float sv = su * random.logUniform(1.0f / kMaxStretch, kMaxStretch);
    const float shear = random.uniform(-kMaxShear, kMaxShear);
    const glm::mat2 turn(std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle));
    const glm::mat2 uvOfCell = turn * glm::mat2(su, 0.0f, shear * su, sv);  // columns: per cell in i, in j
    const vec2 offset(random.uniform(-kMaxUvOffset, kMaxUvOffset), random.uniform(-kMaxUvOffset, kMaxUvOffset));
    Mesh mesh{"", {}, {}, {}, {}};
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= columns; ++i) {
            const vec2 at(float(i) + random.uniform(-kJitter, kJitter), float(j) + random.uniform(-kJitter, kJitter));
            mesh.positions.push_back(origin + at.x * ex + at.y * ey + random.uniform(-kMaxHeight, kMaxHeight) * up);
            const vec2 cell(float(i) + random.uniform(-kJitter, kJitter), float(j) + random.uniform(-kJitter, kJitter));
            vec2 uv = offset + uvOfCell * cell;
            if (mirrored) uv.x = -uv.x;
            mesh.uvs.push_back(uv);
            mesh.normals.push_back(glm::normalize(up + random.uniform(0.0f, kMaxLean) * random.perpendicular(up)));
        }
    const auto at = [columns](int i, int j) { return std::uint32_t(j * (columns + 1) + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (random.chance(0.5f))
                mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
            else
                mesh.indices.insert(mesh.indices.end(), {a, b, d, b, c, d});
        }
    return mesh;
}

// `count` vertices no triangle uses, anywhere, with any normals and uvs.
void addUnused(graded::Random& random, Mesh& mesh, int count) {
    constexpr float kExtent = 3.0f;
    for (int k = 0; k < count; ++k) {
        mesh.positions.push_back(random.point(kExtent));
        mesh.normals.push_back(random.unit());
        mesh.uvs.push_back(vec2(random.uniform(-kExtent, kExtent), random.uniform(-kExtent, kExtent)));
    }
}

// Triangles without uv area (det = 0 exactly, in float too, with or without fused
// multiply-adds): three new vertices with one uv; three new ones with uvs on a line (steps of
// 1/16: every difference and product exact); and two vertices of the mesh with a new one that
// has the first one's uv, so that det has a zero factor in each of its products.
void addWithoutUvArea(graded::Random& random, Mesh& mesh) {
    constexpr float kExtent = 3.0f, kStep = 1.0f / 16.0f;
    constexpr int kMaxSteps = 16;
    const auto steps = [&] { return kStep * std::floor(random.uniform(-kMaxSteps, kMaxSteps)); };
    const auto vertex = [&](const vec2& uv) {
        mesh.positions.push_back(random.point(kExtent));
        mesh.normals.push_back(random.unit());
        mesh.uvs.push_back(uv);
        return std::uint32_t(mesh.positions.size() - 1);
    };
    const auto existing = [&] { return std::uint32_t(random.uniform(0.0f, 1.0f) * float(mesh.positions.size())); };
    const vec2 squeezed(random.uniform(-kExtent, kExtent), random.uniform(-kExtent, kExtent));
    const std::uint32_t p0 = vertex(squeezed), p1 = vertex(squeezed), p2 = vertex(squeezed);
    const vec2 start(steps(), steps()), step(steps(), steps());
    const std::uint32_t l0 = vertex(start), l1 = vertex(start + step), l2 = vertex(start + 3.0f * step);
    const std::uint32_t a = existing(), c = existing();
    const std::uint32_t copy = vertex(mesh.uvs[a]);
    mesh.indices.insert(mesh.indices.end(), {p0, p1, p2, l0, l1, l2, a, copy, c, copy, c, a});
}

struct PatchSize {
    int columns, rows;
    bool mirrored;
};
// A random mesh of patches (none sharing a vertex), drawn from makeRandom(stream), and with
// `extras`, triangles without uv area and unused vertices among them.
// Three triangles in the plane z = 0 (normals +z) around vertex 0: uv = (x, y) on the first
// two (T = +x, B = +y), uv = (x, −y) on the last (v mirrored: T = +x, B = −y). sumB at vertex
// 0 is +y, so its frame is right-handed (w = +1) though its last triangle's B alone says −1;
// vertices 5 and 6, in the mirrored triangle only, are left-handed (w = −1). Object space.
Mesh mirroredInVLast() {
    Mesh mesh{"three triangles around vertex 0 in the plane z = 0, the last with v mirrored (uv = (x, -y)): "
              "sumB at vertex 0 is B + B - B",
              {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0.5f, -1, 0}, {1, -0.5f, 0}},
              std::vector<vec3>(7, vec3(0, 0, 1)),
              {{0, 0}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {0.5f, 1}, {1, 0.5f}},
              {0, 1, 2, 0, 3, 4, 0, 5, 6}};
    return conditioned(mesh);
}

Mesh randomMesh(std::uint32_t stream, const std::string& name, const std::vector<PatchSize>& patches, bool extras) {
    constexpr int kUnusedFirst = 2, kUnusedBetween = 1, kUnusedLast = 3;
    graded::Random random = makeRandom(stream);
    Mesh mesh{name + " (seed " + std::to_string(kSeed + stream) + ")", {}, {}, {}, {}};
    if (extras) addUnused(random, mesh, kUnusedFirst);
    for (const PatchSize& p : patches) {
        append(mesh, patch(random, p.columns, p.rows, p.mirrored));
        if (extras) addUnused(random, mesh, kUnusedBetween), addWithoutUvArea(random, mesh);
    }
    if (extras) addUnused(random, mesh, kUnusedLast);
    return conditioned(mesh);
}

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab07, OneTangentPerVertex, TangentsSeen, seen) { return namedMistake(seen.mesh, seen.tangents); }
GRADED_DIAGNOSIS(Lab07, ProperTangentFrames, TangentsSeen, seen) { return namedMistake(seen.mesh, seen.tangents); }
GRADED_DIAGNOSIS(Lab07, TangentsFollowTheParametrisation, TangentsSeen, seen) {
    return namedMistake(seen.mesh, seen.tangents);
}
GRADED_DIAGNOSIS(Lab07, MirroredUvsAreLeftHanded, TangentsSeen, seen) { return namedMistake(seen.mesh, seen.tangents); }
GRADED_DIAGNOSIS(Lab07, DegenerateUvsAddNothing, TangentsSeen, seen) { return namedMistake(seen.mesh, seen.tangents); }
GRADED_DIAGNOSIS(Lab07, UnusedVerticesGetAFrame, TangentsSeen, seen) { return namedMistake(seen.mesh, seen.tangents); }
GRADED_DIAGNOSIS(Lab07, ObjModelFrames, TangentsSeen, seen) { return namedMistake(seen.mesh, seen.tangents); }

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab07, FormulaOnRandomMeshes, 6) {
    expectFormula({randomMesh(1, "a random patch of 2 x 1 cells", {{2, 1, false}}, false),
                   randomMesh(2, "a random patch of 5 x 4 cells", {{5, 4, false}}, false),
                   randomMesh(3, "three random patches of 3 x 3, 6 x 2 and 4 x 5 cells",
                              {{3, 3, false}, {6, 2, false}, {4, 5, false}}, false)},
                  "tangents.h's formula: per triangle T = f (dv2 E1 − dv1 E2), B = f (du1 E2 − du2 E1), f = 1/det, "
                  "summed unnormalised at its vertices; per vertex Gram-Schmidt t = sumT − (N·sumT) N (these "
                  "normals are not the triangles'), T = t/|t|, w = −1 where cross(N, T)·sumB < 0");
}

GRADED_TEST(Lab07, MirroredDegenerateAndUnused, 5) {
    expectFormula({randomMesh(4,
                              "two random patches, the second with u mirrored, among triangles without uv "
                              "area and vertices no triangle uses",
                              {{4, 3, false}, {3, 4, true}}, true),
                   randomMesh(5,
                              "three random patches with u mirrored, among triangles without uv area and "
                              "vertices no triangle uses",
                              {{2, 2, true}, {5, 3, true}, {3, 1, true}}, true),
                   mirroredInVLast()},
                  "tangents.h's formula, where the texture is mirrored too (det < 0: f = 1/det turns T and B round, "
                  "and the frame is left-handed, w = −1); a triangle without uv area (det = 0) adds nothing; where t "
                  "has no direction the fallback frame (any unit T perpendicular to N, w = +1)");
}

GRADED_TEST(Lab07, LabMeshes, 5) {
    expectFormula({conditioned(wall().mesh), conditioned(sphere().mesh), conditioned(mirroredSphere().mesh),
                   conditioned(torus().mesh), conditioned(vase().mesh)},
                  "tangents.h's formula on the meshes the lab draws: T and B of every triangle, summed unnormalised "
                  "(each counts by |dP/du|, how far the texture stretches over it), Gram-Schmidt against the vertex "
                  "normal, w = −1 where cross(N, T)·sumB < 0");
}

}  // namespace hidden_lab07_tangents
