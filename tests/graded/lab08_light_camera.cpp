// Lab 08 — 阴影贴图 Shadow mapping, the C++ part's hidden graded tests: directionalLightCamera
// and spotLightCamera (labs/08_shadow_mapping/light_camera.h), run as
// public/lab08_light_camera.h says, against the contract recomputed here in double precision
// from its words (not from the reference's code): the view from the light's eye looking at the
// box's centre, right-handed, its up vector world -z or +y by the switch; the projection the
// orthographic box or the square frustum fitted to the 8 corners as they are in the student's
// own view (so that a wrong view costs the view's points only). A wrong answer is matched
// against the typical mistakes, which the message then names; so are the answers of the public
// tests (public/lab08_light_camera.cpp), as their diagnoses (grading/diagnosis.h). These tests
// are 12 of lab 08's 100 points.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "diagnosis.h"
#include "harness.h"
#include "public/lab08_light_camera.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab08_light_camera {

namespace {

using namespace lab08_camera;
using glm::dvec2;
using grading::str;

// A matrix entry agrees with the contract's within this share of its column's length (plus 1):
// float arithmetic (glm's, in the student's file) stays within 1e-6 of it on these cases.
constexpr double kMatrixTolerance = 1e-4;
// A suspect must explain this share of the wrong answers (degenerate cases may differ).
constexpr double kExplainedShare = 0.9;
const dvec3 kWorldUp(0, 1, 0), kWorldZ(0, 0, 1);
const dvec3 kContractUp = -kWorldZ;  // the floor's edges along z run up the map

// ---------------------------------------------------------------- the contract, and its typical mistakes

enum class Up { Contract, AlwaysMinusZ, AlwaysPlusY, NoAbsoluteValue, Unnormalised };
enum class Eye { Contract, AtCentre, UnitDistance, NotNormalised, TargetSwapped };
enum class Box { Fitted, BoundingSphere, XOnly, ZNotMinusZ, NearFarExchanged };
enum class Fov { Contract, XOnly, Degrees, RadiansOfRadians, HalfAngle, BoundingSphere };
enum class SpotDepth { Contract, NoShare, ZNotMinusZ };

// How a camera is made: the contract's way, or with one mistake.
struct Recipe {
    Up up = Up::Contract;
    Eye eye = Eye::Contract;
    bool rowVectors = false;  // the corners taken to light view by glm::vec4(corner, 1) * view
    bool exchanged = false;   // {projection, view} returned
    Box box = Box::Fitted;
    Fov fov = Fov::Contract;
    SpotDepth depth = SpotDepth::Contract;
};

struct Camera {
    dmat4 view, projection;
};

double halfDiagonal(const Case& c) { return 0.5 * glm::length(dvec3(c.sceneMax) - dvec3(c.sceneMin)); }

// The up vector for a light looking along `forward` (as the student has it: unnormalised for
// Up::Unnormalised).
dvec3 upFor(const dvec3& forward, Up up) {
    const double along = glm::dot(glm::normalize(forward), kWorldZ);
    switch (up) {
        case Up::Contract: return std::abs(along) > kUpSwitch ? kWorldUp : kContractUp;
        case Up::AlwaysMinusZ: return kContractUp;
        case Up::AlwaysPlusY: return kWorldUp;
        case Up::NoAbsoluteValue: return along > kUpSwitch ? kWorldUp : kContractUp;
        case Up::Unnormalised: return std::abs(glm::dot(forward, kWorldZ)) > kUpSwitch ? kWorldUp : kContractUp;
    }
    return kContractUp;
}

// The view of an eye at `eye` looking at `target`: light view's -z points at the target, its +x
// is perpendicular to `up` and to that, its +y completes a right-handed frame. NaN where `up` is
// parallel to the look (no such frame).
dmat4 viewFrom(const dvec3& eye, const dvec3& target, const dvec3& up) {
    const dvec3 back = glm::normalize(eye - target);
    const dvec3 right = glm::normalize(glm::cross(up, back));
    const dvec3 upward = glm::cross(back, right);
    dmat4 view(1.0);
    for (int i = 0; i < 3; ++i) view[i][0] = right[i], view[i][1] = upward[i], view[i][2] = back[i];
    view[3] = dvec4(-glm::dot(right, eye), -glm::dot(upward, eye), -glm::dot(back, eye), 1.0);
    return view;
}

dmat4 directionalView(const Case& c, const Recipe& r) {
    const dvec3 centre = middleOf(c), towards(c.light), unit = glm::normalize(towards);
    const double radius = halfDiagonal(c);
    const dvec3 up = upFor(-(r.up == Up::Unnormalised ? towards : unit), r.up);
    switch (r.eye) {
        case Eye::Contract: return viewFrom(centre + radius * unit, centre, up);
        case Eye::AtCentre: return viewFrom(centre, centre - unit, up);
        case Eye::UnitDistance: return viewFrom(centre + unit, centre, up);
        case Eye::NotNormalised: return viewFrom(centre + radius * towards, centre, up);
        case Eye::TargetSwapped: return viewFrom(centre, centre + radius * unit, up);
    }
    return dmat4(0.0);
}

dmat4 spotView(const Case& c, const Recipe& r) {
    const dvec3 centre = middleOf(c), position(c.light);
    const dvec3 up = upFor(centre - position, r.up);
    return r.eye == Eye::TargetSwapped ? viewFrom(centre, position, up) : viewFrom(position, centre, up);
}

// The scene's corners in the light view of `view` (as the student takes them there).
std::vector<dvec3> cornersInView(const Case& c, const dmat4& view, const Recipe& r) {
    const dmat4 toView = r.rowVectors ? glm::transpose(view) : view;
    std::vector<dvec3> inView;
    for (const dvec3& corner : cornersOf(c)) inView.push_back(dvec3(toView * dvec4(corner, 1.0)));
    return inView;
}

// The affine map of [lo, hi] onto [-1, 1]: scale and offset.
dvec2 ontoClip(double lo, double hi) { return {2.0 / (hi - lo), -(hi + lo) / (hi - lo)}; }

// The orthographic projection of light-view x in [left, right], y in [bottom, top] and
// distance -z in [near, far] onto [-1, 1]^3.
dmat4 orthographic(double left, double right, double bottom, double top, double near, double far) {
    const dvec2 x = ontoClip(left, right), y = ontoClip(bottom, top), depth = ontoClip(near, far);
    dmat4 m(0.0);
    m[0][0] = x[0], m[1][1] = y[0], m[2][2] = -depth[0];  // depth grows with -z
    m[3] = dvec4(x[1], y[1], depth[1], 1.0);
    return m;
}

// The square frustum whose sides have |x / z| = |y / z| = slope, its depths near..far (light-view
// distances -z) onto [-1, 1], and w = -z.
dmat4 squareFrustum(double slope, double near, double far) {
    dmat4 m(0.0);
    m[0][0] = m[1][1] = 1.0 / slope;
    // depth = (a z + b) / -z with depth -1 at z = -near and +1 at z = -far.
    m[2][2] = -(far + near) / (far - near);
    m[3][2] = -2.0 * far * near / (far - near);
    m[2][3] = -1.0;
    return m;
}

dmat4 directionalProjection(const Case& c, const dmat4& view, const Recipe& r) {
    dvec3 lo(INFINITY), hi(-INFINITY);
    for (const dvec3& p : cornersInView(c, view, r)) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const double radius = halfDiagonal(c);
    switch (r.box) {
        case Box::Fitted: return orthographic(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
        case Box::BoundingSphere: return orthographic(-radius, radius, -radius, radius, 0.0, 2.0 * radius);
        case Box::XOnly: return orthographic(lo.x, hi.x, lo.x, hi.x, -hi.z, -lo.z);
        case Box::ZNotMinusZ: return orthographic(lo.x, hi.x, lo.y, hi.y, lo.z, hi.z);
        case Box::NearFarExchanged: return orthographic(lo.x, hi.x, lo.y, hi.y, -lo.z, -hi.z);
    }
    return dmat4(0.0);
}

dmat4 spotProjection(const Case& c, const dmat4& view, const Recipe& r) {
    double slopeX = 0.0, slopeY = 0.0, nearest = INFINITY, farthest = -INFINITY, lowestZ = INFINITY, highestZ = -INFINITY;
    for (const dvec3& p : cornersInView(c, view, r)) {
        slopeX = std::max(slopeX, std::abs(p.x / p.z)), slopeY = std::max(slopeY, std::abs(p.y / p.z));
        nearest = std::min(nearest, -p.z), farthest = std::max(farthest, -p.z);
        lowestZ = std::min(lowestZ, p.z), highestZ = std::max(highestZ, p.z);
    }
    const double slope = std::max(slopeX, slopeY), fov = 2.0 * std::atan(slope);
    double tangent = slope;  // of half the field of view glm::perspective is given
    switch (r.fov) {
        case Fov::Contract: break;
        case Fov::XOnly: tangent = slopeX; break;
        case Fov::Degrees: tangent = std::tan(glm::degrees(fov) / 2.0); break;
        case Fov::RadiansOfRadians: tangent = std::tan(glm::radians(fov) / 2.0); break;
        case Fov::HalfAngle: tangent = std::tan(fov / 4.0); break;
        case Fov::BoundingSphere: {
            const double sine = halfDiagonal(c) / glm::length(middleOf(c) - dvec3(c.light));
            tangent = sine / std::sqrt(1.0 - sine * sine);
            break;
        }
    }
    switch (r.depth) {
        case SpotDepth::Contract: return squareFrustum(tangent, kSpotNearShare * nearest, farthest);
        case SpotDepth::NoShare: return squareFrustum(tangent, nearest, farthest);
        case SpotDepth::ZNotMinusZ: return squareFrustum(tangent, kSpotNearShare * lowestZ, highestZ);
    }
    return dmat4(0.0);
}

dmat4 viewOf(Light light, const Case& c, const Recipe& r = {}) {
    return light == Light::Directional ? directionalView(c, r) : spotView(c, r);
}
dmat4 projectionOf(Light light, const Case& c, const dmat4& view, const Recipe& r = {}) {
    return light == Light::Directional ? directionalProjection(c, view, r) : spotProjection(c, view, r);
}
Camera cameraOf(Light light, const Case& c, const Recipe& r = {}) {
    const dmat4 view = viewOf(light, c, r), projection = projectionOf(light, c, view, r);
    return r.exchanged ? Camera{projection, view} : Camera{view, projection};
}

// ---------------------------------------------------------------- comparing

bool finite(const dmat4& m) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            if (!std::isfinite(m[column][row])) return false;
    return true;
}

// `got` is `want` within kMatrixTolerance, and NaN or Inf exactly where `want` is.
bool same(const dmat4& want, const glm::mat4& got) {
    for (int column = 0; column < 4; ++column) {
        double length = 0.0;
        for (int row = 0; row < 4; ++row)
            if (std::isfinite(want[column][row])) length += want[column][row] * want[column][row];
        const double tolerance = kMatrixTolerance * (1.0 + std::sqrt(length));
        for (int row = 0; row < 4; ++row) {
            const double w = want[column][row], g = got[column][row];
            if (std::isfinite(w) != std::isfinite(g) || (std::isfinite(w) && std::abs(w - g) > tolerance)) return false;
        }
    }
    return true;
}

// The camera follows `want`: both matrices the same, but for the projection of a view that is
// NaN (what a fit to NaN corners gives depends on the order of comparisons).
bool follows(const Camera& want, const LightCamera& got) {
    return same(want.view, got.view) && (!finite(want.view) || same(want.projection, got.projection));
}

std::string rows(const glm::mat4& m) {
    std::string text;
    for (int row = 0; row < 4; ++row)
        text += (row ? ", " : "") + str(glm::vec4(m[0][row], m[1][row], m[2][row], m[3][row]) + 0.0f);  // no -0
    return text;
}

// ---------------------------------------------------------------- naming the mistake

struct Suspect {
    const char* mistake;
    Recipe recipe;
    bool directional = true, spot = true;  // whose mistake it can be
};

const std::vector<Suspect>& suspects() {
    static const std::vector<Suspect> all = [] {
        std::vector<Suspect> s;
        const auto add = [&s](const char* mistake, auto change, bool directional = true, bool spot = true) {
            Recipe r;
            change(r);
            s.push_back({mistake, r, directional, spot});
        };
        add("your view and projection are exchanged: LightCamera is {view, projection}, first the WORLD -> LIGHT VIEW "
            "matrix (glm::lookAt), then the LIGHT VIEW -> LIGHT CLIP one (glm::ortho or glm::perspective).",
            [](Recipe& r) { r.exchanged = true; });
        add("your up vector is always world -z: where the light looks along z it is parallel to the direction the "
            "light looks, glm::lookAt's cross product of the two is zero and the view NaN. The contract switches it to "
            "+y where |forward . z| > kUpSwitch.",
            [](Recipe& r) { r.up = Up::AlwaysMinusZ; });
        add("your up vector is world +y: the contract's is world -z, and +y only where the light looks nearly along z "
            "(|forward . z| > kUpSwitch). With +y the map is turned about the light's axis (the floor's edges no "
            "longer run up it), and looking straight down +y is parallel to the look: NaN.",
            [](Recipe& r) { r.up = Up::AlwaysPlusY; });
        add("your up switch compares forward . z with kUpSwitch without its absolute value: looking down -z "
            "(forward . z = -1) the up vector stays -z, parallel to the look, and the view is NaN. Switch where "
            "|forward . z| > kUpSwitch.",
            [](Recipe& r) { r.up = Up::NoAbsoluteValue; });
        add("your up switch takes forward . z of a forward that is not a unit vector (towardsLight as given, or "
            "centre - position): its size is then compared with kUpSwitch, not its direction. Normalise forward "
            "first.",
            [](Recipe& r) { r.up = Up::Unnormalised; });
        add("glm::lookAt's eye and target are exchanged: lookAt(eye, target, up) puts the light at eye looking at "
            "target; yours stands at the scene's centre looking away from it, and the depth map stores the depths "
            "reversed.",
            [](Recipe& r) { r.eye = Eye::TargetSwapped; });
        add("your corners are taken to light view with glm::vec4(corner, 1) * view, a row vector: that multiplies by "
            "the transpose of the view. Matrices act on column vectors from the left: view * glm::vec4(corner, 1).",
            [](Recipe& r) { r.rowVectors = true; });
        add("your light's eye is at the scene's centre: the light stands inside the scene, half of it behind the "
            "light (the near plane at a negative distance). The eye is centre + towardsLight_unit * radius, radius "
            "half the box's diagonal, with the whole scene in front of it.",
            [](Recipe& r) { r.eye = Eye::AtCentre; }, true, false);
        add("your light's eye is one unit from the scene's centre, centre + towardsLight_unit: the radius (half the "
            "box's diagonal) is missing, so the eye stands inside a scene larger than that.",
            [](Recipe& r) { r.eye = Eye::UnitDistance; }, true, false);
        add("your eye is centre + towardsLight * radius with towardsLight as given: it may have any length, so "
            "normalise it first, or the eye stands nearer or farther than the radius (inside the scene when "
            "|towardsLight| < 1).",
            [](Recipe& r) { r.eye = Eye::NotNormalised; }, true, false);
        add("your orthographic box is fixed, +-radius wide and 0 .. 2 radius deep (the bounding sphere's), not fitted "
            "to the 8 corners: the scene covers only part of the map and each texel more of the floor (质量取决于阴影贴图分辨率).",
            [](Recipe& r) { r.box = Box::BoundingSphere; }, true, false);
        add("your box is fitted on x only: bottom .. top are the corners' smallest and largest light-view y, not x "
            "(the scene is clipped or leaves the map's top and bottom empty).",
            [](Recipe& r) { r.box = Box::XOnly; }, true, false);
        add("your near and far are the corners' light-view z, not -z: the light looks down -z, so the corners are at "
            "negative z and near = -(largest z), far = -(smallest z) are positive distances in front of it.",
            [](Recipe& r) { r.box = Box::ZNotMinusZ; }, true, false);
        add("your near and far are exchanged: near = -(largest z) belongs to the corner nearest the light, far = "
            "-(smallest z) to the farthest; yours stores the depths reversed, the farthest nearest.",
            [](Recipe& r) { r.box = Box::NearFarExchanged; }, true, false);
        add("your fovY comes from |x / z| only: the corners above and below the light's axis leave the frustum "
            "(clipped at the top and bottom of the map). t is the largest of |x / z| and |y / z|.",
            [](Recipe& r) { r.fov = Fov::XOnly; }, false, true);
        add("your fovY is in degrees: glm::perspective takes radians, and 2 atan(t) is radians already.",
            [](Recipe& r) { r.fov = Fov::Degrees; }, false, true);
        add("your fovY goes through glm::radians although 2 atan(t) is radians already: the frustum is 57 times too "
            "narrow.",
            [](Recipe& r) { r.fov = Fov::RadiansOfRadians; }, false, true);
        add("your fovY is atan(t), half the angle: fovY is the whole vertical angle, 2 atan(t).",
            [](Recipe& r) { r.fov = Fov::HalfAngle; }, false, true);
        add("your fovY is fitted to the bounding sphere (2 asin(radius / distance)), not to the 8 corners: the "
            "frustum is wider than the scene and its texels are wasted.",
            [](Recipe& r) { r.fov = Fov::BoundingSphere; }, false, true);
        add("your near plane is at the nearest corner itself: the contract's is nearer the light, kSpotNearShare x "
            "the nearest corner's distance (-z), so that no corner lies on it.",
            [](Recipe& r) { r.depth = SpotDepth::NoShare; }, false, true);
        add("your near and far are taken from the corners' light-view z, not -z: the light looks down -z, so near = "
            "kSpotNearShare x the smallest -z and far = the largest -z, positive distances in front of the light.",
            [](Recipe& r) { r.depth = SpotDepth::ZNotMinusZ; }, false, true);
        return s;
    }();
    return all;
}

// Of the suspects that explain kExplainedShare of the wrong cameras, the one that explains the
// most of all; "" when none does.
std::string namedMistake(Light light, const std::vector<Case>& cases, const std::vector<LightCamera>& got) {
    std::vector<bool> wrong(cases.size());
    std::size_t wrongCount = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) wrongCount += wrong[i] = !follows(cameraOf(light, cases[i]), got[i]);
    std::string best;
    std::size_t bestCount = 0;
    for (const Suspect& s : suspects()) {
        if (!(light == Light::Directional ? s.directional : s.spot)) continue;
        std::size_t all = 0, ofWrong = 0;
        for (std::size_t i = 0; i < cases.size(); ++i)
            if (follows(cameraOf(light, cases[i], s.recipe), got[i])) ++all, ofWrong += wrong[i];
        if (wrongCount > 0 && double(ofWrong) >= kExplainedShare * double(wrongCount) && all > bestCount)
            best = s.mistake, bestCount = all;
    }
    return best;
}

