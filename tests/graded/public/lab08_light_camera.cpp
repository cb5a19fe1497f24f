// Lab 08 — 阴影贴图 Shadow mapping, the C++ part's public graded tests: directionalLightCamera
// and spotLightCamera (labs/08_shadow_mapping/light_camera.h), run as
// public/lab08_light_camera.h says, 18 of lab 08's 100 points. What pass 1 (阴影图生成阶段,
// "render the scene from the light's point of view into a depth map") needs of the light's
// camera, whatever formula makes it: a rigid, right-handed view; the directional light looking
// along -towardsLight from outside the scene, the spot light from its position at the scene's
// centre; every corner of the scene's box inside the light's clip volume (what is clipped casts
// no shadow); the volume fitted to the box, its outline touching the map's sides and its depth
// range the box's (a wasted texel makes the others cover more: 质量取决于阴影贴图分辨率); and the
// lab's scene filling most of the map. Which matrices exactly, against the contract, is the
// hidden tests', and so is naming the likely mistake behind a failure here (diagnosis.h).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness.h"
#include "public/lab08_light_camera.h"
#include "registry.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab08_light_camera {

namespace {

using namespace lab08_camera;
using glm::dmat3;
using glm::dvec2;
using grading::str;

// The clip volume's sides, within one texel of the lab's default shadow map (2 / size in NDC):
// inside it, and touching it.
const double kNdcTolerance = 2.0 / shadow_mapping::kDefaultMapSize;
// A rotation's columns are unit and perpendicular, and unit directions agree, this well (float
// arithmetic: within 1e-6).
constexpr double kRigidTolerance = 1e-4;
// Positions agree within this share of the case's size (|position| + the box's half diagonal + 1).
constexpr double kPositionTolerance = 1e-5;
// Distances (the spot light's near and far planes) agree within this share.
constexpr double kDistanceTolerance = 1e-4;
// The rule for the lab's own scene and light: the box fitted, its outline covers at
// least this share of the shadow map (the reference: about 90 % with the directional light, the
// box's outline a hexagon in the map's square). The spot light's square frustum, aimed at the
// scene's centre and wide enough for its farthest-out corner, leaves more of the map empty
// whatever its fit (its sides are SpotLightClipFitted's): the rule is the directional light's.
constexpr double kMinFilledShare = 0.8;
constexpr double kMapArea = 2.0 * 2.0;  // [-1, 1]^2 in NDC

const char* const kViewNotFinite =
    "your view holds NaN or Inf: glm::lookAt gives NaN when its up vector is parallel to the direction the light "
    "looks (their cross product is zero). The up vector is world -z, and +y where |forward . z| > kUpSwitch (forward "
    "a unit vector)";
const char* const kProjectionNotFinite =
    "your projection holds NaN or Inf: it divides by zero where its box has no width, height or depth (left = right, "
    "bottom = top, near = far) or its fovY is 0";

double sizeOf(const Case& c) {
    return glm::length(dvec3(c.light)) + 0.5 * glm::length(dvec3(c.sceneMax) - dvec3(c.sceneMin)) + 1.0;
}

// The 8 corners after the divide by w ("" in why), or why that cannot be (NaN, w <= 0).
std::vector<dvec3> cornersInNdc(const Case& c, const LightCamera& camera, std::string& why) {
    std::vector<dvec3> ndc;
    if (!finite(camera.view) || !finite(camera.projection)) {
        why = finite(camera.view) ? kProjectionNotFinite : kViewNotFinite;
        return ndc;
    }
    for (const dvec3& corner : cornersOf(c)) {
        const dvec4 clip = toLightClip(camera, corner);
        if (!(clip.w > 0.0)) {
            why = "the scene's corner " + shown(corner) + " has w = " + str(float(clip.w)) +
                  " in light clip space: it is behind the light (w must be > 0; an orthographic projection keeps w = 1)";
            return {};
        }
        ndc.push_back(dvec3(clip) / clip.w);
    }
    return ndc;
}

// A rule of the corners after the divide (`ndc`, in the order of cornersOf), for a camera that
// has them: no NaN or Inf, every corner at w > 0.
using NdcRule = std::string (*)(const Case&, const LightCamera&, const std::vector<dvec3>& ndc);
Rule onNdcCorners(NdcRule rule) {
    return [rule](const Case& c, const LightCamera& camera) {
        std::string why;
        const std::vector<dvec3> ndc = cornersInNdc(c, camera, why);
        return why.empty() ? rule(c, camera, ndc) : why;
    };
}

std::string whyNotRigid(const Case&, const LightCamera& camera) {
    if (!finite(camera.view)) return kViewNotFinite;
    const dmat4 view(camera.view);
    const dvec4 bottom(view[0][3], view[1][3], view[2][3], view[3][3]);
    if (glm::length(bottom - dvec4(0, 0, 0, 1)) > kRigidTolerance)
        return "your view's bottom row is " + str(glm::vec4(bottom)) +
               ", not (0, 0, 0, 1): a view turns and moves the world, it does not project (that is the projection's "
               "job: LightCamera is {view, projection})";
    const dmat3 turn(view);
    const dmat3 gram = glm::transpose(turn) * turn;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(gram[i][j] - (i == j ? 1.0 : 0.0)) > kRigidTolerance)
                return "your view's 3x3 part is no rotation: its columns are not unit and perpendicular (column " +
                       std::to_string(i) + " . column " + std::to_string(j) + " = " + str(float(gram[i][j])) +
                       "). The light's view keeps lengths and angles: it only turns and moves the world";
    if (glm::determinant(turn) < 0.0)
        return "your view is a mirror (its determinant is -1): light view space is right-handed, x right, y up, "
               "looking down -z, as glm::lookAt makes it";
    return "";
}

