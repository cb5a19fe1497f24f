#pragma once
// Lab 08's C++ part, directionalLightCamera and spotLightCamera
// (labs/08_shadow_mapping/light_camera.h), as its public and hidden graded tests both run them:
// the student's file is built with our probe (probes/light_camera_probe.cpp) into a program of
// its own and run in a child process (grading/student_cpp.h), so a compile error, a crash or a
// hang costs points, not the grader. Each light's cases go to the program in one run, made once
// per grading process and shared by every test of that light. Here: the cases (the lab's own
// scene and lights, the light along the up vector's switch, random boxes and lights), running
// the student's functions, and what the tests look at: the scene's 8 corners taken to LIGHT
// VIEW and LIGHT CLIP space by the student's matrices. Nothing here builds a view or a
// projection: the hidden tests do that (lab08_light_camera.cpp).
// Positions and directions are in WORLD space (right-handed, +y up) unless they say LIGHT VIEW
// (the light's eye space, looking down -z), LIGHT CLIP (after the projection) or NDC (light
// clip / w: the clip volume is [-1, 1]^3).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "08_shadow_mapping/light_camera.h"  // LightCamera, kUpSwitch, kSpotNearShare: the contract's own
#include "08_shadow_mapping/scene.h"         // the lab's scene box and lights
#include "diagnosis.h"
#include "graded_random.h"
#include "harness.h"
#include "student_cpp.h"

