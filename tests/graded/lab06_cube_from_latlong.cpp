// Lab 06 — 环境光贴图 Environment mapping, the C++ part's hidden graded tests: cubeFaceDirection
// and cubeFacesFromLatLong (labs/06_environment_mapping/cube_from_latlong.h), run as
// public/lab06_cube_from_latlong.h says, against GL's face rule (cube_oracle.h): every direction
// must be looked up by GL on its face at its (s, t); every face texel must be what
// sandbox::sampleLatLong gives through GL's direction of its centre, rounded; every pixel made
// from a lat-long map whose texels hold their direction must look where GL samples it. A wrong
// answer is matched against the typical orientation mistakes, which the message then names; so
// are the answers of the public tests (public/lab06_cube_from_latlong.cpp), as their diagnoses
// (grading/diagnosis.h). These tests are 16 of the C++ part's 40 points.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cube_oracle.h"
#include "diagnosis.h"
#include "harness.h"
#include "public/lab06_cube_from_latlong.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab06_cube_from_latlong {

namespace {

using namespace grading;
using namespace lab06_cube;
using cube_oracle::glCubeDirection;
using cube_oracle::glCubeLookup;

constexpr std::uint32_t kSeed = 20200318;
// The student's float directions give back their (s, t) through GL's rule to ~1e-7.
constexpr double kCoordinateTolerance = 1e-5;
// Unit directions of a mistake and of the student's agree this well when they are the same.
constexpr double kDirectionTolerance = 1e-4;
// Texels may differ from the oracle's by one level where float rounding meets .5, in at most
// this share of the channels (the reference: none); truncating instead of rounding: about half.
constexpr int kMaxLevelGap = 1;
constexpr double kMaxOffByOneShare = 0.01;
// A suspect must explain this share of the wrong results.
constexpr double kExplainedShare = 0.9;
constexpr double kMaxChannelLevel = 255.0;

// ---------------------------------------------------------------- the mistakes

struct FaceCoordinates {
    int face = 0;
    double s = 0.5, t = 0.5;
};
using Remap = std::function<FaceCoordinates(FaceCoordinates)>;

FaceCoordinates same(FaceCoordinates c) { return c; }
Remap swapped(int first) {
    return [first](FaceCoordinates c) {
        const bool isFace = c.face >= 0 && c.face < kFaces;
        if (isFace && (first < 0 || c.face / 2 == first / 2)) c.face ^= 1;
        return c;
    };
}

// A typical wrong cubeFaceDirection: it gives GL's direction of other face coordinates.
struct DirectionMistake {
    const char* message;
    Remap remap;
};
const std::vector<DirectionMistake>& directionMistakes() {
    static const std::vector<DirectionMistake> mistakes = {
        {"your cube faces are mirrored left to right (s → 1 − s). In GL's table sc = 2s − 1 runs along the face's s "
         "direction: on the right face (+X) towards −z, on the front face (−Z) towards −x. Seen from inside the "
         "立方体贴图 cube map a side face does look mirrored: that is GL's convention, do not undo it.",
         [](FaceCoordinates c) { return FaceCoordinates{c.face, 1.0 - c.s, c.t}; }},
        {"your cube faces are upside down (t → 1 − t). On the four side faces tc = 2t − 1 runs along −y, so t = 0 "
         "is the top edge, next to +Y; on +Y it runs along +z, on −Y along −z.",
         [](FaceCoordinates c) { return FaceCoordinates{c.face, c.s, 1.0 - c.t}; }},
        {"your cube faces are turned by 180° (s → 1 − s and t → 1 − t): both sc and tc have the wrong sign. GL's "
         "table: +X is (+1, −tc, −sc), +Z is (+sc, −tc, +1), ...",
         [](FaceCoordinates c) { return FaceCoordinates{c.face, 1.0 - c.s, 1.0 - c.t}; }},
        {"your s and t are exchanged (every face transposed): sc = 2s − 1 goes with the face's s direction (the "
         "Image's columns), tc = 2t − 1 with its t direction (the Image's rows).",
         [](FaceCoordinates c) { return FaceCoordinates{c.face, c.t, c.s}; }},
        {"your top and bottom faces (+Y, −Y) are upside down: on +Y tc = 2t − 1 runs along +z, on −Y along −z (the "
         "side faces are right).",
         [](FaceCoordinates c) { return c.face == 2 || c.face == 3 ? FaceCoordinates{c.face, c.s, 1.0 - c.t} : c; }},
        {"your faces are swapped in pairs (+X with −X, +Y with −Y, +Z with −Z): a face's sign is the sign of the "
         "direction's largest component (the right face, +X, has x > |y| and x > |z|).",
         swapped(-1)},
        {"your right and left faces (+X, −X) are swapped: the right face, face 0, has x > |y| and x > |z|.",
         swapped(0)},
        {"your up and down faces (+Y, −Y) are swapped: the up face, face 2, has y > |x| and y > |z|.", swapped(2)},
        {"your behind and ahead faces (+Z, −Z) are swapped: face 4, +Z, has z > |x| and z > |y| (the camera looks "
         "down −z: −Z, face 5, is ahead).",
         swapped(4)},
        {"your directions use s and t (0..1) where GL's table has sc = 2s − 1 and tc = 2t − 1 (−1..1): each face "
         "shows only a quarter of what it should.",
         [](FaceCoordinates c) { return FaceCoordinates{c.face, (c.s + 1.0) / 2.0, (c.t + 1.0) / 2.0}; }},
        {"your cubeFaceDirection ignores s and t: every direction is the face's axis (the starter's), so each face "
         "is one colour. Use the face's row of the table: its axis plus sc and tc along the other two.",
         [](FaceCoordinates c) { return FaceCoordinates{c.face, 0.5, 0.5}; }},
    };
    return mistakes;
}

// The face coordinates of face pixel (x, y) of an n x n face.
using PixelRule = std::function<FaceCoordinates(int face, int x, int y, int n)>;
FaceCoordinates pixelCentre(int face, int x, int y, int n) {
    return {face, (x + 0.5) / n, 1.0 - (y + 0.5) / n};
}
enum class Rounding { Round, Truncate };

// A typical wrong cubeFacesFromLatLong, or one made with a wrong cubeFaceDirection.
struct FaceMistake {
    std::string message;
    Remap remap = same;
    PixelRule pixel = pixelCentre;
    Rounding rounding = Rounding::Round;
};
const std::vector<FaceMistake>& faceMistakes() {
    static const std::vector<FaceMistake> mistakes = [] {
        std::vector<FaceMistake> m = {
            {"your faces are upside down: t is not flipped. A face Image's row 0 is its bottom row and its top row "
             "is t = 0 (GL's layout), so pixel (x, y) has t = 1 − (y + 0.5)/N; yours has t = (y + 0.5)/N (or your "
             "cubeFaceDirection has t reversed).",
             same, [](int face, int x, int y, int n) { return FaceCoordinates{face, (x + 0.5) / n, (y + 0.5) / n}; }},
            {"your face pixels are sampled at their corners, not their centres (no half-texel offset): pixel (x, y) "
             "has s = (x + 0.5)/N, t = 1 − (y + 0.5)/N; yours s = x/N, t = 1 − y/N, half a texel off.",
             same, [](int face, int x, int y, int n) { return FaceCoordinates{face, double(x) / n, 1.0 - double(y) / n}; }},
            {"your colours are truncated to 8 bits, not rounded: about half of the channels come out one level too "
             "dark. Round: round(255 c).",
             same, pixelCentre, Rounding::Truncate},
        };
        for (const DirectionMistake& d : directionMistakes()) m.push_back({d.message, d.remap});
        return m;
    }();
    return mistakes;
}

// ---------------------------------------------------------------- the oracle's faces

glm::u8vec4 quantised(const glm::vec4& colour, Rounding rounding) {
    const glm::dvec4 level = glm::clamp(glm::dvec4(colour), 0.0, 1.0) * kMaxChannelLevel;
    return glm::u8vec4(rounding == Rounding::Round ? glm::round(level) : glm::floor(level));
}

// What GL's rule and sandbox::sampleLatLong make of `panorama` (the right faces with `mistake`
// defaulted).
Faces oracleFaces(const Panorama& panorama, const FaceMistake& mistake = {}) {
    Faces faces;
    const int n = panorama.faceSize;
    if (panorama.latLong.empty() || n < 1) return faces;
    for (int f = 0; f < kFaces; ++f) {
        faces[size_t(f)] = sandbox::Image(n, n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const FaceCoordinates c = mistake.remap(mistake.pixel(f, x, y, n));
                const vec3 d(glCubeDirection(c.face, c.s, c.t));
                faces[size_t(f)].set(x, y, quantised(sandbox::sampleLatLong(panorama.latLong, d), mistake.rounding));
            }
    }
    return faces;
}

struct PixelAt {
    int face = -1, x = 0, y = 0;
};
struct FaceComparison {
    bool sameSize = true;
    std::size_t channels = 0, offByOne = 0, farOff = 0;
    PixelAt firstFar, firstOff;  // the first pixel farther off than kMaxLevelGap; off at all
    bool agrees() const { return sameSize && farOff == 0 && double(offByOne) <= kMaxOffByOneShare * double(channels); }
    PixelAt example() const { return farOff ? firstFar : firstOff; }
};
bool consistent(const sandbox::Image& image) {
    return image.pixels.size() == std::size_t(image.width) * std::size_t(image.height) * 4;
}
FaceComparison compareFaces(const Faces& want, const Faces& got) {
    FaceComparison c;
    for (int f = 0; f < kFaces; ++f) {
        const sandbox::Image &w = want[size_t(f)], &g = got[size_t(f)];
        if (!consistent(g) || g.width != w.width || g.height != w.height) {
            c.sameSize = false;
            return c;
        }
        for (int y = 0; y < w.height; ++y)
            for (int x = 0; x < w.width; ++x) {
                int gap = 0;
                for (int k = 0; k < 4; ++k) {
                    const int d = std::abs(int(w.at(x, y)[k]) - int(g.at(x, y)[k]));
                    gap = std::max(gap, d);
                    ++c.channels;
                    c.offByOne += d == kMaxLevelGap;
                    c.farOff += d > kMaxLevelGap;
                }
                if (gap > kMaxLevelGap && c.firstFar.face < 0) c.firstFar = {f, x, y};
                if (gap > 0 && c.firstOff.face < 0) c.firstOff = {f, x, y};
            }
    }
    return c;
}

// The typical mistake whose faces these are, "" when none is (or they are right).
std::string namedFaceMistake(const Panorama& panorama, const Faces& got) {
    if (compareFaces(oracleFaces(panorama), got).agrees()) return "";
    for (const FaceMistake& mistake : faceMistakes())
        if (compareFaces(oracleFaces(panorama, mistake), got).agrees()) return mistake.message;
    return "";
}

// ---------------------------------------------------------------- directions

FaceCoordinates coordinatesOf(const Query& q) { return {q.face, double(q.s), double(q.t)}; }

// `got` looks where GL's direction of face coordinates `c` looks ((0, 0, 0) for no face).
bool follows(const vec3& got, const FaceCoordinates& c) {
    const glm::dvec3 want = glCubeDirection(c.face, c.s, c.t);
    if (want == glm::dvec3(0.0)) return got == vec3(0.0f);
    const glm::dvec3 g(got);
    if (!finite(got) || glm::length(g) == 0.0) return false;
    return glm::length(glm::normalize(g) - glm::normalize(want)) <= kDirectionTolerance;
}

// Of the direction mistakes that explain kExplainedShare of the wrong directions, the one that
// explains the most; "" when none does.
std::string namedDirectionMistake(const std::vector<Query>& queries, const std::vector<vec3>& got) {
    std::vector<bool> wrong(queries.size());
    std::size_t wrongCount = 0;
    for (std::size_t i = 0; i < queries.size(); ++i) wrongCount += wrong[i] = !follows(got[i], coordinatesOf(queries[i]));
    std::string best;
    std::size_t bestCount = 0;
    for (const DirectionMistake& m : directionMistakes()) {
        std::size_t all = 0, ofWrong = 0;
        for (std::size_t i = 0; i < queries.size(); ++i)
            if (follows(got[i], m.remap(coordinatesOf(queries[i])))) ++all, ofWrong += wrong[i];
        if (wrongCount > 0 && double(ofWrong) >= kExplainedShare * double(wrongCount) && all > bestCount)
            best = m.message, bestCount = all;
    }
    return best;
}

std::string likely(const std::string& mistake, const std::string& otherwise) {
    return mistake.empty() ? otherwise : "Likely mistake: " + mistake;
}

// ---------------------------------------------------------------- panoramas

// Random texels: any direction or pixel off by a fraction of a texel samples other colours.
Panorama noisePanorama(int width, int height, int faceSize) {
    std::mt19937 rng(kSeed + std::uint32_t(faceSize));
    Panorama p{"a " + std::to_string(width) + " x " + std::to_string(height) + " lat-long map of random colours (seed " +
                   std::to_string(kSeed + std::uint32_t(faceSize)) + "), made into " + std::to_string(faceSize) + " x " +
                   std::to_string(faceSize) + " faces",
               sandbox::Image(width, height), faceSize};
    for (std::size_t i = 0; i < p.latLong.pixels.size(); ++i) p.latLong.pixels[i] = std::uint8_t(rng() >> 24);
    return p;
}

const char* const kFacesHint =
    "Check: for each face and each pixel (x, y), s = (x + 0.5)/N, t = 1 − (y + 0.5)/N; the colour is "
    "sandbox::sampleLatLong(latLong, cubeFaceDirection(face, s, t)), each channel rounded, round(255 c).";

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab06, FaceCentresLookAlongAxes, DirectionsSeen, seen) {
    return namedDirectionMistake(seen.queries, seen.got);
}
GRADED_DIAGNOSIS(Lab06, MajorAxisIsTheFace, DirectionsSeen, seen) {
    return namedDirectionMistake(seen.queries, seen.got);
}
GRADED_DIAGNOSIS(Lab06, FaceEdgesMeetTheirNeighbours, DirectionsSeen, seen) {
    return namedDirectionMistake(seen.queries, seen.got);
}
GRADED_DIAGNOSIS(Lab06, FacesHaveTheirSize, FacesSeen, seen) { return namedFaceMistake(seen.panorama, seen.faces); }
GRADED_DIAGNOSIS(Lab06, AlphaIsCarried, FacesSeen, seen) { return namedFaceMistake(seen.panorama, seen.faces); }
GRADED_DIAGNOSIS(Lab06, FacePixelsLookTheirWay, FacesSeen, seen) { return namedFaceMistake(seen.panorama, seen.faces); }

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab06, DirectionsMatchGL, 6) {
    // Inside every face (GL's choice on an edge is a tie), at irregular points.
    const double coordinates[] = {0.01, 0.13, 0.25, 0.4, 0.5, 0.58, 0.75, 0.9, 0.99};
    std::vector<Query> queries;
    for (int f = 0; f < kFaces; ++f)
        for (double s : coordinates)
            for (double t : coordinates) queries.push_back({f, float(s), float(t)});
    Answers answers;
    if (!runStudent(queries, {}, answers)) return;
    int wrong = 0, shown = -1;
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const vec3 d = answers.directions[i];
        const cube_oracle::CubeLookup hit = glCubeLookup(d);
        const bool right = finite(d) && d != vec3(0.0f) && hit.face == queries[i].face &&
                           std::abs(hit.s - queries[i].s) <= kCoordinateTolerance &&
                           std::abs(hit.t - queries[i].t) <= kCoordinateTolerance;
        if (!right && wrong++ == 0) shown = int(i);
    }
    if (!wrong) return;
    const Query& q = queries[size_t(shown)];
    const vec3 d = answers.directions[size_t(shown)];
    std::string seen = "yours is " + str(d);
    if (finite(d) && d != vec3(0.0f)) {
        const cube_oracle::CubeLookup hit = glCubeLookup(d);
        seen += ", which GL's 立方体贴图 cube map looks up on the " + std::string(kFaceNames[hit.face]) + " face at (s, t) = (" +
                str(float(hit.s)) + ", " + str(float(hit.t)) + ")";
    }
    ADD_FAILURE() << "cubeFaceDirection is wrong for " << wrong << " of " << queries.size()
                  << " points: GL must look its direction up on the same face at the same (s, t).\nFor example "
                  << describe(q) << ": " << seen << ".\n"
                  << likely(namedDirectionMistake(queries, answers.directions),
                            "Check the face's row of the table in cube_from_latlong.h, with sc = 2s − 1, tc = 2t − 1.");
}