std::string whyNotAlongTheLight(const Case& c, const LightCamera& camera) {
    if (!finite(camera.view)) return kViewNotFinite;
    const dvec3 towards = glm::normalize(dvec3(c.light));
    const dvec3 inView = dmat3(dmat4(camera.view)) * towards;
    if (glm::length(inView - dvec3(0, 0, 1)) > kRigidTolerance)
        return "the direction towards the light, towardsLight / |towardsLight| = " + shown(towards) + ", is " +
               shown(inView) +
               " in your light view, not +z (0, 0, 1): the light looks down its view's -z axis, along -towardsLight";
    for (const dvec3& corner : cornersOf(c)) {
        const dvec3 p = toLightView(camera, corner);
        if (p.z > kPositionTolerance * sizeOf(c))
            return "the scene's corner " + shown(corner) + " is behind the light (light-view z = " + str(float(p.z)) +
                   " > 0): the light's eye must stand outside the scene, half the box's diagonal from its centre "
                   "along towardsLight, so that all of it is in front of the light (z <= 0)";
    }
    return "";
}

std::string whyNotAtTheScene(const Case& c, const LightCamera& camera) {
    if (!finite(camera.view)) return kViewNotFinite;
    const double tolerance = kPositionTolerance * sizeOf(c);
    const dvec3 eye = toLightView(camera, dvec3(c.light));
    if (glm::length(eye) > tolerance)
        return "the light's position is at " + shown(eye) +
               " in your light view, not at its origin (0, 0, 0): the spot light's eye is its position";
    const dvec3 centre = toLightView(camera, middleOf(c));
    if (std::abs(centre.x) > tolerance || std::abs(centre.y) > tolerance || !(centre.z < 0.0))
        return "the scene's centre " + shown(middleOf(c)) + " is at " + shown(centre) +
               " in your light view, not straight ahead on its -z axis (0, 0, -distance): the spot light looks at the "
               "box's centre";
    return "";
}

std::string whyNotInside(const Case& c, const LightCamera&, const std::vector<dvec3>& ndc) {
    std::string why;
    const Corners corners = cornersOf(c);
    for (std::size_t k = 0; k < ndc.size() && why.empty(); ++k) {
        const dvec3 p = ndc[k];
        const char* axis = std::abs(p.x) > 1.0 + kNdcTolerance   ? "x (the map's left..right)"
                           : std::abs(p.y) > 1.0 + kNdcTolerance ? "y (the map's bottom..top)"
                           : std::abs(p.z) > 1.0 + kNdcTolerance ? "depth (near..far)"
                                                                  : nullptr;
        if (axis)
            why = "the scene's corner " + shown(corners[k]) + " lands at " + shown(p) +
                  " after the divide by w: its " + axis + " is outside [-1, 1], so pass 1 clips it away";
    }
    return why;
}

