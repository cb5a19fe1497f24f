// Lab 04 — 着色频率 Shading frequencies, the C++ part's hidden graded tests: computeVertexNormals
// (labs/04_shading_frequency/vertex_normals.h), run as public/lab04_vertex_normals.h says, on
// meshes where vertices share faces of every size and slope. Every answer is compared with the
// lecture's "simple scheme", computed here in double precision: N_v = ΣN_i/‖ΣN_i‖ over the unit
// normals N_i of the non-degenerate faces around v. A wrong answer is matched against the
// typical mistakes, which the message then names; so are the answers of the public tests
// (public/lab04_vertex_normals.cpp: one normal per vertex, unit length, unused vertices and
// zero-area faces change nothing, cancelling normals, a single triangle), as their diagnoses
// (grading/diagnosis.h). These tests are 24 of the C++ part's 40 points. The GLSL part of lab 04
// (60 points) is lab04_shading_frequency.cpp and public/lab04_shading_frequency.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "geometry/mesh.h"
#include "harness.h"
#include "public/lab04_vertex_normals.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab04_vertex_normals {

namespace {

using namespace grading;
using namespace lab04;

constexpr std::uint32_t kSeed = 20200311;
// No face of these meshes is nearly degenerate: a face has exactly zero area, or both
// ‖(b−a)×(c−a)‖ and the sine of its angle at a above these (the least here: 0.057 and 0.26),
// so that whatever epsilon a student's "is it degenerate?" uses, the answer is the same.
constexpr double kMinFaceCross = 1e-2;
constexpr double kMinFaceSine = 1e-2;
// vertex_normals.h's rule: a face is degenerate when the sine of the angle between its edges
// b − a and c − a is below this (zero area within float rounding), at every size.
constexpr double kDegenerateSine = 1e-6;

// ---------------------------------------------------------------- the oracle and the mistakes

// The lecture's simple scheme, and the typical ways to get it wrong (to name them in messages).
enum class Scheme {
    Lecture,
    NotNormalised,              // ΣN_i
    AreaWeighted,               // Σ(b−a)×(c−a), normalised
    AreaWeightedNotNormalised,  // Σ(b−a)×(c−a)
    Inward,                     // −N_v: wrong winding
    FirstFaceOnly,              // N of the first face that uses v
    DegenerateByCrossLength,    // degenerate when ‖(b−a)×(c−a)‖ < 1e-6, without the edges' lengths
    LastFaceOnly,               // each face overwrites: N of the last face
    WeldedByPosition,           // the faces of every vertex at the same position
};

dvec3 corner(const Mesh& mesh, std::size_t triangle, int k) {
    return dvec3(mesh.positions[mesh.indices[3 * triangle + std::size_t(k)]]);
}

// Whether every index of the triangle names a vertex (vertex_normals.h: else it is no face).
bool inRange(const Mesh& mesh, std::size_t triangle) {
    for (int k = 0; k < 3; ++k)
        if (mesh.indices[3 * triangle + std::size_t(k)] >= mesh.positions.size()) return false;
    return true;
}

// (b−a)×(c−a): exact in double for float positions, so zero exactly when the face has no area.
dvec3 faceCross(const Mesh& mesh, std::size_t triangle) {
    const dvec3 a = corner(mesh, triangle, 0);
    return glm::cross(corner(mesh, triangle, 1) - a, corner(mesh, triangle, 2) - a);
}

bool degenerate(const Mesh& mesh, std::size_t triangle) { return faceCross(mesh, triangle) == dvec3(0.0); }

// vertex_normals.h's degenerate: the sine between the edges below kDegenerateSine (exactly
// zero included); by the mistake, the cross product's length below it, whatever the edges.
bool noNormal(const Mesh& mesh, std::size_t triangle, Scheme scheme) {
    const dvec3 cross = faceCross(mesh, triangle);
    if (cross == dvec3(0.0)) return true;
    const double length = glm::length(cross);
    if (scheme == Scheme::DegenerateByCrossLength) return length < kDegenerateSine;
    const double edges = glm::length(corner(mesh, triangle, 1) - corner(mesh, triangle, 0)) *
                         glm::length(corner(mesh, triangle, 2) - corner(mesh, triangle, 0));
    return length < kDegenerateSine * edges;
}

dvec3 normalisedOrZero(const dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 ? v / length : dvec3(0.0);
}

// Sums the faces of the vertices that share a position, for every one of them.
std::vector<dvec3> weldedSums(const Mesh& mesh, const std::vector<dvec3>& sums) {
    std::map<std::tuple<float, float, float>, dvec3> byPosition;
    auto key = [](const vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
    for (std::size_t v = 0; v < sums.size(); ++v) byPosition[key(mesh.positions[v])] += sums[v];
    std::vector<dvec3> welded(sums.size());
    for (std::size_t v = 0; v < sums.size(); ++v) welded[v] = byPosition[key(mesh.positions[v])];
    return welded;
}

std::vector<dvec3> vertexNormals(const Mesh& mesh, Scheme scheme = Scheme::Lecture) {
    const bool areaWeighted = scheme == Scheme::AreaWeighted || scheme == Scheme::AreaWeightedNotNormalised;
    std::vector<dvec3> sums(mesh.positions.size(), dvec3(0.0));
    std::vector<bool> seen(mesh.positions.size(), false);
    for (std::size_t t = 0; t < mesh.triangles(); ++t) {
        if (!inRange(mesh, t)) continue;  // an index outside positions: not a face
        const dvec3 cross = faceCross(mesh, t);
        if (noNormal(mesh, t, scheme)) continue;  // a degenerate face has no normal and adds nothing
        dvec3 face = areaWeighted ? cross : glm::normalize(cross);
        if (scheme == Scheme::Inward) face = -face;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + std::size_t(k)];
            if (scheme == Scheme::LastFaceOnly || (scheme == Scheme::FirstFaceOnly && !seen[v])) sums[v] = face;
            else if (scheme != Scheme::FirstFaceOnly) sums[v] += face;
            seen[v] = true;
        }
    }
    if (scheme == Scheme::WeldedByPosition) sums = weldedSums(mesh, sums);
    if (scheme == Scheme::NotNormalised || scheme == Scheme::AreaWeightedNotNormalised) return sums;
    for (dvec3& n : sums) n = normalisedOrZero(n);
    return sums;
}