// ---------------------------------------------------------------- the hidden tests

enum class Part { View, Projection };

// Every case's view, or projection, against the contract's; a failure shows one case, both
// matrices row by row, and the likely mistake.
void expectContract(Light light, Part part) {
    const std::vector<LightCamera>* got = camerasOf(light);
    if (!got) return;
    const std::vector<Case>& cases = casesOf(light);
    const char* const name = part == Part::View ? "view" : "projection";
    int wrong = 0;
    std::string example;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const LightCamera& camera = (*got)[i];
        const bool fitted = part == Part::Projection;  // to the student's own view
        if (fitted && !finite(camera.view)) {
            if (wrong++ == 0)
                example = describe(light, cases[i]) + ":\nyour view holds NaN or Inf, so no projection can be fitted "
                          "to it; yours has rows " + rows(camera.projection);
            continue;
        }
        const dmat4 want = fitted ? projectionOf(light, cases[i], dmat4(camera.view)) : viewOf(light, cases[i]);
        const glm::mat4 yours = fitted ? camera.projection : camera.view;
        if (same(want, yours)) continue;
        if (wrong++ == 0)
            example = describe(light, cases[i]) + ":\nexpected the " + name +
                      (fitted ? " (the contract's, fitted to the corners in your light view)" : "") + " with rows " +
                      rows(glm::mat4(want)) + ",\nyours " + rows(yours);
    }
    if (!wrong) return;
    const std::string mistake = namedMistake(light, cases, *got);
    const std::string rule =
        part == Part::View
            ? (light == Light::Directional
                   ? "The view is glm::lookAt(centre + towardsLight_unit * radius, centre, up), radius half the box's "
                     "diagonal"
                   : "The view is glm::lookAt(position, centre, up)")
            : (light == Light::Directional
                   ? "The projection is glm::ortho(left, right, bottom, top, near, far) from the 8 corners in light "
                     "view: x and y their smallest and largest, near = -(largest z), far = -(smallest z)"
                   : "The projection is glm::perspective(2 atan(t), 1, kSpotNearShare x nearest, farthest), t the "
                     "largest |x / z| and |y / z| of the 8 corners in light view, nearest and farthest their "
                     "smallest and largest -z");
    ADD_FAILURE() << functionName(light) << "'s " << name << " is not the contract's (light_camera.h) for " << wrong
                  << " of " << cases.size() << " scenes and lights. " << rule
                  << (part == Part::View ? "; up is world -z, or +y where |forward . z| > kUpSwitch." : ".")
                  << "\nFor example " << example << ".\n"
                  << (mistake.empty() ? "Check each step against light_camera.h." : "Likely mistake: " + mistake);
}

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

