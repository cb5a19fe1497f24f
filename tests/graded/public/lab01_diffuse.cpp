// Lab 01 — 漫反射 Diffuse reflection: the public graded tests of shaders/01_diffuse/diffuse.glsl.
//   The lecture's claims as properties of the student's own results (no light from behind,
//   1/r^2 falloff, the cosine law, kd per channel, independence of the view); every view
//   against the reference render. toLight, squaredDistance and lambertDiffuse against the
//   lecture's formulas are hidden tests.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "01_diffuse/scene.h"
#include "app/lab_registry.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "public/lab01_inputs.h"
#include "public/views_agree.h"
#include "registry.h"
#include "render_pixels.h"
#include "scene/camera_uniforms.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace public_lab01_diffuse {

namespace {

using namespace grading;
using namespace graded;
using namespace lab01;
namespace scene = sandbox::scene;

constexpr const char* kLab = "01_diffuse";

float brightness(const vec4& colour) { return colour.r + colour.g + colour.b; }
bool isZero(const vec4& v) { return closeEnough(vec4(0.0f), v); }

// ---------------------------------------------------------------- the lecture's properties

// The first line of a failure (the instructor's table shows only it): short, in the lecture's words.
constexpr const char* kDiffuseHeadline = "Diffuse 漫反射: ";
constexpr const char* kFalloffHeadline = "Light falloff 光线衰减: ";
constexpr const char* kCosineHeadline = "Lambert's cosine law 朗伯余弦定律: ";

constexpr int kPropertyCases = 256;
constexpr float kMinArriving = 0.1f, kMaxArriving = 10.0f;  // I / r^2, so that any light shows

GRADED_TEST(Lab01, NoLightFromBehind, 10) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    // Each surface twice: lit from the front (n·l = c > 0), and from behind (n·l = -c).
    Inputs in;
    std::vector<GpuCase> cases;
    for (int i = 0; i < kPropertyCases; ++i) {
        const vec3 n = in.unit(), l = in.atCosine(n, in.uniform(kMinGrazing, 1.0f));
        const vec3 kd = in.colour(kZeroChannelChance) + vec3(0.1f);  // never black, so the back's light shows
        const float I = in.logUniform(kMinI, kMaxI), r2 = I / in.logUniform(kMinArriving, kMaxArriving);
        cases.push_back(lambertCase({kd, I, r2, n, l}));
        cases.push_back(lambertCase({kd, I, r2, n, -l}));
    }
    const auto got = runStudent(kIncludes, kLambertBody, cases);
    int litFront = 0, negative = 0, mirrored = 0, other = 0, shown = -1;
    for (size_t i = 0; i < cases.size(); i += 2) {
        if (!isZero(got[i])) ++litFront;
        const vec4& back = got[i + 1];
        if (isZero(back) && finite(back)) continue;
        if (shown < 0) shown = int(i + 1);
        if (back.r < 0.0f || back.g < 0.0f || back.b < 0.0f)
            ++negative;
        else if (closeEnough(got[i], back))  // the back as bright as the front: abs(n·l)
            ++mirrored;
        else
            ++other;
    }
    if (litFront == 0)
        FAIL() << kDiffuseHeadline << "no light even from the front\n"
               << "lambertDiffuse gives no light even where the surface faces the light (n·l > 0), so "
                  "there is nothing to check yet: Ld = kd (I / r²) max(0, n·l).";
    if (shown < 0) return;
    std::ostringstream m;
    m << kDiffuseHeadline << "light from behind (n·l < 0) must give 0\n"
      << "A surface turned away from the light receives no light, but yours lights " << negative + mirrored + other
      << " of the " << cases.size() / 2 << " surfaces lit from behind; e.g. " << describeLambert(cases[size_t(shown)])
      << ": expected (0, 0, 0), yours " << str(vec3(got[size_t(shown)])) << ".\n";
    if (!finite(got[size_t(shown)]))
        m << "That is not a number (NaN or Inf): Ld = kd (I / r²) max(0, n·l) is 0 here.";
    else if (negative)
        m << "That is negative light: clamp the cosine with max(0, n·l).";
    else if (mirrored)
        m << "abs(n·l) lights the back of the surface as brightly as the front: use max(0, n·l).";
    else
        m << "Use max(0, n·l): light from behind the surface must give exactly 0.";
    ADD_FAILURE() << m.str();
}

