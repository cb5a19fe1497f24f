// Lab 04 — 着色频率 Shading frequencies, the C++ part: computeVertexNormals
// (labs/04_shading_frequency/vertex_normals.h). The student's file is built with our probe
// (probes/vertex_normals_probe.cpp) into a program of its own and run in a child process per
// mesh (grading/student_cpp.h), so a compile error, a crash or a hang costs points, not the
// grader. Every answer is compared with the lecture's "simple scheme", computed here in double
// precision: N_v = ΣN_i/‖ΣN_i‖ over the unit normals N_i of the non-degenerate faces around v.
// A wrong answer is matched against the typical mistakes, which the message then names.
// These tests are 40 points, all hidden: each needs the lecture's scheme computed here. The GLSL
// part of lab 04 (60 points) is graded in lab04_shading_frequency.cpp and, its views,
// public/lab04_shading_frequency.cpp.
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

#include "geometry/mesh.h"
#include "harness.h"
#include "registry.h"
#include "student_cpp.h"

namespace {

using namespace grading;
using glm::dvec3;
using glm::vec3;

const StudentProgram kProgram{4, "04_shading_frequency", "vertex_normals.cpp",
                              "tests/graded/probes/vertex_normals_probe.cpp"};
const bool kBuiltBeforeTests = buildBeforeTests(kProgram);

constexpr std::uint32_t kSeed = 20200311;
// A unit normal computed in float is within ~1e-6 of the double-precision oracle (the
// reference solution: 1.4e-7). The mistakes named below move some normal of each mesh that
// catches them by 5e-3 or more (the least: area weighting on an icosphere, whose faces are
// nearly equal), mostly by far more.
constexpr double kNormalTolerance = 1e-4;
// No face of these meshes is nearly degenerate: a face has exactly zero area, or both
// ‖(b−a)×(c−a)‖ and the sine of its angle at a above these (the least here: 0.057 and 0.26),
// so that whatever epsilon a student's "is it degenerate?" uses, the answer is the same.
constexpr double kMinFaceCross = 1e-2;
constexpr double kMinFaceSine = 1e-2;
constexpr const char* kLectureScheme =
    "计算每个顶点的法向量: 平均周围面法线 N_v = ΣN_i/‖ΣN_i‖, N_i the unit normals of the faces around v";

struct Mesh {
    std::string name;  // in messages
    std::vector<vec3> positions;
    std::vector<std::uint32_t> indices;
    std::size_t triangles() const { return indices.size() / 3; }
};

std::string counted(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// ---------------------------------------------------------------- the oracle and the mistakes

// The lecture's simple scheme, and the typical ways to get it wrong (to name them in messages).
enum class Scheme {
    Lecture,
    NotNormalised,              // ΣN_i
    AreaWeighted,               // Σ(b−a)×(c−a), normalised
    AreaWeightedNotNormalised,  // Σ(b−a)×(c−a)
    Inward,                     // −N_v: wrong winding
    FirstFaceOnly,              // N of the first face that uses v
    LastFaceOnly,               // each face overwrites: N of the last face
    WeldedByPosition,           // the faces of every vertex at the same position
};

dvec3 corner(const Mesh& mesh, std::size_t triangle, int k) {
    return dvec3(mesh.positions[mesh.indices[3 * triangle + std::size_t(k)]]);
}

// (b−a)×(c−a): exact in double for float positions, so zero exactly when the face has no area.
dvec3 faceCross(const Mesh& mesh, std::size_t triangle) {
    const dvec3 a = corner(mesh, triangle, 0);
    return glm::cross(corner(mesh, triangle, 1) - a, corner(mesh, triangle, 2) - a);
}

bool degenerate(const Mesh& mesh, std::size_t triangle) { return faceCross(mesh, triangle) == dvec3(0.0); }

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
        const dvec3 cross = faceCross(mesh, t);
        if (cross == dvec3(0.0)) continue;  // a degenerate face has no normal and adds nothing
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
    {Scheme::LastFaceOnly,
     "Your normals are the normal of only the last face around each vertex: each face overwrote the vertex's "
     "normal (=) instead of adding to it (+=)."},
    {Scheme::WeldedByPosition,
     "Your normals merge vertices that share a position: a mesh that duplicates a vertex (a cube's corners, a UV "
     "sphere's seam) wants a separate normal for each copy. Sum only the faces whose indices name this vertex."},
};
constexpr const char* kHint =
    "Check, in the lecture's simple scheme: N_i = normalize((b−a)×(c−a)) for each face (a, b, c), "
    "counter-clockwise seen from outside; ΣN_i over every face that uses the vertex; N_v = ΣN_i/‖ΣN_i‖ at the "
    "end; a zero-area face adds nothing; (0, 0, 0) where ΣN_i = 0.";

// ---------------------------------------------------------------- comparing

bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool closeTo(const dvec3& expected, const vec3& got) {
    const double tolerance = kNormalTolerance * std::max(1.0, glm::length(expected));
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(expected[i] - double(got[i])) <= tolerance)) return false;
    return true;
}