// Where the extremes of the scene's outline are, and how far from touching the clip volume's sides.
std::string whyDirectionalNotFitted(const Case& c, const LightCamera&, const std::vector<dvec3>& ndc) {
    dvec3 lo(INFINITY), hi(-INFINITY);
    for (const dvec3& p : ndc) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const bool touches = std::abs(lo.x + 1.0) <= kNdcTolerance && std::abs(hi.x - 1.0) <= kNdcTolerance &&
                         std::abs(lo.y + 1.0) <= kNdcTolerance && std::abs(hi.y - 1.0) <= kNdcTolerance;
    if (!touches)
        return "the scene's outline spans x " + str(float(lo.x)) + " .. " + str(float(hi.x)) + " and y " +
               str(float(lo.y)) + " .. " + str(float(hi.y)) +
               " in the map (NDC), not -1 .. 1 both: the orthographic box must touch the outline on all four sides "
               "(left..right and bottom..top: the smallest and largest light-view x and y of the 8 corners)";
    // Along the light: nearest is the corner farthest out towards the light (WORLD space).
    const Corners corners = cornersOf(c);
    const dvec3 towards = glm::normalize(dvec3(c.light));
    std::size_t nearest = 0, farthest = 0;
    for (std::size_t k = 1; k < corners.size(); ++k) {
        if (glm::dot(corners[k], towards) > glm::dot(corners[nearest], towards)) nearest = k;
        if (glm::dot(corners[k], towards) < glm::dot(corners[farthest], towards)) farthest = k;
    }
    if (std::abs(ndc[nearest].z + 1.0) > kNdcTolerance || std::abs(ndc[farthest].z - 1.0) > kNdcTolerance)
        return "the corner nearest the light " + shown(corners[nearest]) + " has depth " + str(float(ndc[nearest].z)) +
               " and the farthest " + shown(corners[farthest]) + " depth " + str(float(ndc[farthest].z)) +
               ", not -1 and +1: near and far pass through them, near = -(largest light-view z), far = -(smallest), "
               "since the light looks down -z";
    return "";
}

std::string whySpotNotFitted(const Case& c, const LightCamera& camera, const std::vector<dvec3>& ndc) {
    const dmat4 projection(camera.projection);
    // A light-view point as far right as up: square when it lands as far right as up.
    const dvec4 diagonal = projection * dvec4(1.0, 1.0, -1.0, 1.0);
    if (std::abs(std::abs(diagonal.x) - std::abs(diagonal.y)) > kDistanceTolerance * std::abs(diagonal.y))
        return "your frustum is not square: the light-view point (1, 1, -1) lands at x " +
               str(float(diagonal.x / diagonal.w)) + ", y " + str(float(diagonal.y / diagonal.w)) +
               ": the shadow map is square, aspect 1";
    double widest = 0.0;
    for (const dvec3& p : ndc) widest = std::max({widest, std::abs(p.x), std::abs(p.y)});
    if (std::abs(widest - 1.0) > kNdcTolerance)
        return "the corner farthest off the light's axis lands at max(|x|, |y|) = " + str(float(widest)) +
               " in the map (NDC), not 1: the frustum's sides must touch it (fovY = 2 atan(t), t the largest |x / z| "
               "and |y / z| of the corners in light view), or texels are wasted";
    // The near and far planes' distances: NDC depth -1 and +1 on the light's axis, in light view.
    const dmat4 back = glm::inverse(projection);
    const dvec4 nearPoint = back * dvec4(0, 0, -1, 1), farPoint = back * dvec4(0, 0, 1, 1);
    const double nearPlane = -nearPoint.z / nearPoint.w, farPlane = -farPoint.z / farPoint.w;
    double nearest = INFINITY, farthest = -INFINITY;
    for (const dvec3& corner : cornersOf(c)) {
        const double distance = -toLightView(camera, corner).z;  // along the light's axis
        nearest = std::min(nearest, distance), farthest = std::max(farthest, distance);
    }
    const double wantNear = kSpotNearShare * nearest;
    if (!(std::abs(nearPlane - wantNear) <= kDistanceTolerance * wantNear))
        return "your near plane is " + str(float(nearPlane)) + " from the light; the nearest corner is " +
               str(float(nearest)) + " away along its axis, so near = kSpotNearShare x that = " + str(float(wantNear));
    if (!(std::abs(farPlane - farthest) <= kDistanceTolerance * farthest))
        return "your far plane is " + str(float(farPlane)) + " from the light, but the farthest corner is " +
               str(float(farthest)) + " away along its axis: far passes through it (the corners' largest -z)";
    return "";
}