// Ld at distances r and k r from a light it faces (n = l, the true direction to the light and
// not the student's toLight, so that only squaredDistance and lambertDiffuse count): in0 = (kd, I), in1 = p, in2 = light, in3 = l.
constexpr const char* kFalloffBody =
    "result = vec4(lambertDiffuse(in0.xyz, in0.w, squaredDistance(in1.xyz, in2.xyz), in3.xyz, in3.xyz), 0.0);";
constexpr float kFalloffDistances[] = {0.5f, 1.0f, 2.0f, 5.0f, 10.0f, 30.0f};
constexpr float kFalloffFactors[] = {2.0f, 3.0f};
constexpr float kFalloffExponent = 2.0f;         // I / r^2
constexpr float kExponentTolerance = 0.01f;      // measured exponent vs 2
constexpr float kNamedExponentTolerance = 0.1f;  // "no falloff" (0) or "1/r" (1)

GRADED_TEST(Lab01, FalloffInverseSquare, 10) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    Inputs in;
    std::vector<GpuCase> cases;
    struct Pair {
        float r, k;
    };
    std::vector<Pair> pairs;
    for (float r : kFalloffDistances)
        for (float k : kFalloffFactors) {
            const vec3 light = in.point(kNearPoints), l = in.unit();
            const float I = (k * r) * (k * r);  // Ld = kd at the far point
            for (float d : {r, k * r})
                cases.push_back(
                    {{vec4(scene::kDefaultKd, I), vec4(light - d * l, 0.0f), vec4(light, 0.0f), vec4(l, 0.0f)}});
            pairs.push_back({r, k});
        }
    const auto got = runStudent(kIncludes, kFalloffBody, cases);
    for (size_t i = 0; i < pairs.size(); ++i) {
        const float near = brightness(got[2 * i]), far = brightness(got[2 * i + 1]);
        const float r = pairs[i].r, k = pairs[i].k;
        if (!(near > 0.0f && far > 0.0f && std::isfinite(near) && std::isfinite(far)))
            FAIL() << kFalloffHeadline << "no light\nA surface facing a light at distance " << str(r) << " and "
                   << str(k * r) << " gets Ld = " << str(vec3(got[2 * i])) << " and " << str(vec3(got[2 * i + 1]))
                   << "; it must be lit at both, brighter near the light (Ld = kd (I / r²) max(0, n·l)).";
        const float exponent = std::log(near / far) / std::log(k);
        if (std::abs(exponent - kFalloffExponent) <= kExponentTolerance) continue;
        std::string mistake = "1/r^" + str(exponent) + " instead of 1/r²", advice;
        if (std::abs(exponent) < kNamedExponentTolerance) {
            mistake = "no falloff";
            advice = "\nYours does not get darker away from the light (离光源越远，物体越暗): divide I by r².";
        } else if (std::abs(exponent - 1.0f) < kNamedExponentTolerance) {
            mistake = "1/r instead of 1/r²";
            advice =
                "\nsquaredDistance must return r² (not r), and lambertDiffuse divide I by r2 itself (not by sqrt(r2)).";
        }
        FAIL()
            << kFalloffHeadline << mistake << "\nA surface facing the light at distance " << str(r) << " must be "
            << str(k * k) << " times as bright as at distance " << str(k * r)
            << ", the square of the distance ratio (I / r²: the energy spreads over a sphere of area 4πr²); yours is "
            << str(near / far) << " times as bright." << advice;
    }
}

constexpr float kCosineAngles[] = {0.0f, 15.0f, 30.0f, 45.0f, 60.0f, 75.0f, 85.0f};  // degrees, 0 first
constexpr int kCosineAngleCount = sizeof kCosineAngles / sizeof kCosineAngles[0];
constexpr int kAt60 = 4;  // kCosineAngles[kAt60] = 60: "旋转 60° 接收一半的光"
constexpr int kCosineNormals = 8;
constexpr float kCosineTolerance = 1e-3f;  // relative

