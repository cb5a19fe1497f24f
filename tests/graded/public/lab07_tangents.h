#pragma once
// Lab 07's C++ part, computeTangents (labs/07_bump_mapping/tangents.h), as its public and hidden
// graded tests both run it: the student's file is built with our probe
// (probes/tangents_probe.cpp) into a program of its own and run in a child process, once per
// test on all of that test's meshes (grading/student_cpp.h), so a compile error, a crash or a
// hang costs points, not the grader. Here: the meshes (positions, unit normals, uvs and
// triangles, all in OBJECT space), running the student's function on them, describing a
// vertex, and judging every vertex's tangent by the rule a test gives, in the lecture's words.
// Nothing here computes a triangle's T or B: the public tests know each vertex's frame from
// how its mesh was made, the hidden ones from tangents.h's formula.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "07_bump_mapping/scene.h"
#include "core/paths.h"
#include "geometry/mesh.h"
#include "geometry/obj.h"
#include "harness.h"
#include "public/probe_answers.h"
#include "student_cpp.h"

namespace lab07 {

using glm::dvec3;
using glm::vec2;
using glm::vec3;
using glm::vec4;
using grading::finite;
using grading::str;

inline const grading::StudentProgram kProgram{7, "07_bump_mapping", "tangents.cpp",
                                              "tests/graded/probes/tangents_probe.cpp"};
inline const bool kBuiltBeforeTests = grading::buildBeforeTests(kProgram);

// A tangent frame computed in float is unit, and perpendicular to its unit normal, within
// ~1e-6 (the rounding of |t| and of N·sumT); a frame off by more is not tangents.h's.
constexpr double kFrameTolerance = 1e-4;

inline const std::string kWhyFrames =
    "凹凸贴图 Bump mapping perturbs the normal in TANGENT space (扰动每个像素的曲面法线), so every vertex "
    "needs its frame TBN: T along +u of the texture, B = w cross(N, T) along +v, N the vertex normal";
inline const std::string kHint =
    "Check tangents.h's rules: for each triangle with det = du1 dv2 − du2 dv1 ≠ 0, T = f (dv2 E1 − dv1 E2) and "
    "B = f (du1 E2 − du2 E1), f = 1/det, added unnormalised to sumT and sumB of its three vertices; for each "
    "vertex Gram-Schmidt t = sumT − (N·sumT) N, T = t/|t|, w = −1 where cross(N, T)·sumB < 0, else +1; where t "
    "has no direction, any unit T perpendicular to N and w = +1.";

// ---------------------------------------------------------------- meshes

struct Mesh {
    std::string name;  // in messages
    std::vector<vec3> positions, normals;
    std::vector<vec2> uvs;
    std::vector<std::uint32_t> indices;
    std::size_t triangles() const { return indices.size() / 3; }
};

inline Mesh fromProject(const std::string& name, const sandbox::MeshData& data) {
    return {name, data.positions, data.normals, data.uvs, data.indices};
}

// Appends `part`'s vertices and triangles to `mesh` (its indices moved past mesh's vertices).
inline void append(Mesh& mesh, const Mesh& part) {
    const auto base = std::uint32_t(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
    mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
    mesh.uvs.insert(mesh.uvs.end(), part.uvs.begin(), part.uvs.end());
    for (std::uint32_t i : part.indices) mesh.indices.push_back(base + i);
}

// The triangle's uv determinant du1 dv2 − du2 dv1, in double: 0 where its uvs have no area
// (exactly, on the grader's meshes), negative where the texture is mirrored.
inline double uvDeterminant(const Mesh& mesh, std::size_t triangle) {
    const std::uint32_t* v = &mesh.indices[3 * triangle];
    const glm::dvec2 d1 = glm::dvec2(mesh.uvs[v[1]]) - glm::dvec2(mesh.uvs[v[0]]);
    const glm::dvec2 d2 = glm::dvec2(mesh.uvs[v[2]]) - glm::dvec2(mesh.uvs[v[0]]);
    return d1.x * d2.y - d2.x * d1.y;
}

struct Usage {
    std::size_t withArea = 0, withoutArea = 0;  // triangles with and without uv area
};
inline Usage usageOf(const Mesh& mesh, std::uint32_t vertex) {
    Usage usage;
    for (std::size_t t = 0; t < mesh.triangles(); ++t)
        if (std::count(&mesh.indices[3 * t], &mesh.indices[3 * t] + 3, vertex) > 0)
            ++(uvDeterminant(mesh, t) != 0.0 ? usage.withArea : usage.withoutArea);
    return usage;
}

inline std::string counted(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}
inline std::string str(const vec2& v) { return "(" + str(v.x) + ", " + str(v.y) + ")"; }

inline std::string describeVertex(const Mesh& mesh, std::uint32_t v) {
    const Usage usage = usageOf(mesh, v);
    std::ostringstream s;
    s << "vertex " << v << " at " << str(mesh.positions[v]) << " with normal N = " << str(mesh.normals[v]) << " and uv "
      << str(mesh.uvs[v]) << ", in ";
    if (usage.withArea + usage.withoutArea == 0) return s.str() + "no triangle";
    if (usage.withArea) s << counted(usage.withArea, "triangle", "triangles") << " with uv area";
    if (usage.withArea && usage.withoutArea) s << " and ";
    if (usage.withoutArea) s << counted(usage.withoutArea, "triangle", "triangles") << " without uv area (det = 0)";
    return s.str();
}

// ---------------------------------------------------------------- meshes whose frames are known

// A vertex on a closed mesh's seam (u = 0 or 1) is only in the triangles on its side: their T
// are chords that point half a segment further round, and Gram-Schmidt only brings them
// closer. Every other vertex's T lies between the chords on its two sides. So on a round mesh
// of S segments each T is within 180°/S of the exact tangent; on a flat one it is exact.
inline double halfSegmentDegrees(int segments) { return 180.0 / segments; }
// Float rounding, and the vase's positions written with 6 decimals (which turns a chord of it
// by up to ~0.003°).
constexpr double kRoundingDegrees = 0.05;
constexpr double kFlat = 0.0;  // a flat mesh's T is exact

// The generated meshes besides the lab's sphere (07_bump_mapping/scene.h): a torus, a plane, a cube.
constexpr int kTorusSegments = 32, kTubeSegments = 12;
constexpr float kTorusRadius = 1.0f, kTubeRadius = 0.4f;
constexpr float kPlaneWidth = 2.0f, kPlaneDepth = 1.5f;
constexpr int kPlaneColumns = 4, kPlaneRows = 3;
// The lab's OBJ model, and make_vase.py's SEGMENTS around its axis.
constexpr const char* kVaseFile = "assets/models/vase.obj";
constexpr int kVaseSegments = 48;

// A mesh and the frame each vertex must get: T along frames[v].xyz within `degrees`, w = frames[v].w.
struct Known {
    Mesh mesh;
    std::vector<vec4> frames;
    double degrees = kFlat;
};

// A generator's mesh, with its exact tangents (w = +1: no generator mirrors its uvs).
inline Known generated(const std::string& name, const sandbox::MeshData& data, double degrees) {
    return {fromProject(name, data), data.tangents, degrees + kRoundingDegrees};
}

// The lab's sphere of frames (the tangent_frame view's): its uvs tiled kSphereTiles times.
inline Known sphere() {
    namespace bm = bump_mapping;
    sandbox::MeshData data = sandbox::makeUVSphere(bm::kSphereRadius, bm::kFrameSphereSegments, bm::kFrameSphereRings);
    for (vec2& uv : data.uvs) uv *= bm::kSphereTiles;
    return generated(
        "the lab's sphere, makeUVSphere(1, 24, 12) with its uvs scaled by (4, 2) (each pole triangle "
        "has a pole vertex of its own)",
        data, halfSegmentDegrees(bm::kFrameSphereSegments));
}
inline Known torus() {
    return generated("makeTorus(1, 0.4, 32, 12)",
                     sandbox::makeTorus(kTorusRadius, kTubeRadius, kTorusSegments, kTubeSegments),
                     halfSegmentDegrees(kTorusSegments));
}
inline Known plane() {
    return generated("makePlane(2, 1.5, 4, 3) (in y = 0, u along +x)",
                     sandbox::makePlane(kPlaneWidth, kPlaneDepth, kPlaneColumns, kPlaneRows), kFlat);
}
inline Known cube() { return generated("makeCube(1) (each face's uvs cover [0, 1]²)", sandbox::makeCube(1.0f), kFlat); }

// `known` with u mirrored (u → 1 − u): T, which points where u grows, turns round, and the
// frame is left-handed (w = −1), B still along +v.
inline Known mirroredU(Known known, const std::string& name) {
    known.mesh.name = name;
    for (vec2& uv : known.mesh.uvs) uv.x = 1.0f - uv.x;
    for (vec4& f : known.frames) f = vec4(-vec3(f), -1.0f);
    return known;
}
// `known` with v mirrored (v → 1 − v): T stays, B = w cross(N, T) turns round: w = −1.
inline Known mirroredV(Known known, const std::string& name) {
    known.mesh.name = name;
    for (vec2& uv : known.mesh.uvs) uv.y = 1.0f - uv.y;
    for (vec4& f : known.frames) f.w = -1.0f;
    return known;
}

// `a` and `b` side by side in one mesh, `b` moved by `offset` (no vertex shared).
inline Known joined(const std::string& name, const Known& a, Known b, const vec3& offset) {
    Known both = a;
    both.mesh.name = name;
    for (vec3& p : b.mesh.positions) p += offset;
    append(both.mesh, b.mesh);
    both.frames.insert(both.frames.end(), b.frames.begin(), b.frames.end());
    both.degrees = std::max(a.degrees, b.degrees);
    return both;
}

// A wall like the lab's: two halves, the right one's u mirrored (as symmetric models share
// one texture), no vertex shared between them.
inline Known wall() {
    const Known half = plane();
    return joined(
        "a wall of two makePlane(2, 1.5, 4, 3) halves side by side, the right half's u mirrored (u → 1 − "
        "u: on it u grows along −x)",
        half, mirroredU(half, ""), vec3(kPlaneWidth, 0.0f, 0.0f));
}
inline Known mirroredSphere() {
    return mirroredU(sphere(), "the lab's sphere with u mirrored (u → 1 − u: u grows against the longitude)");
}

// The vase: a lathe, whose u grows around the +y axis: at (x, y, z) along (z, 0, −x).
inline Known vase() {
    const sandbox::MeshData data = sandbox::loadObj(sandbox::sourceRoot() + "/" + kVaseFile);
    Known known{fromProject(kVaseFile, data), {}, halfSegmentDegrees(kVaseSegments) + kRoundingDegrees};
    for (const vec3& p : data.positions) known.frames.push_back(vec4(glm::normalize(vec3(p.z, 0.0f, -p.x)), 1.0f));
    return known;
}

inline std::vector<Mesh> meshesOf(const std::vector<Known>& known) {
    std::vector<Mesh> meshes;
    for (const Known& k : known) meshes.push_back(k.mesh);
    return meshes;
}

// ---------------------------------------------------------------- frames

inline double degreesBetween(const dvec3& a, const dvec3& b) {
    return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}
inline std::string handedness(float w) { return w == 1.0f ? "+1" : w == -1.0f ? "−1" : str(w); }

// "" when `got` is a proper frame at a vertex with unit normal `normal` (finite, T unit and
// perpendicular to N, w = ±1); else what it must be.
inline std::string frameProblem(const vec3& normal, const vec4& got) {
    const dvec3 t(got);
    if (!finite(got)) return "a finite tangent (no NaN or Inf)";
    if (!(std::abs(glm::length(t) - 1.0) <= kFrameTolerance))
        return "T unit (|T| = 1; yours has |T| = " + str(float(glm::length(t))) + ")";
    if (!(std::abs(glm::dot(t, dvec3(normal))) <= kFrameTolerance))
        return "T perpendicular to N (T·N = 0; yours has T·N = " + str(float(glm::dot(t, dvec3(normal)))) + ")";
    if (got.w != 1.0f && got.w != -1.0f) return "w = +1 or −1 (yours is " + str(got.w) + ")";
    return "";
}

// "" when `got` is a fallback frame (tangents.h: any unit T perpendicular to N, w = +1).
inline std::string fallbackProblem(const vec3& normal, const vec4& got) {
    const std::string problem = frameProblem(normal, got);
    if (!problem.empty()) return "the fallback frame: " + problem;
    return got.w == 1.0f ? "" : "the fallback frame, with w = +1 (yours is " + handedness(got.w) + ")";
}

// ---------------------------------------------------------------- judging

// A test's rule for vertex v: "" when the student's tangent `got` is right, else what it must
// be ("T along (1, 0, 0) and w = +1 (yours: 37° from it)").
using VertexRule = std::function<std::string(std::uint32_t v, const vec4& got)>;

// Any tangent at all (for a test that asks only for their number).
inline const VertexRule kAnyTangent = [](std::uint32_t, const vec4&) { return std::string(); };

// The same tangent, to kFrameTolerance (NaN where the other is NaN).
inline bool sameTangent(const vec4& a, const vec4& b) {
    for (int i = 0; i < 4; ++i)
        if (!(std::isnan(a[i]) && std::isnan(b[i])) && !(std::abs(double(a[i]) - double(b[i])) <= kFrameTolerance))
            return false;
    return true;
}

inline std::string sizeMessage(const Mesh& mesh, std::size_t got) {
    std::ostringstream s;
    s << "computeTangents returned " << got << " tangents for the " << mesh.positions.size() << " vertices of "
      << mesh.name << ": it must return one per vertex (positions.size()), also for a vertex no triangle uses.";
    std::uint32_t largest = 0;
    for (std::uint32_t i : mesh.indices) largest = std::max(largest, i);
    if (!mesh.indices.empty() && got == std::size_t(largest) + 1)
        s << " Yours stops at the largest index, but the vertices after it need a tangent too.";
    else if (got > 0 && got == mesh.triangles())
        s << " Yours has one per triangle: each triangle's T is summed at its three vertices, and each vertex "
             "gets one frame.";
    else if (got > 0 && got == mesh.indices.size())
        s << " Yours has one per triangle corner (indices.size()): a vertex shared by several triangles gets one "
             "tangent, from the sum of theirs.";
    return s.str();
}

// Why vertex v's tangent is NaN or Inf, in tangents.h's terms.
inline std::string whyNotFinite(const Mesh& mesh, std::uint32_t v) {
    const Usage usage = usageOf(mesh, v);
    if (usage.withoutArea)
        return "A triangle with no uv area (det = 0: its uvs are equal or on a line) has no direction to give: f = "
               "1/det is infinite and its T and B NaN, which spread to its vertices' sums. Skip such a triangle: it "
               "adds nothing.";
    if (usage.withArea == 0)
        return "No triangle with uv area uses this vertex, so sumT = 0 and t/|t| is 0/0 = NaN. Where t has no "
               "direction (|t| <= kNoDirection |sumT|), give the fallback: any unit vector perpendicular to N, w = "
               "+1.";
    return "Where t = sumT − (N·sumT) N has no direction (|t| <= kNoDirection |sumT|: sumT along N), t/|t| is not a "
           "direction: give the fallback, any unit vector perpendicular to N, w = +1. Never NaN.";
}

// How the student's tangents of a mesh fare by a test's rule.
struct Verdict {
    bool sizeRight = true;
    std::size_t wrong = 0, nonFinite = 0;
    std::uint32_t shown = 0;  // the first wrong vertex, the first NaN or Inf one if any
    std::string expected;     // what it must get
    bool right() const { return sizeRight && wrong == 0; }
};

inline Verdict judge(const Mesh& mesh, const std::vector<vec4>& got, const VertexRule& rule) {
    Verdict verdict;
    verdict.sizeRight = got.size() == mesh.positions.size();
    if (!verdict.sizeRight) return verdict;
    for (std::uint32_t v = 0; v < got.size(); ++v) {
        std::string why = rule(v, got[v]);
        if (why.empty()) continue;
        const bool broken = !finite(got[v]);
        if (verdict.wrong++ == 0 || (broken && verdict.nonFinite == 0)) verdict.shown = v, verdict.expected = why;
        verdict.nonFinite += broken;
    }
    return verdict;
}

// "computeTangents is wrong for 3 of the 20 vertices of <mesh> (1 of them NaN or Inf)".
inline std::string howMany(const Mesh& mesh, const Verdict& verdict) {
    std::string s = "computeTangents is wrong for " + std::to_string(verdict.wrong) + " of the " +
                    std::to_string(mesh.positions.size()) + " vertices of " + mesh.name;
    if (verdict.nonFinite) s += " (" + std::to_string(verdict.nonFinite) + " of them NaN or Inf)";
    return s;
}

// The failure of a wrong verdict: how many are wrong, `statement` (why), one of them, and why
// a NaN came, or likely() (the typical mistake that gives these tangents, "" when none does),
// or kHint.
inline std::string failureMessage(const Mesh& mesh, const std::vector<vec4>& got, const Verdict& verdict,
                                  const std::string& statement, const std::function<std::string()>& likely) {
    if (!verdict.sizeRight) return sizeMessage(mesh, got.size());
    std::ostringstream s;
    s << howMany(mesh, verdict) << ". " << statement << ".\nFor example " << describeVertex(mesh, verdict.shown)
      << ": expected " << verdict.expected << "; yours is " << str(got[verdict.shown]) << ".\n";
    if (verdict.nonFinite) return s.str() + whyNotFinite(mesh, verdict.shown);
    const std::string mistake = likely();
    return s.str() + (mistake.empty() ? kHint : "Likely mistake: " + mistake);
}

// A rule: T along `want` (unit) within `degrees`, and w = `w`.
inline std::string alongWithin(const dvec3& want, float w, double degrees, const vec4& got) {
    const bool direction = finite(got) && glm::length(dvec3(got)) > 0.0;
    const double off = direction ? degreesBetween(dvec3(got), want) : 0.0;
    if (direction && off <= degrees && got.w == w) return "";
    std::string s = "T along " + str(vec3(want)) + " (within " + str(float(degrees)) + "°) and w = " + handedness(w);
    if (finite(got))
        s += std::string(" (yours: ") + (direction ? str(float(off)) + "° from it" : "no direction") +
             ", w = " + handedness(got.w) + ")";
    return s;
}

// ---------------------------------------------------------------- running the student's function

inline std::string probeInput(const std::vector<Mesh>& meshes) {
    std::string text = "meshes " + std::to_string(meshes.size()) + "\n";
    for (const Mesh& mesh : meshes) {
        graded::writeVectors(text, "positions", mesh.positions);
        graded::writeVectors(text, "normals", mesh.normals);
        graded::writeVectors(text, "uvs", mesh.uvs);
        text += "indices " + std::to_string(mesh.indices.size()) + "\n";
        for (std::uint32_t i : mesh.indices) text += std::to_string(i) + "\n";
    }
    return text;
}

inline bool parseAnswers(const std::string& output, std::size_t meshes, std::vector<std::vector<vec4>>& tangents) {
    std::istringstream in(output);
    std::string word, rest;
    std::size_t count = 0;
    if (!(in >> word >> count) || word != "meshes" || count != meshes) return false;
    tangents.resize(count);
    for (std::vector<vec4>& t : tangents)
        if (!graded::readVectors(in, "tangents", t)) return false;
    return !(in >> rest);
}

// Runs the student's computeTangents on every mesh, in one run of the program. A compile
// error, crash, hang or exception fails the test (and the caller ends it: false).
inline bool runStudent(const std::vector<Mesh>& meshes, std::vector<std::vector<vec4>>& tangents) {
    const grading::StudentBuild& build = grading::compileStudentProgram(kProgram);
    if (!build.built) {
        ADD_FAILURE() << build.messages;
        return false;
    }
    const grading::StudentRun run = grading::runStudentProgram(build, probeInput(meshes));
    if (!run.failure.empty()) {
        std::string on;
        for (const Mesh& mesh : meshes) on += (on.empty() ? "" : "; ") + mesh.name;
        ADD_FAILURE() << "your computeTangents " << run.failure << " on one of: " << on;
        return false;
    }
    if (!parseAnswers(run.output, meshes.size(), tangents)) {
        ADD_FAILURE() << "the grader could not read what its probe wrote (a bug of the grader)";
        return false;
    }
    return true;
}

using Answers = std::vector<std::vector<vec4>>;  // the student's tangents, per mesh
// A test's rule for the vertices of its mesh m, which may look at the student's tangents of
// its other meshes.
using RuleOf = std::function<VertexRule(std::size_t mesh, const Answers& answers)>;
// The likely mistake behind the student's tangents of a mesh, "" when none is seen.
using Likely = std::function<std::string(const Mesh& mesh, const std::vector<vec4>& tangents)>;

// Runs computeTangents on every mesh in one run and judges each mesh's tangents by its rule:
// the first mesh they fail on is told in full, the others after it in a line each.
inline void expectTangents(const std::vector<Mesh>& meshes, const RuleOf& ruleOf, const std::string& statement,
                           const Likely& likely) {
    Answers answers;
    if (!runStudent(meshes, answers)) return;
    std::string message;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const Verdict verdict = judge(meshes[m], answers[m], ruleOf(m, answers));
        if (verdict.right()) continue;
        if (message.empty())
            message = failureMessage(meshes[m], answers[m], verdict, statement,
                                     [&] { return likely(meshes[m], answers[m]); });
        else
            message += "\nAlso: " +
                       (verdict.sizeRight ? howMany(meshes[m], verdict) : sizeMessage(meshes[m], answers[m].size())) +
                       ".";
    }
    if (!message.empty()) ADD_FAILURE() << message;
}

// What a public test saw, for its hidden diagnosis (grading/diagnosis.h): a mesh and the
// student's tangents of it.
struct TangentsSeen {
    const Mesh& mesh;
    const std::vector<vec4>& tangents;
};

}  // namespace lab07
