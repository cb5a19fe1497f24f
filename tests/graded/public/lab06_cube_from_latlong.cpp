// Lab 06 — 环境光贴图 Environment mapping, the C++ part's public graded tests: cubeFaceDirection
// and cubeFacesFromLatLong (labs/06_environment_mapping/cube_from_latlong.h), run as
// public/lab06_cube_from_latlong.h says, 24 of the C++ part's 40 points. What GL's 立方体贴图 cube
// map needs that takes no formula of the student's: each face's centre looks along its axis; a
// direction through a face has that face's axis as its largest component ("the right face has
// x > |y| and x > |z|"); each face's edges and corners look where it meets its neighbours (GL's
// layout, kNeighbours); the faces have their size, carry alpha, and every pixel made from a
// 球面环境贴图 lat-long map whose texels hold their direction looks through its own face, leaning
// towards the neighbour on its side. Where exactly GL samples each pixel, against GL's rule, is
// the hidden tests', and so is naming the likely mistake behind a failure here (diagnosis.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "harness.h"
#include "public/lab06_cube_from_latlong.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab06_cube_from_latlong {

namespace {

using namespace grading;
using namespace lab06_cube;

// Directions are compared by their unit vectors: float arithmetic is within 1e-6 of them.
constexpr float kDirectionTolerance = 1e-4f;
// A face coordinate inside the face, well away from its edges, for the major-axis test.
const float kInsideCoordinates[] = {0.03f, 0.2f, 0.37f, 0.5f, 0.61f, 0.8f, 0.97f};
// Faces that are no face: cubeFaceDirection gives (0, 0, 0).
const int kNoFaces[] = {-1, 6, 7, -100, 1000};

bool alongOrZero(const vec3& got, const vec3& want) {
    if (want == vec3(0.0f)) return got == vec3(0.0f);
    return finite(got) && glm::length(got) > 0.0f && glm::length(glm::normalize(got) - want) <= kDirectionTolerance;
}

// Each query's direction must point along want[i] (unit; (0, 0, 0): exactly zero); `statement`
// says why, after the failing query.
void expectDirections(const std::vector<Query>& queries, const std::vector<vec3>& want,
                      const std::string& statement) {
    Answers answers;
    if (!runStudent(queries, {}, answers)) return;
    int wrong = 0, shown = -1;
    for (size_t i = 0; i < queries.size(); ++i)
        if (!alongOrZero(answers.directions[i], want[i]) && wrong++ == 0) shown = int(i);
    if (!wrong) return;
    const Query& q = queries[size_t(shown)];
    const vec3 got = answers.directions[size_t(shown)];
    std::string yours = str(got);
    if (finite(got) && glm::length(got) > 0.0f) yours += " (unit: " + str(glm::normalize(got)) + ")";
    ADD_FAILURE() << "cubeFaceDirection is wrong for " << wrong << " of " << queries.size() << " points. "
                  << statement << "\nFor example " << describe(q) << ": expected "
                  << (want[size_t(shown)] == vec3(0.0f) ? "(0, 0, 0)" : "along " + str(want[size_t(shown)]))
                  << ", yours " << yours << "."
                  << likelyMistake(DirectionsSeen{queries, answers.directions});
}

}  // namespace

// ---------------------------------------------------------------- cubeFaceDirection

GRADED_TEST(Lab06, FaceCentresLookAlongAxes, 4) {
    std::vector<Query> queries;
    std::vector<vec3> want;
    for (int f = 0; f < kFaces; ++f) queries.push_back({f, 0.5f, 0.5f}), want.push_back(kFaceAxes[f]);
    for (int f : kNoFaces) queries.push_back({f, 0.5f, 0.5f}), want.push_back(vec3(0.0f));
    expectDirections(queries, want,
                     "A face's centre (s, t) = (0.5, 0.5) looks along the face's axis, in GL's order +X, -X, +Y, "
                     "-Y, +Z, -Z (face 0 is the right face, +X); a face outside 0..5 has no direction: (0, 0, 0).");
}