GRADED_TEST(Lab06, FacesMatchGL, 6) {
    // Even face sizes: no pixel looks straight up or down, at a pole, where a lat-long map has
    // no one colour (its sample there hangs on the sign of a zero).
    const std::vector<Panorama> panoramas = {noisePanorama(64, 32, 8), noisePanorama(64, 32, 16),
                                             noisePanorama(48, 24, 6)};
    checkFaces(panoramas, [](const Panorama& panorama, const Faces& got) {
        const Faces want = oracleFaces(panorama);
        const FaceComparison c = compareFaces(want, got);
        if (c.agrees()) return;
        const PixelAt at = c.example();
        const glm::u8vec4 w = want[size_t(at.face)].at(at.x, at.y), g = got[size_t(at.face)].at(at.x, at.y);
        ADD_FAILURE() << "cubeFacesFromLatLong on " << panorama.name << ": " << c.farOff << " of " << c.channels
                      << " channels differ from what GL's rule and sampleLatLong give by more than one level, "
                      << c.offByOne << " by one (float rounding allows " << int(kMaxOffByOneShare * 100)
                      << "% of them).\nFor example pixel (" << at.x << ", " << at.y << ") of the " << kFaceNames[at.face]
                      << " face: expected " << str(glm::vec4(w)) << ", yours " << str(glm::vec4(g)) << ".\n"
                      << likely(namedFaceMistake(panorama, got), kFacesHint);
    });
}