GRADED_TEST(Lab01, CosineLaw, 10) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    // A surface of normal n, the light turned by each angle from n, everything else fixed.
    Inputs in;
    std::vector<GpuCase> cases;
    for (int i = 0; i < kCosineNormals; ++i) {
        const vec3 n = in.unit();
        for (float degrees : kCosineAngles) {
            const vec3 l = in.atCosine(n, std::cos(glm::radians(degrees)));
            cases.push_back(lambertCase({scene::kDefaultKd, 1.0f, 1.0f, n, l}));
        }
    }
    const auto got = runStudent(kIncludes, kLambertBody, cases);
    for (int i = 0; i < kCosineNormals; ++i) {
        const size_t first = size_t(i * kCosineAngleCount);
        const float facing = brightness(got[first]);
        if (!(facing > 0.0f && std::isfinite(facing)))
            FAIL() << kCosineHeadline << "no light\n"
                   << "A surface facing the light head-on receives all of it, but yours gives Ld = "
                   << str(vec3(got[first])) << " for " << describeLambert(cases[first]) << ".";
        std::ostringstream ratios;
        bool wrong = false;
        for (int a = 0; a < kCosineAngleCount; ++a) {
            const float ratio = brightness(got[first + a]) / facing, want = std::cos(glm::radians(kCosineAngles[a]));
            wrong = wrong || !closeEnough(want, ratio, kCosineTolerance);
            ratios << (a ? ", " : "") << str(kCosineAngles[a]) << "°: " << str(ratio) << " (cos θ = " << str(want)
                   << ")";
        }
        if (wrong)
            FAIL() << kCosineHeadline << "not cos θ\n"
                   << "Turned 60° from the light a surface receives half the light "
                   << "(旋转 60° 接收一半的光), yours receives " << str(brightness(got[first + kAt60]) / facing)
                   << " of it; turned θ it receives cos θ = n·l times as much. Yours, for n = "
                   << str(lambertOf(cases[first]).n) << ": " << ratios.str()
                   << ". Multiply by max(0, n·l), the cosine itself (not the angle).";
    }
}

const vec3 kChannelKds[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.8f, 0.45f, 0.25f}, {0.2f, 0.9f, 0.5f}, {0, 0.5f, 1}};
constexpr float kKdLightScales[] = {1.0f, 0.5f};  // I / r^2, with n = l

GRADED_TEST(Lab01, KdPerChannel, 8) {
    expectViewsAgree(lab01Views());  // the same functions in the views (view_probes.h)
    std::vector<GpuCase> cases;
    const vec3 n{0.0f, 1.0f, 0.0f};  // n = l exactly: n·l = 1
    for (float scale : kKdLightScales)
        for (const vec3& kd : kChannelKds)
            cases.push_back(lambertCase({kd, scale, 1.0f, n, n}));
    const auto got = runStudent(kIncludes, kLambertBody, cases);
    for (size_t i = 0; i < cases.size(); ++i) {
        // Facing the light (n·l = 1) with r² = 1, each channel of kd is scaled by I alone.
        const vec3 kd = lambertOf(cases[i]).kd, want = kd * lambertOf(cases[i]).I, yours = vec3(got[i]);
        if (closeEnough(vec4(want, 0.0f), vec4(yours, 0.0f))) continue;
        std::ostringstream m;
        m << "kd per RGB channel (对 RGB 通道分别定义 k_d)\n"
          << "对 RGB 通道分别定义 k_d, 会产生不同的颜色: kd is a colour. Facing a light with I / r² = "
          << str(lambertOf(cases[i]).I) << ", kd = " << str(kd) << " must give " << str(want) << ", yours "
          << str(yours) << ".\n";
        if (yours == vec3(0.0f))
            m << "Yours is black: Ld = kd (I / r²) max(0, n·l).";
        else if (yours.r == yours.g && yours.g == yours.b)
            m << "Yours uses kd as a single number (like kd.r or length(kd)): multiply by the vec3 kd, each channel on "
                 "its own.";
        else
            m << "Each channel of Ld is that channel of kd times (I / r²) max(0, n·l).";
        FAIL() << m.str();
    }
}

// ---------------------------------------------------------------- 着色与观察方向无关

constexpr int kViewSamples = 2000;       // points on the sphere, a Fibonacci spiral
constexpr float kMinFacing = 0.3f;       // n·v in both cameras: far from the silhouettes
constexpr int kSameColourTolerance = 3;  // 8-bit levels outside the other camera's 3x3 colours
constexpr int kBlackLevel = 10;          // 8-bit: a pixel no brighter is unlit
const sandbox::RenderSettings kTwoViewsSettings{256, 128};