struct Diagnosis {
    Scheme scheme;
    const char* message;
};
const Diagnosis kMistakes[] = {
    {Scheme::NotNormalised,
     "Your normals are ΣN_i, not normalised at the end: divide the sum by its length, N_v = ΣN_i/‖ΣN_i‖."},
    {Scheme::AreaWeighted,
     "Your normals are area-weighted: you summed the face normals (b−a)×(c−a) without normalising them, and their "
     "length is twice the triangle's area, so big faces count more. That is a different scheme, also common, but "
     "not the lecture's simple one: normalise each face normal N_i first, so that every face around the vertex "
     "counts the same."},
    {Scheme::AreaWeightedNotNormalised,
     "Your normals are Σ(b−a)×(c−a): neither the face normals N_i were normalised before summing (that would be "
     "area-weighted) nor the sum at the end."},
    {Scheme::Inward,
     "Your normals point inward (wrong winding): a triangle (a, b, c) is counter-clockwise seen from outside, so "
     "its outward normal is (b−a)×(c−a); (c−a)×(b−a) points inward."},
    {Scheme::FirstFaceOnly,
     "Your normals are the normal of only the first face around each vertex: N_v sums the unit normals N_i of "
     "every face that uses the vertex."},
    {Scheme::DegenerateByCrossLength,
     "Your test for a degenerate face compares ‖(b−a)×(c−a)‖ with a fixed number: the cross product grows with the "
     "square of the face's size, so a small face with an area counts as degenerate and a big face of zero area "
     "(within float rounding) does not. Compare the sine between the edges, ‖(b−a)×(c−a)‖/(‖b−a‖‖c−a‖), with 1e-6 "
     "(vertex_normals.h): the same rule at every size."},
    {Scheme::LastFaceOnly,
     "Your normals are the normal of only the last face around each vertex: each face overwrote the vertex's "
     "normal (=) instead of adding to it (+=)."},
    {Scheme::WeldedByPosition,
     "Your normals merge vertices that share a position: a mesh that duplicates a vertex (a cube's corners, a UV "
     "sphere's seam) wants a separate normal for each copy. Sum only the faces whose indices name this vertex."},
};