#define LAB08_DIAGNOSIS(Name) \
    GRADED_DIAGNOSIS(Lab08, Name, CamerasSeen, seen) { return namedMistake(seen.light, seen.cases, seen.got); }
LAB08_DIAGNOSIS(LightViewsAreRigid)
LAB08_DIAGNOSIS(DirectionalLightLooksAlongTheLight)
LAB08_DIAGNOSIS(SpotLightLooksAtTheScene)
LAB08_DIAGNOSIS(SceneInsideDirectionalLightClip)
LAB08_DIAGNOSIS(SceneInsideSpotLightClip)
LAB08_DIAGNOSIS(DirectionalLightClipFitted)
LAB08_DIAGNOSIS(SpotLightClipFitted)
LAB08_DIAGNOSIS(SceneFillsTheShadowMap)

// ---------------------------------------------------------------- the tests

GRADED_TEST(Lab08, DirectionalLightViewMatchesContract, 3) { expectContract(Light::Directional, Part::View); }
GRADED_TEST(Lab08, DirectionalLightProjectionMatchesContract, 3) {
    expectContract(Light::Directional, Part::Projection);
}
GRADED_TEST(Lab08, SpotLightViewMatchesContract, 3) { expectContract(Light::Spot, Part::View); }
GRADED_TEST(Lab08, SpotLightProjectionMatchesContract, 3) { expectContract(Light::Spot, Part::Projection); }

}  // namespace hidden_lab08_light_camera
