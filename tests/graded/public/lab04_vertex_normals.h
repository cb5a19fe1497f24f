#pragma once
// Lab 04's C++ part, computeVertexNormals (labs/04_shading_frequency/vertex_normals.h), as its
// public and hidden graded tests both run it: the student's file is built with our probe
// (probes/vertex_normals_probe.cpp) into a program of its own and run in a child process per
// mesh (grading/student_cpp.h), so a compile error, a crash or a hang costs points, not the
// grader. Here: the meshes' form, running the student's function on them, and comparing what
// came back with what each vertex must get, in the lecture's words. Nothing here computes a
// face normal or averages one: what a vertex must get is given (by the mesh's construction, or
// by the student's own answer on another mesh, or by the lecture's scheme in the hidden tests).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "geometry/mesh.h"
#include "harness.h"
#include "public/probe_answers.h"
#include "student_cpp.h"

namespace lab04 {

using glm::dvec3;
using glm::vec3;
using grading::str;

inline const grading::StudentProgram kProgram{4, "04_shading_frequency", "vertex_normals.cpp",
                                              "tests/graded/probes/vertex_normals_probe.cpp"};
inline const bool kBuiltBeforeTests = grading::buildBeforeTests(kProgram);

// A unit normal computed in float is within ~1e-6 of the lecture's scheme computed in double
// precision (the reference solution: 1.4e-7). The mistakes named below move some normal of each mesh that
// catches them by 5e-3 or more (the least: area weighting on an icosphere, whose faces are
// nearly equal), mostly by far more.
constexpr double kNormalTolerance = 1e-4;
inline const std::string kLectureScheme =
    "计算每个顶点的法向量: 平均周围面法线 N_v = ΣN_i/‖ΣN_i‖, N_i the unit normals of the faces around v";
inline const std::string kHint =
    "Check, in the lecture's simple scheme: N_i = normalize((b−a)×(c−a)) for each face (a, b, c), "
    "counter-clockwise seen from outside; ΣN_i over every face that uses the vertex; N_v = ΣN_i/‖ΣN_i‖ at the "
    "end; a zero-area face adds nothing; (0, 0, 0) where ΣN_i = 0.";

struct Mesh {
    std::string name;  // in messages
    std::vector<vec3> positions;
    std::vector<std::uint32_t> indices;
    std::vector<bool> zeroArea;  // per face: it has no area, as the mesh was built (none when empty)
    std::size_t triangles() const { return indices.size() / 3; }
    bool hasZeroArea(std::size_t triangle) const { return triangle < zeroArea.size() && zeroArea[triangle]; }
};

inline std::string counted(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// ---------------------------------------------------------------- describing a vertex

struct Usage {
    std::size_t faces = 0, degenerateFaces = 0;
};
inline Usage usageOf(const Mesh& mesh, std::uint32_t vertex) {
    Usage usage;
    for (std::size_t t = 0; t < mesh.triangles(); ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.indices[3 * t + std::size_t(k)] == vertex) {
                ++(mesh.hasZeroArea(t) ? usage.degenerateFaces : usage.faces);
                break;
            }
    return usage;
}

inline std::string describeVertex(const Mesh& mesh, std::uint32_t v) {
    const Usage usage = usageOf(mesh, v);
    std::ostringstream s;
    s << "vertex " << v << " at " << str(mesh.positions[v]) << ", in " << counted(usage.faces, "face", "faces");
    if (usage.degenerateFaces)
        s << " and " << counted(usage.degenerateFaces, "degenerate (zero-area) one", "degenerate (zero-area) ones");
    return s.str();
}

inline std::string whyNotFinite(const Mesh& mesh, std::uint32_t v, bool expectedZero) {
    if (usageOf(mesh, v).degenerateFaces)
        return "A degenerate (zero-area) face has no normal: normalize((b−a)×(c−a)) of a zero vector is NaN (0/0). "
               "Skip such a face; it adds nothing.";
    if (expectedZero)
        return "Here ΣN_i = 0 (no face uses the vertex, or its face normals cancel), and ΣN_i/‖ΣN_i‖ is 0/0 = NaN: "
               "give such a vertex (0, 0, 0).";
    return "The lecture's formula gives a finite unit normal here.";
}

inline std::string sizeMessage(const Mesh& mesh, std::size_t got) {
    std::ostringstream s;
    s << "computeVertexNormals returned " << got << " normals for the " << mesh.positions.size()
      << " vertices of " << mesh.name << ": it must return one normal per vertex (positions.size()), (0, 0, 0) "
      << "for a vertex that no face uses.";
    std::uint32_t largest = 0;
    for (std::uint32_t i : mesh.indices) largest = std::max(largest, i);
    if (!mesh.indices.empty() && got == std::size_t(largest) + 1)
        s << " Yours stops at the largest index, but the vertices after it need a normal too.";
    if (got > 0 && got == mesh.triangles() && got != mesh.positions.size())
        s << " Yours has one per triangle: those are face normals, not vertex normals.";
    return s.str();
}

// ---------------------------------------------------------------- comparing

inline bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline bool closeTo(const dvec3& expected, const vec3& got) {
    const double tolerance = kNormalTolerance * std::max(1.0, glm::length(expected));
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(expected[i] - double(got[i])) <= tolerance)) return false;
    return true;
}
inline bool unitLength(const vec3& got) { return std::abs(glm::length(dvec3(got)) - 1.0) <= kNormalTolerance; }