// ---------------------------------------------------------------- comparing

bool agrees(const std::vector<dvec3>& expected, const std::vector<vec3>& got) {
    if (expected.size() != got.size()) return false;
    for (std::size_t v = 0; v < got.size(); ++v)
        if (!closeTo(expected[v], got[v])) return false;
    return true;
}

// The typical mistake whose normals these are (kMistakes), "" when none is.
std::string namedMistake(const Mesh& mesh, const std::vector<vec3>& got) {
    for (const Diagnosis& mistake : kMistakes)
        if (agrees(vertexNormals(mesh, mistake.scheme), got)) return mistake.message;
    return "";
}

// Runs the student's computeVertexNormals on each mesh in turn and compares with the lecture's
// scheme. A compile error, crash, hang or exception fails the test and ends it.
void expectLectureNormals(const std::vector<Mesh>& meshes, const std::string& statement = kLectureScheme) {
    for (const Mesh& mesh : meshes) {
        std::vector<vec3> normals;
        if (!runStudentNormals(mesh, normals)) return;
        Expected expected;
        expected.statement = statement;
        for (const dvec3& n : vertexNormals(mesh)) expected.normals.push_back(n);
        const auto result = matchesExpected(mesh, normals, expected, [&] { return namedMistake(mesh, normals); });
        if (!result) ADD_FAILURE() << result.message();
    }
}

// ---------------------------------------------------------------- the meshes

// The grader's own meshes must keep kMinFaceCross and kMinFaceSine; a mesh that does not is
// a bug of the grader. Its zero-area faces are marked, for messages.
Mesh checked(Mesh mesh) {
    mesh.zeroArea.assign(mesh.triangles(), false);
    for (std::size_t t = 0; t < mesh.triangles(); ++t) {
        if (!inRange(mesh, t)) continue;  // not a face (outOfRange)
        mesh.zeroArea[t] = degenerate(mesh, t);
        const double cross = glm::length(faceCross(mesh, t));
        const double edges = glm::length(corner(mesh, t, 1) - corner(mesh, t, 0)) *
                             glm::length(corner(mesh, t, 2) - corner(mesh, t, 0));
        if (cross > 0.0 && (cross < kMinFaceCross || cross < kMinFaceSine * edges))
            throw std::logic_error(mesh.name + ": triangle " + std::to_string(t) + " is nearly degenerate");
    }
    return mesh;
}

Mesh fromProject(const std::string& name, const sandbox::MeshData& data) {
    return checked({name, data.positions, data.indices});
}

// Turns every face to be counter-clockwise seen from `outside(centre of the face)`.
template <class Outside>
Mesh oriented(Mesh mesh, Outside outside) {
    for (std::size_t t = 0; t < mesh.triangles(); ++t) {
        const dvec3 centre = (corner(mesh, t, 0) + corner(mesh, t, 1) + corner(mesh, t, 2)) / 3.0;
        if (glm::dot(faceCross(mesh, t), outside(centre)) < 0.0)
            std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
    }
    return checked(mesh);
}

