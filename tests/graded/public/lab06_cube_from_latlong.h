#pragma once
// Lab 06's C++ part, cubeFaceDirection and cubeFacesFromLatLong
// (labs/06_environment_mapping/cube_from_latlong.h), as its public and hidden graded tests both
// run them: the student's file is built with our probe (probes/cube_from_latlong_probe.cpp) and
// the framework's GL-free texture/conventions.cpp into a program of its own and run in a child
// process (grading/student_cpp.h), so a compile error, a crash or a hang costs points, not the
// grader. Here: the faces' names and axes, GL's layout of the 立方体贴图 cube map as which face
// meets which at each edge (a fact of the cube, read off the spec's table), a 球面环境贴图
// spherical (lat-long) map whose texels hold their own direction, running the student's
// functions and reading what came back. Nothing here turns (face, s, t) into a direction or a
// direction into (face, s, t): the hidden tests do that, with GL's rule (cube_oracle.h).
// Directions are in WORLD space (right-handed, +y up).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "harness.h"
#include "image/image.h"
#include "probe_answers.h"
#include "student_cpp.h"
#include "texture/conventions.h"

namespace lab06_cube {

using glm::vec3;
using grading::str;
using Faces = std::array<sandbox::Image, sandbox::kCubeFaces>;

inline const grading::StudentProgram kProgram{
    6, "06_environment_mapping", "cube_from_latlong.cpp", "tests/graded/probes/cube_from_latlong_probe.cpp",
    {"common/image/image.h", "common/texture/conventions.h", "common/texture/conventions.cpp"}};
inline const bool kBuiltBeforeTests = grading::buildBeforeTests(kProgram);

constexpr int kFaces = sandbox::kCubeFaces;
// In GL order; the default camera looks down -Z, so -Z is ahead and +Z behind.
inline const char* const kFaceNames[kFaces] = {"+X (right)", "-X (left)",   "+Y (up)",
                                               "-Y (down)",  "+Z (behind)", "-Z (ahead)"};
inline const vec3 kFaceAxes[kFaces] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
// The face a direction belongs to, in the lecture's words (the right face has x > |y| and x > |z|).
inline const char* const kFaceRules[kFaces] = {
    "x > |y| and x > |z|", "-x > |y| and -x > |z|", "y > |x| and y > |z|",
    "-y > |x| and -y > |z|", "z > |x| and z > |y|", "-z > |x| and -z > |y|"};

// GL's layout: the face that meets face f at its edge s = 0, s = 1, t = 0 and t = 1 (on the
// side faces t = 0 is the top edge, next to +Y). Seen from inside, a side face is mirrored
// left-right and +Y/-Y top-bottom: that is GL's convention (texture/texture.h).
enum Edge { kS0, kS1, kT0, kT1, kEdges };
inline const char* const kEdgeNames[kEdges] = {"s = 0", "s = 1", "t = 0", "t = 1"};
inline constexpr int kNeighbours[kFaces][kEdges] = {
    {4, 5, 2, 3},  // +X: +Z at s = 0, -Z at s = 1, +Y at t = 0, -Y at t = 1
    {5, 4, 2, 3},  // -X
    {1, 0, 5, 4},  // +Y: -X at s = 0, +X at s = 1, -Z at t = 0, +Z at t = 1
    {1, 0, 4, 5},  // -Y
    {1, 0, 2, 3},  // +Z
    {0, 1, 2, 3},  // -Z
};

// ---------------------------------------------------------------- what the tests ask

struct Query {
    int face = 0;
    float s = 0.5f, t = 0.5f;
};
inline std::string describe(const Query& q) {
    return "cubeFaceDirection(" + std::to_string(q.face) + ", " + str(q.s) + ", " + str(q.t) + ")";
}

struct Panorama {
    std::string name;  // in messages
    sandbox::Image latLong;
    int faceSize = 0;
};

// What the student's functions gave: a direction per query, six faces per panorama (a face
// whose pixels do not number width x height is marked broken and has none).
struct Answers {
    std::vector<vec3> directions;
    std::vector<Faces> faces;
    std::vector<std::array<bool, kFaces>> broken;
};

// What a public test saw, for its hidden diagnosis (grading/diagnosis.h).
struct DirectionsSeen {
    const std::vector<Query>& queries;
    const std::vector<vec3>& got;
};
struct FacesSeen {
    const Panorama& panorama;
    const Faces& faces;
};

// ---------------------------------------------------------------- panoramas

// Texel colour <-> direction (world space, unit): each component -1..1 as 0..255, alpha opaque.
constexpr float kMaxChannel = 255.0f;
inline glm::u8vec4 encodeDirection(const vec3& d) {
    const vec3 c = glm::round((d * 0.5f + 0.5f) * kMaxChannel);
    return {c.x, c.y, c.z, kMaxChannel};
}
inline vec3 decodeDirection(const glm::u8vec4& c) { return vec3(c) / kMaxChannel * 2.0f - 1.0f; }

// A lat-long map whose every texel holds the direction through its centre (the framework's
// latLongDirection): a face pixel made from it shows where that pixel looks.
inline Panorama directionPanorama(int width, int height, int faceSize) {
    Panorama p{"a " + std::to_string(width) + " x " + std::to_string(height) +
                   " lat-long map whose texels hold their direction (r, g, b = x, y, z), made into " +
                   std::to_string(faceSize) + " x " + std::to_string(faceSize) + " faces",
               sandbox::Image(width, height), faceSize};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            p.latLong.set(x, y, encodeDirection(sandbox::latLongDirection({(x + 0.5f) / width, (y + 0.5f) / height})));
    return p;
}

// ---------------------------------------------------------------- running the student's functions

inline std::string probeInput(const std::vector<Query>& queries, const std::vector<Panorama>& panoramas) {
    std::ostringstream text;
    char line[128];
    text << "directions " << queries.size() << "\n";
    for (const Query& q : queries) {
        std::snprintf(line, sizeof line, "%d %a %a\n", q.face, double(q.s), double(q.t));
        text << line;
    }
    text << "panoramas " << panoramas.size() << "\n";
    for (const Panorama& p : panoramas) {
        text << "latlong " << p.latLong.width << " " << p.latLong.height << " " << p.faceSize << "\n";
        for (std::size_t i = 0; i < p.latLong.pixels.size(); i += 4) {
            const std::uint8_t* c = &p.latLong.pixels[i];
            std::snprintf(line, sizeof line, "%02x%02x%02x%02x\n", c[0], c[1], c[2], c[3]);
            text << line;
        }
    }
    return text.str();
}

// One face as the probe writes it: "face W H pixels" and W*H pixels "rrggbbaa", or "face W H broken".
inline bool parseFace(std::istream& in, sandbox::Image& face, bool& broken) {
    std::string word, kind, token;
    int width = 0, height = 0;
    if (!(in >> word >> width >> height >> kind) || word != "face" || width < 0 || height < 0) return false;
    face = sandbox::Image();
    face.width = width, face.height = height;  // as the student made it, even when broken
    broken = kind == "broken";
    if (broken || std::int64_t(width) * height == 0) return broken || kind == "pixels";
    if (kind != "pixels") return false;
    face = sandbox::Image(width, height);
    for (std::size_t i = 0; i < face.pixels.size(); i += 4) {
        if (!(in >> token) || token.size() != 8) return false;
        char* end = nullptr;
        const unsigned long rgba = std::strtoul(token.c_str(), &end, 16);
        if (*end != '\0') return false;
        for (int c = 0; c < 4; ++c) face.pixels[i + std::size_t(c)] = std::uint8_t(rgba >> (24 - 8 * c));
    }
    return true;
}

inline bool parseAnswers(const std::string& output, Answers& answers) {
    std::istringstream in(output);
    if (!graded::readVectors(in, "directions", answers.directions)) return false;
    std::string word;
    std::size_t count = 0;
    if (!(in >> word >> count) || word != "panoramas") return false;
    answers.faces.resize(count);
    answers.broken.resize(count);
    for (std::size_t p = 0; p < count; ++p)
        for (int f = 0; f < kFaces; ++f)
            if (!parseFace(in, answers.faces[p][size_t(f)], answers.broken[p][size_t(f)])) return false;
    std::string rest;
    return !(in >> rest);
}

// Runs cubeFaceDirection on every query and cubeFacesFromLatLong on every panorama, in one
// run of the student's program. A compile error, crash, hang or exception fails the test
// (and the caller ends it: false).
inline bool runStudent(const std::vector<Query>& queries, const std::vector<Panorama>& panoramas, Answers& answers) {
    const grading::StudentBuild& build = grading::compileStudentProgram(kProgram);
    if (!build.built) {
        ADD_FAILURE() << build.messages;
        return false;
    }
    const grading::StudentRun run = grading::runStudentProgram(build, probeInput(queries, panoramas));
    if (!run.failure.empty()) {
        std::string on = queries.empty() ? "" : std::to_string(queries.size()) + " directions";
        for (const Panorama& p : panoramas) on += (on.empty() ? "" : " and ") + p.name;
        ADD_FAILURE() << "your cubeFaceDirection or cubeFacesFromLatLong " << run.failure << " on " << on;
        return false;
    }
    if (!parseAnswers(run.output, answers) || answers.directions.size() != queries.size() ||
        answers.faces.size() != panoramas.size()) {
        ADD_FAILURE() << "the grader could not read what its probe wrote (a bug of the grader)";
        return false;
    }
    return true;
}

// ---------------------------------------------------------------- judging

inline bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every face of `panorama` is faceSize x faceSize (none when the panorama is empty or the size
// below 1), or the failure that says which is not.
inline ::testing::AssertionResult facesHaveTheirSize(const Panorama& panorama, const Faces& faces,
                                                     const std::array<bool, kFaces>& broken) {
    const bool none = panorama.latLong.empty() || panorama.faceSize < 1;
    const int size = none ? 0 : panorama.faceSize;
    for (int f = 0; f < kFaces; ++f) {
        const sandbox::Image& face = faces[size_t(f)];
        if (broken[size_t(f)])
            return ::testing::AssertionFailure()
                   << "cubeFacesFromLatLong on " << panorama.name << ": face " << kFaceNames[f] << " is " << face.width
                   << " x " << face.height << " but its pixels vector does not hold that many pixels: make each face "
                   << "with sandbox::Image(faceSize, faceSize) and set its pixels with set(x, y, colour).";
        if (face.width != size || face.height != size)
            return ::testing::AssertionFailure()
                   << "cubeFacesFromLatLong on " << panorama.name << ": face " << kFaceNames[f] << " is " << face.width
                   << " x " << face.height << ", expected " << size << " x " << size
                   << (none ? " (an empty panorama or a face size below 1 gives six empty Images)"
                            : " (every face is faceSize x faceSize)");
    }
    return ::testing::AssertionSuccess();
}

// "\nLikely mistake: ..." from the running public test's hidden diagnosis (diagnosis.h) of what
// it saw; "" in a handout, for a hidden test, or when it sees none.
template <class Seen>
std::string likelyMistake(const Seen& seen) {
    const std::string likely = grading::diagnosis(seen);
    return likely.empty() ? "" : "\nLikely mistake: " + likely;
}

// Runs cubeFacesFromLatLong on every panorama, in one run, and calls check(panorama, faces) for
// each whose faces have their size; faces of the wrong size fail the test, and so does a run
// that fails (which ends it).
template <class Check>
void checkFaces(const std::vector<Panorama>& panoramas, Check check) {
    Answers answers;
    if (!runStudent({}, panoramas, answers)) return;
    for (std::size_t p = 0; p < panoramas.size(); ++p) {
        const FacesSeen seen{panoramas[p], answers.faces[p]};
        const auto sized = facesHaveTheirSize(panoramas[p], answers.faces[p], answers.broken[p]);
        if (sized) check(panoramas[p], answers.faces[p]);
        else ADD_FAILURE() << sized.message() << likelyMistake(seen);
    }
}

}  // namespace lab06_cube