GRADED_TEST(Lab06, FacePixelsWhereGLSamples, 4) {
    // The decoded direction is 8-bit: within this of where the pixel looks, in texels of the face
    // (the reference: 0.12 at most, on 16-texel faces); half a texel off is a mistake.
    constexpr double kTexelTolerance = 0.25;
    const std::vector<Panorama> panoramas = {directionPanorama(256, 128, 16), directionPanorama(256, 128, 9)};
    checkFaces(panoramas, [](const Panorama& panorama, const Faces& got) {
        const int n = panorama.faceSize;
        int wrong = 0, otherFace = 0;
        double worst = 0.0;  // texels, on the right face
        std::string example;
        for (int f = 0; f < kFaces; ++f)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const FaceCoordinates want = pixelCentre(f, x, y, n);
                    const cube_oracle::CubeLookup hit = glCubeLookup(decodeDirection(got[size_t(f)].at(x, y)));
                    const double off = std::max(std::abs(hit.s - want.s), std::abs(hit.t - want.t)) * n;
                    if (hit.face == f) worst = std::max(worst, off);
                    else ++otherFace;
                    if ((hit.face == f && off <= kTexelTolerance) || wrong++ > 0) continue;
                    example = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") of the " + kFaceNames[f] +
                              " face: GL samples it at (s, t) = (" + str(float(want.s)) + ", " + str(float(want.t)) +
                              ") of that face; yours looks at (" + str(float(hit.s)) + ", " + str(float(hit.t)) +
                              ") of the " + kFaceNames[hit.face] + " face" +
                              (hit.face == f ? " (" + str(float(off)) + " texels off)" : "");
                }
        if (wrong)
            ADD_FAILURE() << "cubeFacesFromLatLong on " << panorama.name << ": " << wrong << " of " << kFaces * n * n
                          << " pixels do not look where GL's cube map samples them (" << otherFace
                          << " at another face; on their own face up to " << str(float(worst)) << " texels off, "
                          << str(float(kTexelTolerance)) << " allowed).\nFor example " << example << ".\n"
                          << likely(namedFaceMistake(panorama, got), kFacesHint);
    });
}

}  // namespace hidden_lab06_cube_from_latlong