// A convex mesh's faces, counter-clockwise seen from outside.
Mesh outward(const Mesh& mesh, const vec3& inside) {
    return oriented(mesh, [inside](const dvec3& centre) { return centre - dvec3(inside); });
}

// Every face with its own copies of its corners: no vertex is shared.
Mesh unshared(const Mesh& mesh, const std::string& name) {
    Mesh result{name, {}, {}};
    for (std::uint32_t i : mesh.indices) {
        result.indices.push_back(std::uint32_t(result.positions.size()));
        result.positions.push_back(mesh.positions[i]);
    }
    return checked(result);
}

// Deterministic on every platform: mt19937 is specified exactly, the conversion is ours.
class Random {
public:
    float uniform(float lo, float hi) { return lo + (hi - lo) * float(rng_() >> 8) / float(1u << 24); }
    bool coin() { return (rng_() >> 31) != 0; }

private:
    std::mt19937 rng_{kSeed};
};

// A random height field over a jittered grid, each cell split along a random diagonal: shared
// vertices with faces of every size and slope, all facing up (+y).
Mesh randomTerrain(Random& random, int cellsX, int cellsZ) {
    constexpr float kCell = 1.0f, kJitter = 0.3f * kCell, kMaxHeight = 1.5f * kCell;
    Mesh mesh{"a random terrain of " + std::to_string(cellsX) + " x " + std::to_string(cellsZ) + " cells (seed " +
                  std::to_string(kSeed) + ")",
              {},
              {}};
    for (int z = 0; z <= cellsZ; ++z)
        for (int x = 0; x <= cellsX; ++x)
            mesh.positions.push_back({kCell * float(x) + random.uniform(-kJitter, kJitter),
                                      random.uniform(0.0f, kMaxHeight),
                                      kCell * float(z) + random.uniform(-kJitter, kJitter)});
    auto at = [cellsX](int x, int z) { return std::uint32_t(z * (cellsX + 1) + x); };
    for (int z = 0; z < cellsZ; ++z)
        for (int x = 0; x < cellsX; ++x) {
            const std::uint32_t a = at(x, z), b = at(x + 1, z), c = at(x + 1, z + 1), d = at(x, z + 1);
            if (random.coin()) mesh.indices.insert(mesh.indices.end(), {a, d, c, a, c, b});
            else mesh.indices.insert(mesh.indices.end(), {a, d, b, b, d, c});
        }
    return oriented(mesh, [](const dvec3&) { return dvec3(0.0, 1.0, 0.0); });
}

// A closed pyramid over an irregular base: its apex is shared by four faces of different sizes.
Mesh irregularPyramid() {
    Mesh mesh{"a closed pyramid over an irregular base (its apex, vertex 0, is in four faces of different sizes)",
              {{0.3f, 1.2f, 0.1f}, {2.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.7f}, {-1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -3.0f}},
              {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1, 1, 3, 2, 1, 4, 3}};
    return outward(mesh, vec3(0.2f, 0.3f, -0.3f));
}

// An open fan: vertex 0 in five faces of different sizes and slopes, its neighbours in two or one.
Mesh irregularFan() {
    Mesh mesh{"an open fan of five faces of different sizes around vertex 0", {{0.0f, 0.0f, 0.0f}}, {}};
    const float radii[] = {1.0f, 3.0f, 0.5f, 2.0f, 1.5f, 0.8f};
    const float heights[] = {0.2f, -0.4f, 0.6f, 0.1f, -0.2f, 0.5f};
    constexpr float kSpanRadians = 4.5f;
    constexpr int kRim = int(std::size(radii));
    for (int i = 0; i < kRim; ++i) {
        const float angle = kSpanRadians * float(i) / float(kRim - 1);
        mesh.positions.push_back({radii[i] * std::cos(angle), heights[i], -radii[i] * std::sin(angle)});
    }
    for (std::uint32_t i = 1; i < std::uint32_t(kRim); ++i) mesh.indices.insert(mesh.indices.end(), {0, i, i + 1});
    return checked(mesh);
}

