// Lab 04 — 着色频率 Shading frequencies, the C++ part's public graded tests: computeVertexNormals
// (labs/04_shading_frequency/vertex_normals.h), run as public/lab04_vertex_normals.h says, 16 of
// the C++ part's 40 points. The lecture's rules that need no face normal computed here: one
// normal per vertex, (0, 0, 0) for a vertex no face uses, never NaN, a unit length, unused
// vertices and zero-area faces change nothing (the student's own normals of the mesh without
// them), normals that cancel, and a single face's normal (perpendicular to its edges, on its
// counter-clockwise side). Where a mesh is axis-aligned its normals are given with it (+z, −z,
// 0). The vertex normals of meshes where faces of every size and slope share vertices, against
// the lecture's scheme, are hidden tests, and so is naming the likely mistake behind a failure
// here (diagnosis.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "geometry/mesh.h"
#include "harness.h"
#include "public/lab04_vertex_normals.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab04_vertex_normals {

namespace {

using namespace grading;
using namespace lab04;

const dvec3 kUp{0.0, 0.0, 1.0}, kDown{0.0, 0.0, -1.0}, kNone{0.0};

// The likely mistake behind these normals, from the hidden diagnosis ("" in a handout).
std::function<std::string()> likelyMistake(const Mesh& mesh, const std::vector<vec3>& normals) {
    return [&mesh, &normals] { return diagnosis(NormalsSeen{mesh, normals}); };
}

void expectMatches(const Mesh& mesh, const std::vector<vec3>& normals, const Expected& expected) {
    const auto result = matchesExpected(mesh, normals, expected, likelyMistake(mesh, normals));
    if (!result) ADD_FAILURE() << result.message();
}

// A mesh and what each vertex must get, as it was built (the lecture's scheme's normals).
struct Given {
    Mesh mesh;
    std::vector<dvec3> normals;
};
// Runs the student's computeVertexNormals on each mesh in turn and compares; a compile error,
// crash, hang or exception fails the test and ends it (false).
bool expectGiven(const std::vector<Given>& meshes) {
    for (const Given& g : meshes) {
        std::vector<vec3> normals;
        if (!runStudentNormals(g.mesh, normals)) return false;
        Expected expected;
        for (const dvec3& n : g.normals) expected.normals.push_back(n);
        expectMatches(g.mesh, normals, expected);
    }
    return true;
}

// `changed` must get what the student's own computeVertexNormals gives `original`: its vertex
// originalOf[v] (or (0, 0, 0) where originalOf[v] is none: a vertex no face uses), and every
// vertex of a face a unit normal (none of these meshes' normals cancel). `changed` runs first; a
// compile error, crash, hang or exception fails the test and ends it (false).
constexpr std::uint32_t kUnused = ~std::uint32_t(0);
bool expectSameAs(const Mesh& changed, const Mesh& original, const std::vector<std::uint32_t>& originalOf,
                  const std::string& statement) {
    std::vector<vec3> normals, originals;
    if (!runStudentNormals(changed, normals) || !runStudentNormals(original, originals)) return false;
    if (originals.size() != original.positions.size()) {
        ADD_FAILURE() << sizeMessage(original, originals.size());
        return true;
    }
    Expected expected;
    expected.statement = statement;
    for (std::uint32_t o : originalOf) {
        const bool given = o == kUnused || (finite(originals[o]) && unitLength(originals[o]));
        expected.normals.push_back(given ? std::optional<dvec3>(o == kUnused ? kNone : dvec3(originals[o]))
                                         : std::nullopt);
    }
    expected.note = [&](std::uint32_t v) {
        return originalOf[v] == kUnused
                   ? std::string(" (no face uses it)")
                   : " (yours for vertex " + std::to_string(originalOf[v]) + " of " + original.name + ")";
    };
    expectMatches(changed, normals, expected);
    return true;
}

Mesh fromProject(const std::string& name, const sandbox::MeshData& data) { return {name, data.positions, data.indices}; }

}  // namespace

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab04, SingleTriangle, 4) {
    // A single face gives each of its vertices its own unit normal N_i.
    if (!expectGiven({{{"the triangle (0,0,0), (1,0,0), (0,1,0) (its normal is +z)",
                        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                        {0, 1, 2}},
                       {kUp, kUp, kUp}}}))
        return;
    // In general position: N_i is perpendicular to the face's edges, and its corners run
    // counter-clockwise seen from the side it points to, here the side away from the origin.
    const Mesh general{"a triangle in general position, listed from its second corner (its corners run "
                       "counter-clockwise seen from the side away from the origin)",
                       {{1.7f, 0.4f, -0.2f}, {-0.4f, 1.1f, 0.9f}, {0.2f, -0.3f, 0.5f}},
                       {2, 0, 1}};
    std::vector<vec3> normals;
    if (!runStudentNormals(general, normals)) return;
    if (normals.size() != general.positions.size()) {
        ADD_FAILURE() << sizeMessage(general, normals.size());
        return;
    }
    const dvec3 a{general.positions[2]}, b{general.positions[0]}, c{general.positions[1]};
    const auto off = [&](const vec3& n) {  // how far n is from that normal: across an edge, or the wrong side
        const dvec3 d{n};
        return std::max({std::abs(glm::dot(d, glm::normalize(b - a))), std::abs(glm::dot(d, glm::normalize(c - a))),
                         glm::dot(d, a) > 0.0 ? 0.0 : 1.0, std::abs(glm::length(d) - 1.0)});
    };
    int wrong = 0, shown = -1;
    for (int v = 0; v < 3; ++v)
        if (!finite(normals[size_t(v)]) || !(off(normals[size_t(v)]) <= kNormalTolerance))
            if (wrong++ == 0) shown = v;
    if (!wrong) return;
    const vec3& n = normals[size_t(shown)];
    std::string yours = str(n);
    if (finite(n))
        yours += " (length " + str(glm::length(n)) + ", n·(b−a) = " + str(float(glm::dot(dvec3(n), b - a))) +
                 " and n·(c−a) = " + str(float(glm::dot(dvec3(n), c - a))) + " for its corners a, b, c, " +
                 (glm::dot(dvec3(n), a) > 0.0 ? "away from the origin" : "towards the origin") + ")";
    const std::string likely = likelyMistake(general, normals)();
    ADD_FAILURE() << "computeVertexNormals is wrong for " << wrong << " of the 3 vertices of " << general.name
                  << ". " << kLectureScheme
                  << ": a vertex in one face gets its unit normal N_i, perpendicular to the face's edges, on the side "
                     "from which its corners run counter-clockwise.\nFor example "
                  << describeVertex(general, std::uint32_t(shown)) << ": yours " << yours << ".\n"
                  << (!finite(n) ? whyNotFinite(general, std::uint32_t(shown), false) : likely.empty() ? kHint : likely);
}