bool agrees(const std::vector<dvec3>& expected, const std::vector<vec3>& got) {
    if (expected.size() != got.size()) return false;
    for (std::size_t v = 0; v < got.size(); ++v)
        if (!closeTo(expected[v], got[v])) return false;
    return true;
}

struct Usage {
    std::size_t faces = 0, degenerateFaces = 0;
};
Usage usageOf(const Mesh& mesh, std::uint32_t vertex) {
    Usage usage;
    for (std::size_t t = 0; t < mesh.triangles(); ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.indices[3 * t + std::size_t(k)] == vertex) {
                ++(degenerate(mesh, t) ? usage.degenerateFaces : usage.faces);
                break;
            }
    return usage;
}

std::string describeVertex(const Mesh& mesh, std::uint32_t v) {
    const Usage usage = usageOf(mesh, v);
    std::ostringstream s;
    s << "vertex " << v << " at " << str(mesh.positions[v]) << ", in " << counted(usage.faces, "face", "faces");
    if (usage.degenerateFaces)
        s << " and " << counted(usage.degenerateFaces, "degenerate (zero-area) one", "degenerate (zero-area) ones");
    return s.str();
}

std::string whyNotFinite(const Mesh& mesh, std::uint32_t v, const dvec3& expected) {
    if (usageOf(mesh, v).degenerateFaces)
        return "A degenerate (zero-area) face has no normal: normalize((b−a)×(c−a)) of a zero vector is NaN (0/0). "
               "Skip such a face; it adds nothing.";
    if (expected == dvec3(0.0))
        return "Here ΣN_i = 0 (no face uses the vertex, or its face normals cancel), and ΣN_i/‖ΣN_i‖ is 0/0 = NaN: "
               "give such a vertex (0, 0, 0).";
    return "The lecture's formula gives a finite unit normal here.";
}

std::string sizeMessage(const Mesh& mesh, std::size_t got) {
    std::ostringstream s;
    s << "computeVertexNormals returned " << got << " normals for the " << mesh.positions.size()
      << " vertices of " << mesh.name << ": it must return one normal per vertex (positions.size()), (0, 0, 0) "
      << "for a vertex that no face uses.";
    const auto largest = std::max_element(mesh.indices.begin(), mesh.indices.end());
    if (largest != mesh.indices.end() && got == std::size_t(*largest) + 1)
        s << " Yours stops at the largest index, but the vertices after it need a normal too.";
    if (got > 0 && got == mesh.triangles() && got != mesh.positions.size())
        s << " Yours has one per triangle: those are face normals, not vertex normals.";
    return s.str();
}