// What each vertex must get: a given normal, or (nullopt) any unit normal; `statement` says
// why, after "computeVertexNormals is wrong for ... of <mesh>. ", and note(v) follows a given
// normal in the example ("" or " (yours for ...)").
struct Expected {
    std::vector<std::optional<dvec3>> normals;
    std::string statement = kLectureScheme;
    std::function<std::string(std::uint32_t)> note = [](std::uint32_t) { return std::string(); };
};
// What a public test saw: the mesh and the student's normals, for its hidden diagnosis
// (grading/diagnosis.h), which names the typical mistake that gives them.
struct NormalsSeen {
    const Mesh& mesh;
    const std::vector<vec3>& normals;
};

// The student's normals against `expected`; a failure says how many are wrong (NaN or Inf
// first), shows one, and ends with why a NaN came, or likelyMistake() (the typical mistake that
// gives these normals, "" when none does), or kHint.
inline ::testing::AssertionResult matchesExpected(const Mesh& mesh, const std::vector<vec3>& got,
                                                  const Expected& expected,
                                                  const std::function<std::string()>& likelyMistake) {
    if (got.size() != mesh.positions.size()) return ::testing::AssertionFailure() << sizeMessage(mesh, got.size());
    const auto right = [&](std::uint32_t v) {
        return expected.normals[v] ? closeTo(*expected.normals[v], got[v]) : unitLength(got[v]);
    };
    int wrong = 0, nonFinite = 0;
    std::uint32_t shown = 0;
    for (std::uint32_t v = 0; v < got.size(); ++v) {
        if (!finite(got[v])) {
            if (nonFinite++ == 0) shown = v;
            ++wrong;
        } else if (!right(v)) {
            if (wrong++ == 0 && nonFinite == 0) shown = v;
        }
    }
    if (wrong == 0) return ::testing::AssertionSuccess();
    auto failure = ::testing::AssertionFailure();
    failure << "computeVertexNormals is wrong for " << wrong << " of the " << got.size() << " vertices of "
            << mesh.name;
    if (nonFinite) failure << " (" << nonFinite << " of them NaN or Inf)";
    failure << ". " << expected.statement << ".\nFor example " << describeVertex(mesh, shown) << ": expected ";
    const std::optional<dvec3>& want = expected.normals[shown];
    if (want)
        failure << str(vec3(*want)) << expected.note(shown);
    else
        failure << "a unit normal";
    failure << ", yours " << str(got[shown]);
    if (finite(got[shown])) failure << " (length " << str(glm::length(got[shown])) << ")";
    failure << ".\n";
    if (nonFinite) return failure << whyNotFinite(mesh, shown, want && *want == dvec3(0.0));
    const std::string likely = likelyMistake();
    return failure << (likely.empty() ? kHint : likely);
}

// ---------------------------------------------------------------- running the student's function

inline std::string probeInput(const Mesh& mesh) {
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
inline bool parseNormals(const std::string& output, std::vector<vec3>& normals) {
    std::istringstream in(output);
    std::string rest;
    return graded::readVectors(in, "normals", normals) && !(in >> rest);
}

// Runs the student's computeVertexNormals on `mesh`. A compile error, crash, hang or exception
// fails the test (and the caller ends it: false).
inline bool runStudentNormals(const Mesh& mesh, std::vector<vec3>& normals) {
    const grading::StudentBuild& build = grading::compileStudentProgram(kProgram);
    if (!build.built) {
        ADD_FAILURE() << build.messages;
        return false;
    }
    const grading::StudentRun run = grading::runStudentProgram(build, probeInput(mesh));
    if (!run.failure.empty()) {
        ADD_FAILURE() << "your computeVertexNormals " << run.failure << " on " << mesh.name << " ("
                      << counted(mesh.positions.size(), "vertex", "vertices") << ", "
                      << counted(mesh.triangles(), "triangle", "triangles") << ")";
        return false;
    }
    if (!parseNormals(run.output, normals)) {
        ADD_FAILURE() << "the grader could not read what its probe wrote (a bug of the grader): " << run.output;
        return false;
    }
    return true;
}

}  // namespace lab04