struct PanelCamera {
    sandbox::OrbitCamera camera;
    scene::Panel panel;
};
// The pixel that shows world point p in the panel, as GL rasterises it (view_probes.h).
glm::ivec2 pixelOf(const vec3& p, const PanelCamera& view) { return probePixel(p, view.camera, view.panel); }

GRADED_TEST(Lab01, DiffuseIndependentOfView, 9) {
    const sandbox::Image image = renderView(kLab, "two_views", Shaders::Student, kTwoViewsSettings);
    const int w = kTwoViewsSettings.width, h = kTwoViewsSettings.height;
    const PanelCamera views[2] = {{scene::sphereCamera(), scene::panelAt(diffuse::kTwoViewsLayout, w, h, 0)},
                                  {sandbox::OrbitCamera(diffuse::kSecondEye, diffuse::kSecondTarget, scene::kLens),
                                   scene::panelAt(diffuse::kTwoViewsLayout, w, h, 1)}};
    const float goldenAngle = glm::pi<float>() * (3.0f - std::sqrt(5.0f));
    int compared = 0, lit = 0, different = 0;
    std::string example;
    for (int i = 0; i < kViewSamples; ++i) {
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(kViewSamples), ring = std::sqrt(1.0f - y * y);
        const vec3 n{ring * std::cos(goldenAngle * float(i)), y, ring * std::sin(goldenAngle * float(i))};
        const vec3 p = scene::kSphere.centre + scene::kSphere.radius * n;
        if (glm::dot(n, glm::normalize(views[0].camera.eye() - p)) < kMinFacing ||
            glm::dot(n, glm::normalize(views[1].camera.eye() - p)) < kMinFacing)
            continue;
        const glm::ivec2 a = pixelOf(p, views[0]), b = pixelOf(p, views[1]);
        const glm::ivec3 ca = rgb(image, a.x, a.y), cb = rgb(image, b.x, b.y);
        ++compared;
        if (std::max({ca.r, ca.g, ca.b, cb.r, cb.g, cb.b}) > kBlackLevel) ++lit;
        const int d = std::max(outsideProbeNeighbourhood(image, ca, b), outsideProbeNeighbourhood(image, cb, a));
        if (d <= kSameColourTolerance) continue;
        if (different++ == 0)
            example = "the point " + str(p) + " is " + str(ca) + " from the left camera and " + str(cb) +
                      " from the right one";
    }
    if (lit == 0)
        FAIL() << kDiffuseHeadline << "the sphere is black in two_views\n"
               << "In two_views the sphere is black where both cameras see it, so there is "
                  "nothing to compare yet: Ld = kd (I / r²) max(0, n·l) must light the side facing the light.";
    if (different)
        ADD_FAILURE() << kDiffuseHeadline << "着色与观察方向无关\n"
                      << "Diffuse shading does not depend on the view direction, but in two_views " << different
                      << " of " << compared << " surface points seen by both cameras differ in colour: " << example
                      << ". Something in your diffuse term depends on the camera (uEye, the view direction v, "
                         "or a view-space vector): use only p, n, the light, kd and I, in world space.";
}

// ---------------------------------------------------------------- whole views

std::string whatViewShows(const std::string& view) {
    for (const sandbox::View& v : sandbox::makeLab(kLab)->views())
        if (v.name == view) return v.description;
    return view;
}

void expectView(const std::string& view, const sandbox::RenderSettings& settings) {
    expectViewMatchesReference(kLab, view, settings, whatViewShows(view), " " + compareWithReference(kLab, view));
}

GRADED_TEST(Lab01, ImageShaded, 4) { expectView("shaded", {128, 128}); }
GRADED_TEST(Lab01, ImageFalloff, 4) { expectView("falloff", {160, 120}); }
GRADED_TEST(Lab01, ImageKdRgb, 4) { expectView("kd_rgb", {160, 160}); }
GRADED_TEST(Lab01, ImageTwoViews, 4) { expectView("two_views", kTwoViewsSettings); }
GRADED_TEST(Lab01, ImageCosine, 4) { expectView("cosine", {320, 96}); }

}  // namespace

}  // namespace public_lab01_diffuse