::testing::AssertionResult matchesLecture(const Mesh& mesh, const std::vector<vec3>& got) {
    if (got.size() != mesh.positions.size()) return ::testing::AssertionFailure() << sizeMessage(mesh, got.size());
    const std::vector<dvec3> expected = vertexNormals(mesh);
    int wrong = 0, nonFinite = 0;
    std::uint32_t shown = 0;
    for (std::uint32_t v = 0; v < got.size(); ++v) {
        if (!finite(got[v])) {
            if (nonFinite++ == 0) shown = v;
            ++wrong;
        } else if (!closeTo(expected[v], got[v])) {
            if (wrong++ == 0 && nonFinite == 0) shown = v;
        }
    }
    if (wrong == 0) return ::testing::AssertionSuccess();
    auto failure = ::testing::AssertionFailure();
    failure << "computeVertexNormals is wrong for " << wrong << " of the " << got.size() << " vertices of "
            << mesh.name;
    if (nonFinite) failure << " (" << nonFinite << " of them NaN or Inf)";
    failure << ". " << kLectureScheme << ".\nFor example " << describeVertex(mesh, shown) << ": expected "
            << str(vec3(expected[shown])) << ", yours " << str(got[shown]);
    if (finite(got[shown])) failure << " (length " << str(glm::length(got[shown])) << ")";
    failure << ".\n";
    if (nonFinite) return failure << whyNotFinite(mesh, shown, expected[shown]);
    for (const Diagnosis& mistake : kMistakes)
        if (agrees(vertexNormals(mesh, mistake.scheme), got)) return failure << mistake.message;
    return failure << kHint;
}

// ---------------------------------------------------------------- running the student's function

std::string probeInput(const Mesh& mesh) {
    std::string text = "positions " + std::to_string(mesh.positions.size()) + "\n";
    char line[128];
    for (const vec3& p : mesh.positions) {
        std::snprintf(line, sizeof line, "%a %a %a\n", double(p.x), double(p.y), double(p.z));
        text += line;
    }
    text += "indices " + std::to_string(mesh.indices.size()) + "\n";
    for (std::uint32_t i : mesh.indices) text += std::to_string(i) + "\n";
    return text;
}

// "normals K" and K lines of three floats (hex, nan, inf), as the probe writes them.
bool parseNormals(const std::string& output, std::vector<vec3>& normals) {
    std::istringstream in(output);
    std::string word, token;
    std::size_t count = 0;
    if (!(in >> word >> count) || word != "normals") return false;
    normals.resize(count);
    for (vec3& n : normals)
        for (int i = 0; i < 3; ++i) {
            if (!(in >> token)) return false;
            char* end = nullptr;
            n[i] = std::strtof(token.c_str(), &end);
            if (end == token.c_str() || *end != '\0') return false;
        }
    return !(in >> token);
}

// Runs the student's computeVertexNormals on each mesh in turn and compares. A compile
// error, crash, hang or exception fails the test and ends it.
void expectLectureNormals(const std::vector<Mesh>& meshes) {
    const StudentBuild& build = compileStudentProgram(kProgram);
    if (!build.built) {
        ADD_FAILURE() << build.messages;
        return;
    }
    for (const Mesh& mesh : meshes) {
        const StudentRun run = runStudentProgram(build, probeInput(mesh));
        if (!run.failure.empty()) {
            ADD_FAILURE() << "your computeVertexNormals " << run.failure << " on " << mesh.name << " ("
                          << counted(mesh.positions.size(), "vertex", "vertices") << ", "
                          << counted(mesh.triangles(), "triangle", "triangles") << ")";
            return;
        }
        std::vector<vec3> normals;
        if (!parseNormals(run.output, normals)) {
            ADD_FAILURE() << "the grader could not read what its probe wrote (a bug of the grader): " << run.output;
            return;
        }
        if (const ::testing::AssertionResult result = matchesLecture(mesh, normals); !result)
            ADD_FAILURE() << result.message();
    }
}

// ---------------------------------------------------------------- the meshes