// The area of the convex hull of `points` (Andrew's monotone chain).
double hullArea(std::vector<dvec2> points) {
    std::sort(points.begin(), points.end(), [](dvec2 a, dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    const auto turn = [](dvec2 o, dvec2 a, dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    std::vector<dvec2> hull;
    for (int pass = 0; pass < 2; ++pass) {  // the lower chain, then the upper
        const std::size_t start = hull.size();
        for (const dvec2& p : points) {
            while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 0.0) hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();  // the chain's last point starts the other chain
        std::reverse(points.begin(), points.end());
    }
    double twiceArea = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const dvec2 a = hull[i], b = hull[(i + 1) % hull.size()];
        twiceArea += a.x * b.y - b.x * a.y;
    }
    return 0.5 * std::abs(twiceArea);
}

std::string whyMapNotFilled(const Case& c, const LightCamera& camera, const std::vector<dvec3>& ndc) {
    // A clipped scene "fills" any map: only a scene wholly inside it is fitted.
    const std::string clipped = whyNotInside(c, camera, ndc);
    if (!clipped.empty()) return clipped + " (a scene clipped by the map does not count as fitting it)";
    std::vector<dvec2> outline;
    for (const dvec3& p : ndc) outline.push_back(dvec2(p));
    const double share = hullArea(outline) / kMapArea;
    if (share >= kMinFilledShare) return "";
    return "the scene covers " + str(float(100.0 * share)) + " % of the shadow map (the area of its outline, the " +
           "convex hull of its 8 corners in the map), less than " + str(float(100.0 * kMinFilledShare)) +
           " %: the rest of the map's texels see nothing, and each of the others covers more of the floor";
}

const char* const kRigid =
    "The light's view (WORLD -> LIGHT VIEW) is rigid: a rotation (orthonormal, determinant +1) and a translation, "
    "right-handed, looking down -z.";
const char* const kInside =
    "Every corner of the scene's box is inside the light's clip volume: after the divide by w its x, y and depth "
    "are in [-1, 1]. Pass 1 (阴影图生成阶段) renders into the depth map (深度图) only what is inside; what it "
    "clips casts no shadow, and what it would shadow stays lit.";

}  // namespace

GRADED_TEST(Lab08, LightViewsAreRigid, 2) {
    expectEveryCase(Light::Directional, kRigid, whyNotRigid);
    if (grading::compileStudentProgram(kProgram).built) expectEveryCase(Light::Spot, kRigid, whyNotRigid);  // its errors once
}

GRADED_TEST(Lab08, DirectionalLightLooksAlongTheLight, 2) {
    expectEveryCase(Light::Directional,
                    "The directional light looks along -towardsLight (towardsLight is +z in its light view), from "
                    "outside the scene: every corner in front of it (light-view z <= 0).",
                    whyNotAlongTheLight);
}

GRADED_TEST(Lab08, SpotLightLooksAtTheScene, 2) {
    expectEveryCase(Light::Spot,
                    "The spot light's eye is its position (the origin of its light view), looking at the scene's "
                    "centre (straight ahead, on its -z axis).",
                    whyNotAtTheScene);
}

GRADED_TEST(Lab08, SceneInsideDirectionalLightClip, 3) {
    expectEveryCase(Light::Directional, kInside, onNdcCorners(whyNotInside));
}

GRADED_TEST(Lab08, SceneInsideSpotLightClip, 3) { expectEveryCase(Light::Spot, kInside, onNdcCorners(whyNotInside)); }

GRADED_TEST(Lab08, DirectionalLightClipFitted, 2) {
    expectEveryCase(Light::Directional,
                    "The directional light's orthographic box is fitted to the scene: its outline touches all four "
                    "sides of the shadow map, and its depths run from -1 at the corner nearest the light to +1 at "
                    "the farthest. A wasted texel makes each of the others cover more of the floor, and the "
                    "shadow's edge blockier (质量取决于阴影贴图分辨率).",
                    onNdcCorners(whyDirectionalNotFitted));
}

GRADED_TEST(Lab08, SpotLightClipFitted, 2) {
    expectEveryCase(Light::Spot,
                    "The spot light's frustum is fitted to the scene: square (aspect 1), its sides touching the "
                    "corner farthest off its axis, its near plane at kSpotNearShare of the nearest corner's "
                    "distance and its far plane through the farthest corner.",
                    onNdcCorners(whySpotNotFitted));
}

GRADED_TEST(Lab08, SceneFillsTheShadowMap, 2) {
    expectEveryCase(Light::Directional,
                    "Fitted to the lab's scene, the directional light's map is mostly scene: its outline covers at "
                    "least " + str(float(100.0 * kMinFilledShare)) + " % of the shadow map.",
                    onNdcCorners(whyMapNotFilled), Cases::LabsOwn);
}

}  // namespace public_lab08_light_camera