namespace lab08_camera {

using glm::dmat4;
using glm::dvec3;
using glm::dvec4;
using glm::vec3;

inline const grading::StudentProgram kProgram{8, "08_shadow_mapping", "light_camera.cpp",
                                              "tests/graded/probes/light_camera_probe.cpp"};
inline const bool kBuiltBeforeTests = grading::buildBeforeTests(kProgram);

enum class Light { Directional, Spot };
inline const char* functionName(Light light) {
    return light == Light::Directional ? "directionalLightCamera" : "spotLightCamera";
}

// One call of the student's function.
struct Case {
    vec3 light;               // directional: towards the light (any length); spot: the light's position
    vec3 sceneMin, sceneMax;  // the scene's axis-aligned box
    std::string what;         // in messages: "the lab's scene and light"
    bool labsOwn = false;     // the lab's scene with its own light (scene.h)
};

// ---------------------------------------------------------------- the cases

constexpr std::uint32_t kSeed = 20200408;
constexpr int kRandomCases = 24;
// Random boxes: centres within this of the origin, half sizes between these (no flat box: a
// light seeing a flat box edge-on has no depth range to fit).
constexpr float kBoxCentreExtent = 4.0f;
constexpr float kMinHalfSize = 0.25f, kMaxHalfSize = 4.0f;
// towardsLight may have any length: random ones between these.
constexpr float kMinDirectionLength = 0.2f, kMaxDirectionLength = 5.0f;
// A spot light outside the box's bounding sphere, this many radii from its centre (every corner
// then in front of it, within 51° of its axis).
constexpr float kMinSpotDistance = 1.3f, kMaxSpotDistance = 4.0f;
// Directions this far on either side of the up vector's switch, |forward . z| = kUpSwitch: the
// switch must be |forward . z| > kUpSwitch with forward a unit vector.
constexpr float kSwitchMargin = 0.005f;
// towardsLight of the lab's direction, shorter and longer than a unit.
constexpr float kShortLength = 0.25f, kLongLength = 4.0f;
// A light placed along an axis from the lab's scene's centre (an exact point: its forward is
// exactly the axis), this far.
constexpr float kAxisDistance = 9.0f;

inline float lengthOfHalfDiagonal(const vec3& lo, const vec3& hi) { return 0.5f * glm::length(hi - lo); }

// A unit vector with z component `z`, the rest of it along kSideways.
inline const glm::vec2 kSideways{0.6f, 0.8f};  // unit
inline vec3 unitWithZ(float z) { return vec3(std::sqrt(1.0f - z * z) * kSideways, z); }

struct RandomBox {
    vec3 centre, half;
};
inline RandomBox randomBox(graded::Random& random) {
    const vec3 centre = random.point(kBoxCentreExtent);
    return {centre, {random.logUniform(kMinHalfSize, kMaxHalfSize), random.logUniform(kMinHalfSize, kMaxHalfSize),
                     random.logUniform(kMinHalfSize, kMaxHalfSize)}};
}

inline std::vector<Case> makeDirectionalCases() {
    const vec3 lo = shadow_mapping::kSceneMin, hi = shadow_mapping::kSceneMax;
    const vec3 lab = shadow_mapping::kLightDirection;
    std::vector<Case> cases = {
        {lab, lo, hi, "the lab's scene and light", true},
        {{0, 1, 0}, lo, hi, "the light straight above (looking down -y: up vector -z)"},
        {{0, 0, 1}, lo, hi, "the light exactly along +z (looking down -z: up vector +y)"},
        {{0, 0, -1}, lo, hi, "the light exactly along -z (looking down +z: up vector +y)"},
        {unitWithZ(kUpSwitch + kSwitchMargin), lo, hi, "the light just inside the up vector's switch around +z (up +y)"},
        {-unitWithZ(kUpSwitch + kSwitchMargin), lo, hi, "the light just inside the switch around -z (up +y)"},
        {unitWithZ(kUpSwitch - kSwitchMargin), lo, hi, "the light just outside the switch around +z (up -z)"},
        {{0.3f, -1.0f, 0.2f}, lo, hi, "the light below the floor"},
        {{1, 0, 0}, lo, hi, "the light level with the scene, along +x"},
        {kShortLength * glm::normalize(lab), lo, hi, "the lab's light, towardsLight shorter than a unit (any length)"},
        {kLongLength * glm::normalize(lab), lo, hi, "the lab's light, towardsLight longer than a unit (any length)"},
    };
    graded::Random random(kSeed, graded::Random::Floats::Bits, graded::Random::Units::Angles);
    for (int i = 0; i < kRandomCases; ++i) {
        const RandomBox box = randomBox(random);
        vec3 towards = random.unit() * random.logUniform(kMinDirectionLength, kMaxDirectionLength);
        const bool upwards = i % 2 == 0;  // as the lab's light always is
        if (upwards) towards.y = std::abs(towards.y);
        cases.push_back({towards, box.centre - box.half, box.centre + box.half,
                         upwards ? "a random box and light from above" : "a random box and light"});
    }
    return cases;
}

inline std::vector<Case> makeSpotCases() {
    const vec3 lo = shadow_mapping::kSceneMin, hi = shadow_mapping::kSceneMax;
    const vec3 mid = 0.5f * (lo + hi);  // exact: the lab's box has whole and half coordinates
    const float away = kMinSpotDistance * lengthOfHalfDiagonal(lo, hi);
    std::vector<Case> cases = {
        {shadow_mapping::kSpotPosition, lo, hi, "the lab's scene and spot light", true},
        {mid + vec3(0, kAxisDistance, 0), lo, hi, "the light straight above the centre (looking down -y: up -z)"},
        {mid + vec3(0, 0, kAxisDistance), lo, hi, "the light exactly along +z from the centre (looking down -z: up +y)"},
        {mid - vec3(0, 0, kAxisDistance), lo, hi, "the light exactly along -z from the centre (looking down +z: up +y)"},
        {mid + away * unitWithZ(kUpSwitch + kSwitchMargin), lo, hi, "the light just inside the up vector's switch (up +y)"},
        {mid - away * unitWithZ(kUpSwitch - kSwitchMargin), lo, hi, "the light just outside the switch (up -z)"},
        {mid + away * glm::normalize(vec3(0.3f, -1.0f, 0.4f)), lo, hi, "the light below the floor"},
    };
    graded::Random random(kSeed + 1, graded::Random::Floats::Bits, graded::Random::Units::Angles);
    for (int i = 0; i < kRandomCases; ++i) {
        const RandomBox box = randomBox(random);
        const float distance = random.uniform(kMinSpotDistance, kMaxSpotDistance) * glm::length(box.half);
        cases.push_back({box.centre + distance * random.unit(), box.centre - box.half, box.centre + box.half,
                         "a random box and light outside it"});
    }
    return cases;
}

inline const std::vector<Case>& casesOf(Light light) {
    static const std::vector<Case> directional = makeDirectionalCases(), spot = makeSpotCases();
    return light == Light::Directional ? directional : spot;
}

// ---------------------------------------------------------------- describing a case

// Every digit of a float, so that a student can call their function on the very case.
inline std::string exact(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(v));
    return text;
}
inline std::string exact(const vec3& v) { return "(" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + ")"; }
inline std::string shown(const dvec3& v) { return grading::str(vec3(v)); }