// Two faces meeting at a ridge, sharing the ridge's two vertices.
Mesh sharedRoof() {
    return checked({"a roof of two faces that share the ridge's vertices 0 and 1",
                    {{0, 1, -1}, {0, 1, 1}, {-2, 0, 1}, {1, 0, -1}},
                    {0, 2, 1, 0, 1, 3}});
}

Mesh cube() {
    return fromProject("makeCube(1) (4 vertices per face, none shared between faces)", sandbox::makeCube(1.0f));
}

std::vector<Mesh> projectMeshes() {
    return {fromProject("makeUVSphere(1, 16, 8) (its seam vertices are duplicated: each copy is in the faces of "
                        "its own side only, and each pole vertex in one face)",
                        sandbox::makeUVSphere(1.0f, 16, 8)),
            fromProject("makeIcosphere(1, 2)", sandbox::makeIcosphere(1.0f, 2)),
            fromProject("makeTorus(1, 0.4, 16, 8) (its seams are duplicated)", sandbox::makeTorus(1.0f, 0.4f, 16, 8)),
            cube()};
}

// ---- where a face stops being one: thin faces at every size, and indices outside positions

// Scales of the faces (object-space lengths), powers of two so that every edge and cross
// product below is exact in float: whatever a student's float code computes, it computes it
// exactly, and only the rule decides.
const float kScales[] = {0x1p-20f, 0x1p-10f, 1.0f, 0x1p10f, 0x1p20f};
// The sine between a thin face's edges: faces with an area (a sliver: 2^-16 ~ 1.5e-5 and
// 2^-10 ~ 1e-3, above 1e-6), and faces of zero area within float rounding (2^-24 ~ 6e-8 and
// 2^-31 ~ 5e-10, below 1e-6; and 0, collinear).
const float kSliverSines[] = {0x1p-16f, 0x1p-10f};
const float kNearlyFlatSines[] = {0x1p-24f, 0x1p-31f, 0.0f};

// Per scale s and sine, the j-th at z0 = (2j + 1) s (no two hinges share a position): a hinge
// of a face of normal +y, (0,0,z0) (0,0,z0 + s) (s,0,z0), and a thin face of normal +z against
// it, (0,0,z0) (s,0,z0) (s, s sine, z0): the hinge's two shared vertices get normalize(+y + +z)
// when the thin face counts, +y when it does not.
Mesh thinFaces(const std::string& name, const float (&sines)[2], bool collinearToo) {
    Mesh mesh{name, {}, {}};
    for (float s : kScales) {
        std::vector<float> all(std::begin(sines), std::end(sines));
        if (collinearToo) all.push_back(0.0f);
        for (std::size_t j = 0; j < all.size(); ++j) {
            const float sine = all[j], z0 = float(2 * j + 1) * s;
            const std::uint32_t a = std::uint32_t(mesh.positions.size());
            mesh.positions.insert(mesh.positions.end(), {{0, 0, z0}, {0, 0, z0 + s}, {s, 0, z0}, {s, s * sine, z0}});
            mesh.indices.insert(mesh.indices.end(), {a, a + 1, a + 2, a, a + 2, a + 3});
        }
    }
    mesh.zeroArea.assign(mesh.triangles(), false);
    for (std::size_t t = 0; t < mesh.triangles(); ++t) mesh.zeroArea[t] = noNormal(mesh, t, Scheme::Lecture);
    return mesh;
}

Mesh slivers() {
    return thinFaces("slivers at scales 2^-20 to 2^20 (thin faces whose edges are 2^-16 and 2^-10 radians apart: "
                     "they have an area and a normal, and count)",
                     kSliverSines, false);
}
Mesh nearlyFlat() {
    const float sines[2] = {kNearlyFlatSines[0], kNearlyFlatSines[1]};
    return thinFaces("faces of zero area within float rounding at scales 2^-20 to 2^20 (edges 2^-24 and 2^-31 "
                     "radians apart, and collinear: degenerate, they add nothing)",
                     sines, true);
}