GRADED_TEST(Lab06, MajorAxisIsTheFace, 5) {
    std::vector<Query> queries;
    for (int f = 0; f < kFaces; ++f)
        for (float s : kInsideCoordinates)
            for (float t : kInsideCoordinates) queries.push_back({f, s, t});
    Answers answers;
    if (!runStudent(queries, {}, answers)) return;
    int wrong = 0, shown = -1;
    for (size_t i = 0; i < queries.size(); ++i) {
        const vec3 d = answers.directions[i];
        const int f = queries[i].face, axis = f / 2;
        const float major = glm::dot(d, kFaceAxes[f]);  // the face's component, signed
        bool right = finite(d) && major > 0.0f;
        for (int component = 0; component < 3; ++component)  // the other two are smaller
            if (component != axis) right = right && major > std::abs(d[component]);
        if (!right && wrong++ == 0) shown = int(i);
    }
    if (!wrong) return;
    const Query& q = queries[size_t(shown)];
    ADD_FAILURE() << "cubeFaceDirection is wrong for " << wrong << " of " << queries.size()
                  << " points inside the faces. A direction through a point of a face belongs to that face: its "
                     "largest component is the face's axis, with the face's sign (GL picks the face by it).\n"
                     "For example "
                  << describe(q) << " is on the " << kFaceNames[q.face] << " face, whose directions have "
                  << kFaceRules[q.face] << "; yours is " << str(answers.directions[size_t(shown)]) << "."
                  << likelyMistake(DirectionsSeen{queries, answers.directions});
}

GRADED_TEST(Lab06, FaceEdgesMeetTheirNeighbours, 5) {
    // An edge's midpoint looks at the cube's edge between the face and its neighbour there:
    // half way between their axes; a corner at the cube's corner, between three.
    const float edgeAt[kEdges][2] = {{0.0f, 0.5f}, {1.0f, 0.5f}, {0.5f, 0.0f}, {0.5f, 1.0f}};
    std::vector<Query> queries;
    std::vector<vec3> want;
    for (int f = 0; f < kFaces; ++f) {
        const int* n = kNeighbours[f];
        for (int e = 0; e < kEdges; ++e) {
            queries.push_back({f, edgeAt[e][0], edgeAt[e][1]});
            want.push_back(glm::normalize(kFaceAxes[f] + kFaceAxes[n[e]]));
        }
        for (int sEdge : {kS0, kS1})
            for (int tEdge : {kT0, kT1}) {
                queries.push_back({f, sEdge == kS0 ? 0.0f : 1.0f, tEdge == kT0 ? 0.0f : 1.0f});
                want.push_back(glm::normalize(kFaceAxes[f] + kFaceAxes[n[sEdge]] + kFaceAxes[n[tEdge]]));
            }
    }
    expectDirections(queries, want,
                     "GL's cube map joins its faces so: on +X the edge s = 0 meets +Z and s = 1 meets -Z; on "
                     "every side face t = 0 is the top edge, next to +Y, and t = 1 the bottom, next to -Y; on +Y "
                     "s = 0 meets -X and t = 0 meets -Z, on -Y s = 0 meets -X and t = 0 meets +Z (seen from "
                     "inside, the side faces are mirrored left-right: GL's convention). An edge's midpoint looks "
                     "half way between the two faces' axes, a corner between three.");
}

// ---------------------------------------------------------------- cubeFacesFromLatLong

GRADED_TEST(Lab06, FacesHaveTheirSize, 2) {
    const Panorama small = directionPanorama(16, 8, 3);
    const std::vector<Panorama> panoramas = {
        small,
        {"a 16 x 8 lat-long map made into 1 x 1 faces", small.latLong, 1},
        {"a 16 x 8 lat-long map made into 8 x 8 faces", small.latLong, 8},
        {"an empty lat-long map (0 x 0)", sandbox::Image(), 8},
        {"a 16 x 8 lat-long map with face size 0", small.latLong, 0},
        {"a 16 x 8 lat-long map with face size -3", small.latLong, -3},
    };
    Answers answers;
    if (!runStudent({}, panoramas, answers)) return;
    for (size_t p = 0; p < panoramas.size(); ++p) {
        const auto result = facesHaveTheirSize(panoramas[p], answers.faces[p], answers.broken[p]);
        if (!result) ADD_FAILURE() << result.message() << likelyMistake(FacesSeen{panoramas[p], answers.faces[p]});
    }
}