GRADED_TEST(Lab04, DegenerateFaces, 4) {
    // A square (0, 1, 2, 3) and a tilted face (2, 3, 4); among them zero-area faces: a repeated
    // index, a face through three points on a line (vertex 5, in no other face, gets (0, 0, 0)),
    // a face through two vertices at the same place (6 is where 0 is), one vertex three times.
    // They must change nothing: every vertex gets what it gets without them.
    const std::vector<vec3> positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}, {1, 3, 1}, {2, 1, 0}, {0, 0, 0}};
    const Mesh withZeroArea{"a mesh with zero-area faces among its faces",
                            positions,
                            {0, 0, 1, 0, 1, 2, 1, 5, 3, 1, 3, 2, 0, 6, 2, 2, 3, 4, 4, 4, 4},
                            {true, false, true, false, true, false, true}};
    // ... and without the vertices 5 and 6, which only they use.
    const Mesh without{"the same mesh without its zero-area faces and the vertices 5 and 6 only they use",
                       {positions.begin(), positions.begin() + 5},
                       {0, 1, 2, 1, 3, 2, 2, 3, 4}};
    const std::string statement =
        "A degenerate (zero-area) face has no normal and adds nothing: every vertex must get the normal it gets "
        "without the zero-area faces";
    if (!expectSameAs(withZeroArea, without, {0, 1, 2, 3, 4, kUnused, kUnused}, statement)) return;
    // One vertex three times: zero in float whatever the student's cross product (and FMA) is.
    const Mesh sphere = fromProject("makeIcosphere(1, 1)", sandbox::makeIcosphere(1.0f, 1));
    Mesh withDegenerate{"makeIcosphere(1, 1) with a zero-area face (one vertex three times) after each face (they "
                        "must change nothing)",
                        sphere.positions,
                        {}};
    for (std::size_t t = 0; t < sphere.triangles(); ++t) {
        const std::uint32_t* face = &sphere.indices[3 * t];
        withDegenerate.indices.insert(withDegenerate.indices.end(), {face[0], face[1], face[2], face[1], face[1], face[1]});
        withDegenerate.zeroArea.insert(withDegenerate.zeroArea.end(), {false, true});
    }
    std::vector<std::uint32_t> same(sphere.positions.size());
    for (std::uint32_t v = 0; v < same.size(); ++v) same[v] = v;
    expectSameAs(withDegenerate, sphere, same, statement);
}