// A fan of faces with, among them, triangles with an index outside positions: positions.size(),
// far beyond it, and the largest index there is.
Mesh outOfRange() {
    Mesh mesh = irregularFan();
    mesh.name = "an open fan of five faces among triangles whose indices lie outside positions (they are no faces "
                "and add nothing; reading positions[i] there is out of bounds)";
    const std::uint32_t n = std::uint32_t(mesh.positions.size());
    constexpr std::uint32_t kFarBeyond = 1u << 28;  // positions' last byte plus some gigabytes
    const std::uint32_t beyond[] = {n, n + kFarBeyond, 0xFFFFFFFFu};
    std::vector<std::uint32_t> indices;
    for (std::size_t t = 0; t < mesh.triangles(); ++t) {
        indices.insert(indices.end(), mesh.indices.begin() + std::ptrdiff_t(3 * t), mesh.indices.begin() + std::ptrdiff_t(3 * t + 3));
        const std::uint32_t out = beyond[t % std::size(beyond)];
        const std::uint32_t tri[3] = {0, std::uint32_t(t + 1), out};
        for (int k = 0; k < 3; ++k) indices.push_back(tri[(k + t) % 3]);  // outside at every corner in turn
    }
    mesh.indices = indices;
    mesh.zeroArea.assign(mesh.triangles(), false);
    return mesh;
}

// ---------------------------------------------------------------- the public tests' likely mistakes

}  // namespace

GRADED_DIAGNOSIS(Lab04, SingleTriangle, NormalsSeen, seen) { return namedMistake(seen.mesh, seen.normals); }
GRADED_DIAGNOSIS(Lab04, DegenerateFaces, NormalsSeen, seen) { return namedMistake(seen.mesh, seen.normals); }
GRADED_DIAGNOSIS(Lab04, UnusedVertices, NormalsSeen, seen) { return namedMistake(seen.mesh, seen.normals); }
GRADED_DIAGNOSIS(Lab04, CancellingNormals, NormalsSeen, seen) { return namedMistake(seen.mesh, seen.normals); }
GRADED_DIAGNOSIS(Lab04, OneNormalPerVertex, NormalsSeen, seen) { return namedMistake(seen.mesh, seen.normals); }

namespace {

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab04, AveragesFaceNormals, 6) {
    expectLectureNormals({irregularPyramid(), irregularFan(), sharedRoof()});
    expectLectureNormals({slivers(), nearlyFlat()},
                         kLectureScheme + ", over the faces with an area: a face is degenerate (no normal, it adds "
                                          "nothing) when the sine between its edges, ‖(b−a)×(c−a)‖/(‖b−a‖‖c−a‖), is "
                                          "below 1e-6, at every size (vertex_normals.h)");
    expectLectureNormals({outOfRange()}, kLectureScheme + ", over the faces: a triangle with an index that is not "
                                                          "< positions.size() is no face and adds nothing "
                                                          "(vertex_normals.h)");
}

GRADED_TEST(Lab04, SharedAndUnsharedVertices, 4) {
    expectLectureNormals({sharedRoof(),
                          unshared(sharedRoof(), "the same roof with a copy of each vertex per face (a hard ridge)"),
                          cube()});
}

GRADED_TEST(Lab04, ProjectMeshes, 8) { expectLectureNormals(projectMeshes()); }

GRADED_TEST(Lab04, RandomMeshes, 6) {
    Random random;
    const int sizes[][2] = {{2, 1}, {5, 3}, {9, 8}};
    std::vector<Mesh> meshes;
    for (const auto& size : sizes) meshes.push_back(randomTerrain(random, size[0], size[1]));
    expectLectureNormals(meshes);
}

}  // namespace

}  // namespace hidden_lab04_vertex_normals
