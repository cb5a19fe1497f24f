// Lab 07 — 凹凸贴图 Bump mapping, the C++ part's public graded tests: computeTangents
// (labs/07_bump_mapping/tangents.h), run as public/lab07_tangents.h says, 24 of the C++ part's
// 40 points. What a tangent frame must be that takes no formula of the student's: one per
// vertex; finite, T unit and perpendicular to N (Gram-Schmidt), w = ±1; on the project's
// generated meshes along the exact tangent of their parametrisation (geometry/mesh.h), w = +1;
// where the uvs are mirrored left-handed (w = −1), T turned round where u is; triangles
// without uv area add nothing; a vertex without a direction gets the fallback frame; the lab's
// OBJ model a frame around its lathe's axis. Every vector is in the mesh's OBJECT space. The
// formula itself, on random meshes, is the hidden tests', and so is naming the likely mistake
// behind a failure here (diagnosis.h).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "geometry/mesh.h"
#include "harness.h"
#include "public/lab07_tangents.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab07_tangents {

namespace {

using namespace grading;
using namespace lab07;

// The student's likely mistake behind these tangents, from the hidden diagnosis ("" in a handout).
std::string likelyMistake(const Mesh& mesh, const std::vector<vec4>& tangents) {
    return diagnosis(TangentsSeen{mesh, tangents});
}

void expectTangents(const std::vector<Mesh>& meshes, const RuleOf& ruleOf, const std::string& statement) {
    lab07::expectTangents(meshes, ruleOf, statement, likelyMistake);
}

// A rule: the known frames, within their degrees.
RuleOf knownFrames(const std::vector<Known>& known) {
    return [&known](std::size_t m, const Answers&) -> VertexRule {
        const Known& k = known[m];
        return [&k](std::uint32_t v, const vec4& got) {
            return alongWithin(dvec3(vec3(k.frames[v])), k.frames[v].w, k.degrees, got);
        };
    };
}

// ---------------------------------------------------------------- other meshes

// A plane whose vertex normals lean away from its face normal (+y) by up to ~30°, as a
// smooth-shaded surface's do: T must be made perpendicular to each of them.
Mesh leaningNormals() {
    constexpr float kLean = 0.4f, kWavesX = 3.0f, kWavesZ = 2.0f;
    Mesh mesh = fromProject("makePlane(2, 2, 6, 6) with vertex normals that lean away from +y by up to 30°",
                            sandbox::makePlane(2.0f, 2.0f, 6, 6));
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const vec3 p = mesh.positions[v];
        mesh.normals[v] = glm::normalize(vec3(kLean * std::sin(kWavesX * p.x), 1.0f, kLean * std::cos(kWavesZ * p.z)));
    }
    return mesh;
}

// One triangle in z = 0 facing +z whose uvs are its x and y: its frame is T = +x, B = +y, w = +1.
const std::vector<vec3> kTrianglePositions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
const std::vector<vec2> kTriangleUvs = {{0, 0}, {1, 0}, {0, 1}};
const vec3 kTriangleNormal{0, 0, 1};
const vec4 kTriangleFrame{1, 0, 0, 1};

}  // namespace

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab07, OneTangentPerVertex, 3) {
    const Mesh trailing{"a triangle followed by two vertices no triangle uses",
                        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 3, 3}, {4, 4, 4}},
                        {kTriangleNormal, kTriangleNormal, kTriangleNormal, kTriangleNormal, kTriangleNormal},
                        {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.5f}, {0.2f, 0.7f}},
                        {0, 1, 2}};
    const Mesh quad{"a square of two triangles (4 vertices, 6 indices)",
                    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                    {kTriangleNormal, kTriangleNormal, kTriangleNormal, kTriangleNormal},
                    {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                    {0, 1, 2, 0, 2, 3}};
    const Mesh noTriangles{"three vertices and no triangles",
                           kTrianglePositions,
                           {kTriangleNormal, kTriangleNormal, kTriangleNormal},
                           kTriangleUvs,
                           {}};
    const Mesh empty{"an empty mesh (no vertices, no triangles)", {}, {}, {}, {}};
    expectTangents(
        {trailing, quad, noTriangles, empty}, [](std::size_t, const Answers&) { return kAnyTangent; },
        "One tangent per vertex");
}