GRADED_TEST(Lab06, AlphaIsCarried, 2) {
    // Opaque sky, transparent ground: alpha is a channel like the others. The up face (+Y) is
    // all sky, the down face (-Y) all ground (their pixels are 35° or more from the horizon).
    constexpr int kWidth = 32, kHeight = 16, kFaceSize = 6;
    constexpr std::uint8_t kOpaque = 255, kTransparent = 0;
    constexpr glm::u8vec3 kColour{200, 120, 40};  // any: only alpha is looked at
    Panorama p{"a 32 x 16 lat-long map, opaque above the horizon and transparent below, made into 6 x 6 faces",
               sandbox::Image(kWidth, kHeight), kFaceSize};
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            p.latLong.set(x, y, glm::u8vec4(kColour, y >= kHeight / 2 ? kOpaque : kTransparent));
    checkFaces({p}, [&](const Panorama& panorama, const Faces& faces) {
        for (int f : {2, 3}) {
            const std::uint8_t want = f == 2 ? kOpaque : kTransparent;
            const sandbox::Image& face = faces[size_t(f)];
            for (int y = 0; y < kFaceSize; ++y)
                for (int x = 0; x < kFaceSize; ++x)
                    if (face.at(x, y).a != want) {
                        ADD_FAILURE() << "cubeFacesFromLatLong on " << panorama.name << ": pixel (" << x << ", " << y
                                      << ") of the " << kFaceNames[f] << " face has alpha " << int(face.at(x, y).a)
                                      << ", expected " << int(want) << " (the " << (f == 2 ? "sky" : "ground")
                                      << "'s): every channel, alpha too, is what sampleLatLong gives, rounded to 8 "
                                         "bits."
                                      << likelyMistake(FacesSeen{panorama, faces});
                        return;
                    }
        }
    });
}

GRADED_TEST(Lab06, FacePixelsLookTheirWay, 6) {
    // Each face pixel shows the direction it looks in. It must be a direction of its face, and
    // lean towards the neighbour on its side: a pixel in the left part of the Image towards the
    // face at s = 0, one in its upper rows (row 0 is the bottom) towards the face at t = 0.
    // Pixels nearer the centre lines than this share of the face lean too little to tell.
    constexpr float kLeanFrom = 0.1f;
    const std::vector<Panorama> panoramas = {directionPanorama(128, 64, 8), directionPanorama(128, 64, 13)};
    checkFaces(panoramas, [](const Panorama& panorama, const Faces& faces) {
        const int n = panorama.faceSize;
        int wrong = 0;
        std::string example;
        for (int f = 0; f < kFaces; ++f)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const vec3 d = decodeDirection(faces[size_t(f)].at(x, y));
                    const float major = glm::dot(d, kFaceAxes[f]);
                    std::string why;
                    for (int other = 0; other < 3 && why.empty(); ++other)
                        if (other != f / 2 && !(major > std::abs(d[other])))
                            why = "that is not a direction of its face (" + std::string(kFaceRules[f]) + ")";
                    // Where the pixel's centre is, from the face's centre, as a share of the face.
                    const float right = (x + 0.5f) / n - 0.5f, up = (y + 0.5f) / n - 0.5f;
                    const struct {
                        float share;
                        int towards;
                        const char* where;
                    } leans[] = {{-right, kS0, "in the left part of the face"},
                                 {right, kS1, "in the right part of the face"},
                                 {up, kT0, "in the upper rows of the face"},
                                 {-up, kT1, "in the lower rows of the face"}};
                    for (const auto& lean : leans) {
                        const int neighbour = kNeighbours[f][lean.towards];
                        if (why.empty() && lean.share >= kLeanFrom && !(glm::dot(d, kFaceAxes[neighbour]) > 0.0f))
                            why = std::string("it is ") + lean.where + ", so it must lean towards the " +
                                  kFaceNames[neighbour] + " face, which meets this one at its edge " +
                                  kEdgeNames[lean.towards];
                    }
                    if (!why.empty() && wrong++ == 0)
                        example = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") of the " +
                                  kFaceNames[f] + " face (row 0 is the bottom row) looks towards " + str(d) + ": " +
                                  why;
                }
        if (wrong)
            ADD_FAILURE() << "cubeFacesFromLatLong on " << panorama.name << ": " << wrong << " of "
                          << kFaces * n * n << " face pixels look the wrong way. For example " << example << "."
                          << likelyMistake(FacesSeen{panorama, faces});
    });
}

}  // namespace public_lab06_cube_from_latlong