inline std::string describe(Light light, const Case& c) {
    return std::string(functionName(light)) + (light == Light::Directional ? "(towardsLight " : "(position ") +
           exact(c.light) + ", sceneMin " + exact(c.sceneMin) + ", sceneMax " + exact(c.sceneMax) + "), " + c.what;
}

// ---------------------------------------------------------------- the scene seen by a camera

using Corners = std::array<dvec3, 8>;
inline Corners cornersOf(const Case& c) {
    Corners corners;
    for (int k = 0; k < 8; ++k)
        corners[size_t(k)] = glm::mix(dvec3(c.sceneMin), dvec3(c.sceneMax), glm::bvec3(k & 1, k & 2, k & 4));
    return corners;
}
inline dvec3 middleOf(const Case& c) { return 0.5 * (dvec3(c.sceneMin) + dvec3(c.sceneMax)); }

inline bool finite(const glm::mat4& m) {
    for (int column = 0; column < 4; ++column)
        if (!grading::finite(m[column])) return false;
    return true;
}

// A WORLD point in LIGHT VIEW and LIGHT CLIP space, by the student's matrices (in double).
inline dvec3 toLightView(const LightCamera& camera, const dvec3& world) {
    return dvec3(dmat4(camera.view) * dvec4(world, 1.0));
}
inline dvec4 toLightClip(const LightCamera& camera, const dvec3& world) {
    return dmat4(camera.projection) * (dmat4(camera.view) * dvec4(world, 1.0));
}

// ---------------------------------------------------------------- running the student's functions

inline std::string probeInput(const std::vector<Case>& directional, const std::vector<Case>& spot) {
    std::ostringstream text;
    char line[256];
    const std::pair<const char*, const std::vector<Case>*> groups[] = {{"directional", &directional}, {"spot", &spot}};
    for (const auto& [label, cases] : groups) {
        text << label << " " << cases->size() << "\n";
        for (const Case& c : *cases) {
            const vec3 all[] = {c.light, c.sceneMin, c.sceneMax};
            for (const vec3& v : all) {
                std::snprintf(line, sizeof line, "%a %a %a ", double(v.x), double(v.y), double(v.z));
                text << line;
            }
            text << "\n";
        }
    }
    return text.str();
}

inline bool readMatrix(std::istream& in, glm::mat4& m) {
    std::string token;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) {
            if (!(in >> token)) return false;
            char* end = nullptr;
            m[column][row] = std::strtof(token.c_str(), &end);
            if (end == token.c_str() || *end != '\0') return false;
        }
    return true;
}

// Both sections of the probe's output, "directional K" and "spot K" each with its cameras; the
// one of `light` must have `want` of them, the other none.
inline bool parseCameras(const std::string& output, Light light, std::size_t want, std::vector<LightCamera>& got) {
    std::istringstream in(output);
    std::string word, rest;
    for (Light section : {Light::Directional, Light::Spot}) {
        std::size_t count = 0;
        const char* label = section == Light::Directional ? "directional" : "spot";
        if (!(in >> word >> count) || word != label || count != (section == light ? want : 0)) return false;
        if (section != light) continue;
        got.resize(count);
        for (LightCamera& camera : got)
            if (!readMatrix(in, camera.view) || !readMatrix(in, camera.projection)) return false;
    }
    return !(in >> rest);
}

// How runStudentProgram's failure begins for a program that timed out in an earlier test.
inline constexpr const char* kTimedOutEarlier = "timed out earlier";