// The grader's own meshes must keep kMinFaceCross and kMinFaceSine; a mesh that does not is
// a bug of the grader.
Mesh checked(Mesh mesh) {
    for (std::size_t t = 0; t < mesh.triangles(); ++t) {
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

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab04, SingleTriangle, 4) {
    expectLectureNormals({
        checked({"the triangle (0,0,0), (1,0,0), (0,1,0) (its normal is +z)",
                 {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                 {0, 1, 2}}),
        checked({"a triangle in general position, listed from its second corner",
                 {{1.7f, 0.4f, -0.2f}, {-0.4f, 1.1f, 0.9f}, {0.2f, -0.3f, 0.5f}},
                 {2, 0, 1}}),
    });
}

GRADED_TEST(Lab04, AveragesFaceNormals, 6) {
    expectLectureNormals({irregularPyramid(), irregularFan(), sharedRoof()});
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

GRADED_TEST(Lab04, DegenerateFaces, 4) {
    // A square (0, 1, 2, 3) and a tilted face (2, 3, 4); among them zero-area faces: a repeated
    // index, a face through three points on a line (vertex 5, in no other face, gets (0, 0, 0)),
    // a face through two vertices at the same place (6 is where 0 is), one vertex three times.
    Mesh withZeroArea = checked({"a mesh with zero-area faces among its faces",
                                 {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}, {1, 3, 1}, {2, 1, 0}, {0, 0, 0}},
                                 {0, 0, 1, 0, 1, 2, 1, 5, 3, 1, 3, 2, 0, 6, 2, 2, 3, 4, 4, 4, 4}});
    // One vertex three times: zero in float whatever the student's cross product (and FMA) is.
    Mesh sphere = fromProject("makeIcosphere(1, 1) with a zero-area face (one vertex three times) after each face "
                              "(they must change nothing)",
                              sandbox::makeIcosphere(1.0f, 1));
    std::vector<std::uint32_t> indices;
    for (std::size_t t = 0; t < sphere.triangles(); ++t) {
        const std::uint32_t* face = &sphere.indices[3 * t];
        indices.insert(indices.end(), {face[0], face[1], face[2], face[1], face[1], face[1]});
    }
    sphere.indices = indices;
    expectLectureNormals({withZeroArea, sphere});
}

GRADED_TEST(Lab04, UnusedVertices, 3) {
    // Unused vertices before and between the used ones; the last vertex is used, so a result
    // of the right size still needs (0, 0, 0) for them.
    Mesh interleaved = fromProject("makeIcosphere(1, 1) with an unused vertex before each of its vertices",
                                   sandbox::makeIcosphere(1.0f, 1));
    std::vector<vec3> positions;
    for (const vec3& p : interleaved.positions) positions.insert(positions.end(), {p * 2.0f, p});
    for (std::uint32_t& i : interleaved.indices) i = 2 * i + 1;
    interleaved.positions = positions;
    expectLectureNormals({checked({"a triangle whose vertices 0 and 2 no face uses",
                                   {{5, 5, 5}, {0, 0, 0}, {-1, 2, 3}, {1, 0, 0}, {0, 1, 0}},
                                   {1, 3, 4}}),
                          interleaved});
}

GRADED_TEST(Lab04, CancellingNormals, 2) {
    // Exactly opposite face normals (axis-aligned, so exact in float): ΣN_i = 0 at the shared vertices.
    expectLectureNormals({
        checked({"one triangle listed twice, once in each winding",
                 {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                 {0, 1, 2, 0, 2, 1}}),
        checked({"two faces folded flat back to back along the edge 0-2 (vertices 0 and 2 cancel, 1 and 3 do not)",
                 {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}},
                 {0, 1, 2, 0, 3, 2}}),
    });
}

GRADED_TEST(Lab04, OneNormalPerVertex, 3) {
    expectLectureNormals({
        checked({"a triangle followed by two vertices that no face uses",
                 {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 3, 3}, {4, 4, 4}},
                 {0, 1, 2}}),
        checked({"three vertices and no faces", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}}),
        checked({"an empty mesh (no vertices, no faces)", {}, {}}),
    });
}

}  // namespace