GRADED_TEST(Lab04, UnusedVertices, 3) {
    // Unused vertices before and between the used ones; the last vertex is used, so a result
    // of the right size still needs (0, 0, 0) for them.
    if (!expectGiven({{{"a triangle whose vertices 0 and 2 no face uses",
                        {{5, 5, 5}, {0, 0, 0}, {-1, 2, 3}, {1, 0, 0}, {0, 1, 0}},
                        {1, 3, 4}},
                       {kNone, kUp, kNone, kUp, kUp}}}))
        return;
    const Mesh sphere = fromProject("makeIcosphere(1, 1)", sandbox::makeIcosphere(1.0f, 1));
    Mesh interleaved{"makeIcosphere(1, 1) with an unused vertex before each of its vertices", {}, {}};
    std::vector<std::uint32_t> originalOf;
    for (std::uint32_t v = 0; v < sphere.positions.size(); ++v) {
        interleaved.positions.insert(interleaved.positions.end(), {sphere.positions[v] * 2.0f, sphere.positions[v]});
        originalOf.insert(originalOf.end(), {kUnused, v});
    }
    for (std::uint32_t i : sphere.indices) interleaved.indices.push_back(2 * i + 1);
    expectSameAs(interleaved, sphere, originalOf,
                 "A vertex that no face uses gets (0, 0, 0) and changes nothing: every other vertex must get the "
                 "normal it gets in makeIcosphere(1, 1) itself");
}

GRADED_TEST(Lab04, CancellingNormals, 2) {
    // Exactly opposite face normals (axis-aligned, so exact in float): ΣN_i = 0 at the shared vertices.
    expectGiven({
        {{"one triangle listed twice, once in each winding", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 1}},
         {kNone, kNone, kNone}},
        {{"two faces folded flat back to back along the edge 0-2 (vertices 0 and 2 cancel, 1 and 3 do not)",
          {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}},
          {0, 1, 2, 0, 3, 2}},
         {kNone, kUp, kNone, kDown}},
    });
}

GRADED_TEST(Lab04, OneNormalPerVertex, 3) {
    expectGiven({
        {{"a triangle followed by two vertices that no face uses",
          {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 3, 3}, {4, 4, 4}},
          {0, 1, 2}},
         {kUp, kUp, kUp, kNone, kNone}},
        {{"three vertices and no faces", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}}, {kNone, kNone, kNone}},
        {{"an empty mesh (no vertices, no faces)", {}, {}}, {}},
    });
}

}  // namespace public_lab04_vertex_normals