GRADED_TEST(Lab07, ProperTangentFrames, 5) {
    std::vector<Mesh> meshes = meshesOf({plane(), cube(), sphere(), torus(), wall(), mirroredSphere()});
    meshes.push_back(leaningNormals());
    meshes.push_back(vase().mesh);
    const auto proper = [&meshes](std::size_t m, const Answers&) -> VertexRule {
        const Mesh& mesh = meshes[m];
        return [&mesh](std::uint32_t v, const vec4& got) { return frameProblem(mesh.normals[v], got); };
    };
    expectTangents(meshes, proper,
                   kWhyFrames +
                       ", an orthonormal frame: Gram-Schmidt, t = sumT − (N·sumT) N, makes T perpendicular "
                       "to N, t/|t| makes it unit, and w is the handedness, +1 or −1");
}

GRADED_TEST(Lab07, TangentsFollowTheParametrisation, 5) {
    const std::vector<Known> known = {plane(), cube(), sphere(), torus()};
    expectTangents(meshesOf(known), knownFrames(known),
                   "T points where u grows: on the project's generated meshes the exact tangent of their "
                   "parametrisation (geometry/mesh.h: +x on the plane, growing longitude on the UV sphere and the "
                   "torus, each face's own +u on the cube), to within the half segment by which a vertex's "
                   "triangles lean on a round mesh; their uvs are not mirrored, so w = +1");
}

GRADED_TEST(Lab07, MirroredUvsAreLeftHanded, 4) {
    const std::vector<Known> known = {wall(), mirroredSphere(),
                                      mirroredV(plane(), "makePlane(2, 1.5, 4, 3) with v mirrored (v → 1 − v)")};
    expectTangents(meshesOf(known), knownFrames(known),
                   "Where the texture is mirrored (det < 0, as where a symmetric model shares one texture) the frame "
                   "is left-handed: w = −1, so that B = w cross(N, T) still points along +v; where u is mirrored T "
                   "itself turns round (on the wall's right half it points along −x): f = 1/det is negative there");
}

GRADED_TEST(Lab07, DegenerateUvsAddNothing, 3) {
    // A plane, its uvs turned by 90° (so that its T, +z, is no fallback a student may choose),
    // and the same plane with triangles without uv area among its own: three vertices of a grid
    // row (uvs on a line), three new vertices with one uv (the texture squeezed to a point), and
    // two of the plane's vertices with a new vertex that has the first one's uv.
    Mesh base = fromProject("makePlane(2, 2, 3, 3) with its uvs turned by 90° (u along +z)",
                            sandbox::makePlane(2.0f, 2.0f, 3, 3));
    for (vec2& uv : base.uvs) uv = vec2(1.0f - uv.y, uv.x);
    Mesh with = base;
    with.name = base.name +
                ", with triangles without uv area (det = 0) among its own: one along a grid row, one "
                "whose three uvs are equal, one whose first two are";
    const std::uint32_t n = std::uint32_t(base.positions.size());
    const vec2 squeezed{0.3f, 0.7f};
    const std::uint32_t kShared = 5, kOther = 10;  // two vertices of the plane
    with.positions.insert(with.positions.end(),
                          {{0.2f, 0.5f, 0.1f}, {0.9f, 0.4f, -0.3f}, {0.1f, 0.8f, 0.6f}, {-0.5f, 0.3f, 0.2f}});
    with.normals.insert(with.normals.end(), {{0, 1, 0}, glm::normalize(vec3(1, 1, 0)), {0, 0, 1}, {1, 0, 0}});
    with.uvs.insert(with.uvs.end(), {squeezed, squeezed, squeezed, base.uvs[kShared]});
    const std::vector<std::uint32_t> degenerate = {0, 1, 2, n, n + 1, n + 2, kShared, n + 3, kOther};
    // One after the first of the plane's triangles, one in the middle, one at the end.
    const std::size_t at[] = {3, with.indices.size() / 2 / 3 * 3, with.indices.size()};
    for (int k = 2; k >= 0; --k)
        with.indices.insert(with.indices.begin() + std::ptrdiff_t(at[k]), degenerate.begin() + 3 * k,
                            degenerate.begin() + 3 * k + 3);
    const auto rule = [&](std::size_t m, const Answers& answers) -> VertexRule {
        if (m == 0) return kAnyTangent;
        return [&](std::uint32_t v, const vec4& got) {
            if (v >= n) return fallbackProblem(with.normals[v], got);
            const vec4 own = answers[0].size() == base.positions.size() ? answers[0][v] : vec4(NAN);
            return sameTangent(own, got) ? std::string() : str(own) + ", yours for the same vertex without them";
        };
    };
    expectTangents({base, with}, rule,
                   "A triangle without uv area (det = 0: its uvs equal, or on a line) gives no direction and adds "
                   "nothing: every other vertex gets what it gets without such triangles, and a vertex only they use "
                   "the fallback frame (any unit T perpendicular to N, w = +1)");
}