// One run of the program on every case of `light`: true and the cameras, or false and why not
// (to follow "your <function> ").
inline bool runCases(Light light, std::vector<LightCamera>& cameras, std::string& failure) {
    const grading::StudentBuild& build = grading::compileStudentProgram(kProgram);
    if (!build.built) {
        failure = build.messages;
        return false;
    }
    const std::vector<Case>& cases = casesOf(light);
    const std::vector<Case> none;
    const bool directional = light == Light::Directional;
    const grading::StudentRun run =
        grading::runStudentProgram(build, directional ? probeInput(cases, none) : probeInput(none, cases));
    if (!run.failure.empty()) {
        // A program that hung before is not run again: it is the file, not this test's function.
        const bool earlier = run.failure.rfind(kTimedOutEarlier, 0) == 0;
        failure = "your " + (earlier ? kProgram.studentFile : std::string(functionName(light))) + " " + run.failure +
                  (earlier ? "" : " on " + std::to_string(cases.size()) + " scenes and lights");
        return false;
    }
    if (!parseCameras(run.output, light, cases.size(), cameras)) {
        failure = "the grader could not read what its probe wrote (a bug of the grader)";
        return false;
    }
    return true;
}

// The student's cameras for every case of `light`, from one run of the program made the first
// time a test asks and kept. The directional cases run first (a spot test runs them, quietly,
// when no directional test has), so that a spot light that hangs costs the directional tests
// nothing. A compile error, crash, hang or exception fails the running test: nullptr.
inline const std::vector<LightCamera>* camerasOf(Light light) {
    static std::vector<LightCamera> cameras[2];
    static bool ran[2] = {false, false}, triedDirectional = false;
    const int directional = int(Light::Directional), index = int(light);
    std::string failure;
    if (light == Light::Spot && !ran[directional] && !triedDirectional)
        ran[directional] = runCases(Light::Directional, cameras[directional], failure);
    triedDirectional = triedDirectional || light == Light::Spot;
    if (!ran[index] && !runCases(light, cameras[index], failure)) {
        ADD_FAILURE() << failure;
        return nullptr;
    }
    ran[index] = true;
    return &cameras[index];
}

// ---------------------------------------------------------------- judging

// What a public test saw, for its hidden diagnosis (grading/diagnosis.h).
struct CamerasSeen {
    Light light;
    const std::vector<Case>& cases;
    const std::vector<LightCamera>& got;
};

// "\nLikely mistake: ..." from the running public test's hidden diagnosis of what it saw; ""
// in a handout, for a hidden test, or when it sees none.
inline std::string likelyMistake(const CamerasSeen& seen) {
    const std::string likely = grading::diagnosis(seen);
    return likely.empty() ? "" : "\nLikely mistake: " + likely;
}

// What is wrong with the camera of one case ("" when nothing is).
using Rule = std::function<std::string(const Case&, const LightCamera&)>;

enum class Cases { All, LabsOwn };

// Runs the student's function of `light` on all its cases (once per process) and fails the
// test when a camera of `which` cases breaks `rule`: how many, `statement`, one case and why,
// and the likely mistake.
inline void expectEveryCase(Light light, const std::string& statement, const Rule& rule, Cases which = Cases::All) {
    const std::vector<LightCamera>* got = camerasOf(light);
    if (!got) return;
    const std::vector<Case>& cases = casesOf(light);
    int wrong = 0, judged = 0;
    std::string example;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (which == Cases::LabsOwn && !cases[i].labsOwn) continue;
        ++judged;
        const std::string why = rule(cases[i], (*got)[i]);
        if (!why.empty() && wrong++ == 0) example = describe(light, cases[i]) + ":\n" + why;
    }
    if (wrong)
        ADD_FAILURE() << functionName(light) << " breaks this for " << wrong << " of " << judged
                      << (judged == 1 ? " scene and light. " : " scenes and lights. ") << statement << "\nFor example "
                      << example << "." << likelyMistake(CamerasSeen{light, cases, *got});
}

}  // namespace lab08_camera