GRADED_TEST(Lab07, UnusedVerticesGetAFrame, 2) {
    // The triangle among vertices no triangle uses, with normals along every axis and between.
    const std::vector<vec3> unusedNormals = {{1, 0, 0},
                                             {-1, 0, 0},
                                             {0, 1, 0},
                                             {0, -1, 0},
                                             {0, 0, -1},
                                             glm::normalize(vec3(1, 1, 1)),
                                             glm::normalize(vec3(-0.3f, 0.9f, 0.3f))};
    Mesh among{
        "a triangle in z = 0 (uvs its x and y) after one vertex no triangle uses and before six more, with "
        "normals along every axis and between them",
        {},
        {},
        {},
        {1, 2, 3}};
    for (std::size_t k = 0; k < unusedNormals.size() + 3; ++k) {
        const bool used = k >= 1 && k <= 3;
        among.positions.push_back(used ? kTrianglePositions[k - 1] : vec3(float(k), 2.0f, -1.0f));
        among.uvs.push_back(used ? kTriangleUvs[k - 1] : vec2(0.25f * float(k)));
        among.normals.push_back(used ? kTriangleNormal : unusedNormals[k == 0 ? 0 : k - 3]);
    }
    // sumT = +x at vertex 0, whose normal is +x too: t = sumT − (N·sumT) N = 0, no direction.
    const Mesh alongNormal{"the triangle in z = 0 whose vertex 0 has the normal +x, along its T (the uvs' +u)",
                           kTrianglePositions,
                           {{1, 0, 0}, kTriangleNormal, kTriangleNormal},
                           kTriangleUvs,
                           {0, 1, 2}};
    const Mesh noTriangles{"three vertices and no triangles",
                           kTrianglePositions,
                           {kTriangleNormal, glm::normalize(vec3(1, 1, 0)), {-1, 0, 0}},
                           kTriangleUvs,
                           {}};
    const std::vector<Mesh> meshes = {among, alongNormal, noTriangles};
    const auto rule = [&meshes](std::size_t m, const Answers&) -> VertexRule {
        const Mesh& mesh = meshes[m];
        return [&mesh](std::uint32_t v, const vec4& got) {
            const bool hasDirection = mesh.normals[v] == kTriangleNormal && usageOf(mesh, v).withArea > 0;
            if (!hasDirection) return fallbackProblem(mesh.normals[v], got);
            return alongWithin(dvec3(vec3(kTriangleFrame)), kTriangleFrame.w, kRoundingDegrees, got);
        };
    };
    expectTangents(meshes, rule,
                   "Where t has no direction (no triangle with uv area uses the vertex, so sumT = 0; or N lies along "
                   "sumT) tangents.h gives the fallback frame: any unit T perpendicular to N and w = +1, never NaN or "
                   "(0, 0, 0)");
}

GRADED_TEST(Lab07, ObjModelFrames, 2) {
    const std::vector<Known> known = {vase()};
    const RuleOf along = knownFrames(known);
    const auto rule = [&known, &along](std::size_t m, const Answers& answers) -> VertexRule {
        return [&mesh = known[m].mesh, alongLathe = along(m, answers)](std::uint32_t v, const vec4& got) {
            const std::string problem = frameProblem(mesh.normals[v], got);
            return problem.empty() ? alongLathe(v, got) : problem;
        };
    };
    expectTangents(meshesOf(known), rule,
                   kWhyFrames +
                       ". The vase (an OBJ file: it brings no tangents) is a lathe whose u runs once "
                       "around its axis, its normals the lathe's own: every vertex needs a proper frame, T "
                       "unit and perpendicular to N, around the axis where u grows (within half of one of "
                       "its 48 segments), w = +1 (its uvs are not mirrored)");
}

}  // namespace public_lab07_tangents
