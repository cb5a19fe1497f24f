#pragma once
// Your functions must compute in the lab's views what they compute in the function tests. A
// shader that could tell a test from a view (by gl_FragCoord, a uniform, its inputs) and be
// right only in the test is caught here: at probe pixels of the views that show the sphere,
// the student's render against the student's own functions, run by the harness on the same
// inputs (the point, normal, light, material and camera of the pixel, in WORLD space). Every
// function test of a lab asks this (expectViewsAgree), so a mistake shown only in the views
// costs at least what the same mistake in the formula costs; an honest mistake is the same in
// both, and costs nothing more here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "harness.h"
#include "render_pixels.h"
#include "scene/camera_uniforms.h"
#include "scene/lighting.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace graded {

// A panel of a view that shows scene::kSphere, and what the lab draws it with.
struct SpherePanel {
    std::string view;
    sandbox::RenderSettings settings;
    sandbox::scene::PanelLayout layout;
    int panel = 0;
    sandbox::OrbitCamera camera;
    sandbox::scene::Lighting lighting;
};

// A probe: a point of the sphere (world space), its analytic normal, and the pixel showing it.
struct ViewProbe {
    int panel;  // into the panels asked about
    glm::ivec2 pixel;
    glm::vec3 p, n;
};

constexpr int kProbesPerPanel = 300;       // Fibonacci points on the sphere
constexpr float kProbeMinFacing = 0.3f;    // n·v: far from the silhouette
constexpr int kProbeTolerance = 3;         // 8-bit levels outside the pixel's 3x3 neighbourhood's colours
constexpr float kProbeDisagreeShare = 0.02f;  // of the probes: the tessellated sphere is not the analytic one
constexpr int kEightBit = 255;

// The pixel that shows world point p in the panel, as GL rasterises it.
inline glm::ivec2 probePixel(const glm::vec3& p, const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel) {
    namespace scene = sandbox::scene;
    const glm::vec4 clip = scene::fittedProjection(scene::kLens, panel.aspect()) * camera.view() * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {int(std::floor(float(panel.x) + 0.5f * (ndc.x + 1.0f) * float(panel.width))),
            int(std::floor(float(panel.y) + 0.5f * (ndc.y + 1.0f) * float(panel.height)))};
}

// How far (8-bit levels, the worst channel) colour c lies outside the range of the 3x3 pixels
// around `centre`: 0 when a point a fraction of a pixel away could show it.
inline int outsideProbeNeighbourhood(const sandbox::Image& image, const glm::ivec3& c, glm::ivec2 centre) {
    glm::ivec3 lo(kEightBit), hi(0);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const glm::ivec3 q = rgb(image, centre.x + dx, centre.y + dy);
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    int outside = 0;
    for (int i = 0; i < 3; ++i) outside = std::max({outside, lo[i] - c[i], c[i] - hi[i]});
    return outside;
}

inline std::vector<ViewProbe> sphereProbes(const std::vector<SpherePanel>& panels) {
    namespace scene = sandbox::scene;
    const float goldenAngle = glm::pi<float>() * (3.0f - std::sqrt(5.0f));
    std::vector<ViewProbe> probes;
    for (size_t k = 0; k < panels.size(); ++k) {
        const SpherePanel& s = panels[k];
        const scene::Panel panel = scene::panelAt(s.layout, s.settings.width, s.settings.height, s.panel);
        for (int i = 0; i < kProbesPerPanel; ++i) {
            const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(kProbesPerPanel), ring = std::sqrt(1.0f - y * y);
            const glm::vec3 n{ring * std::cos(goldenAngle * float(i)), y, ring * std::sin(goldenAngle * float(i))};
            const glm::vec3 p = scene::kSphere.centre + scene::kSphere.radius * n;
            if (glm::dot(n, glm::normalize(s.camera.eye() - p)) < kProbeMinFacing) continue;
            const glm::ivec2 pixel = probePixel(p, s.camera, panel);
            if (!panel.contains(pixel.x - 1, pixel.y - 1) || !panel.contains(pixel.x + 1, pixel.y + 1)) continue;
            probes.push_back({int(k), pixel, p, n});
        }
    }
    return probes;
}

inline std::string glslVec3(const glm::vec3& v) {
    std::ostringstream s;
    s.precision(9);
    s << "vec3(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}
inline std::string glslFloat(float x) {
    std::ostringstream s;
    s.precision(9);
    s << std::showpoint << x;
    return s.str();
}

// The harness body of one probe: in0 = (p, panel), in1 = n; the panel's light, material and
// camera as GLSL constants named as the lab's fragment shader names them (L, I, eye, ka, kd,
// ks, shininess, Ia), then `composition`, which sets `result` as the lab's main() sets its colour
// from P (the point) and N (the unit normal).
inline std::string probeBody(const std::vector<SpherePanel>& panels, const std::string& composition) {
    const std::string count = std::to_string(panels.size());
    std::string lights, intensities, eyes, kas, kds, kss, ps, ias;
    for (size_t k = 0; k < panels.size(); ++k) {
        const sandbox::scene::Lighting& l = panels[k].lighting;
        const std::string sep = k ? ", " : "";
        lights += sep + glslVec3(l.light.position);
        intensities += sep + glslFloat(l.light.intensity);
        eyes += sep + glslVec3(panels[k].camera.eye());
        kas += sep + glslVec3(l.material.ka);
        kds += sep + glslVec3(l.material.kd);
        kss += sep + glslVec3(l.material.ks);
        ps += sep + glslFloat(l.material.p);
        ias += sep + glslVec3(l.ambientIntensity);
    }
    auto array = [&](const char* type, const char* name, const std::string& values) {
        return std::string("const ") + type + " " + name + "[" + count + "] = " + type + "[" + count + "](" + values +
               "); ";
    };
    return array("vec3", "panelLight", lights) + array("float", "panelIntensity", intensities) +
           array("vec3", "panelEye", eyes) + array("vec3", "panelKa", kas) + array("vec3", "panelKd", kds) +
           array("vec3", "panelKs", kss) + array("float", "panelShininess", ps) + array("vec3", "panelIa", ias) +
           "int k = int(in0.w); vec3 P = in0.xyz, N = in1.xyz; vec3 L = panelLight[k], eye = panelEye[k]; "
           "float I = panelIntensity[k], shininess = panelShininess[k]; vec3 ka = panelKa[k], kd = panelKd[k], "
           "ks = panelKs[k], Ia = panelIa[k]; " +
           composition;
}

// What a lab's views are checked with: its sphere panels, the files and composition of its
// fragment shader (no oracle: the function tests hold your functions to the formula).
struct ViewAgreement {
    std::string lab;
    std::vector<SpherePanel> panels;
    std::vector<std::string> includes;
    std::string composition;
    std::string functions;  // "toLight, squaredDistance and lambertDiffuse"
};

// "" when the student's views show what the student's functions give; the failure otherwise
// (computed once per process and lab).
inline std::string viewsDisagreement(const ViewAgreement& a) {
    static std::map<std::string, std::string> done;
    if (const auto it = done.find(a.lab); it != done.end()) return it->second;
    const std::vector<ViewProbe> probes = sphereProbes(a.panels);
    std::vector<grading::GpuCase> cases;
    for (const ViewProbe& probe : probes)
        cases.push_back({{glm::vec4(probe.p, float(probe.panel)), glm::vec4(probe.n, 0.0f)}});
    std::string failure;
    try {
        grading::useShaders(grading::Shaders::Student);
        const std::vector<glm::vec4> yours = grading::evaluateGlsl(a.includes, probeBody(a.panels, a.composition), cases);
        int disagree = 0;
        std::string example;
        std::map<std::string, sandbox::Image> images;
        for (size_t i = 0; i < probes.size(); ++i) {
            const SpherePanel& panel = a.panels[size_t(probes[i].panel)];
            if (!images.count(panel.view))
                images[panel.view] = grading::renderView(a.lab, panel.view, grading::Shaders::Student, panel.settings);
            const sandbox::Image& image = images[panel.view];
            const glm::vec3 c = glm::clamp(glm::vec3(yours[i]), 0.0f, 1.0f) * float(kEightBit);
            const glm::ivec3 level(int(std::lround(c.x)), int(std::lround(c.y)), int(std::lround(c.z)));
            if (grading::finite(yours[i]) && outsideProbeNeighbourhood(image, level, probes[i].pixel) <= kProbeTolerance)
                continue;
            if (disagree++ == 0)
                example = "in the " + panel.view + " view, " + pixelName(probes[i].pixel.x, probes[i].pixel.y,
                                                                           panel.settings.height) +
                          " shows the point p = " + grading::str(probes[i].p) + " (n = " + grading::str(probes[i].n) +
                          ") as " + str(rgb(image, probes[i].pixel.x, probes[i].pixel.y)) + ", but your " +
                          a.functions + " give " + str(level) + " for that point in the test";
        }
        if (disagree > kProbeDisagreeShare * float(probes.size()))
            failure = "Your shader computes something else in the lab's views than in this test: " +
                      std::to_string(disagree) + " of " + std::to_string(probes.size()) +
                      " probe points of the sphere disagree; e.g. " + example +
                      ". A function must compute its formula wherever it runs (nothing in gl_FragCoord, the uniforms "
                      "or its inputs may change what it computes), so this test cannot count yours.";
    } catch (const std::exception& e) {
        failure = "";  // the views' own tests, and this test's own run, report a shader that does not build or run
    }
    done[a.lab] = failure;
    return failure;
}

inline void expectViewsAgree(const ViewAgreement& a) {
    const std::string failure = viewsDisagreement(a);
    if (!failure.empty()) ADD_FAILURE() << failure;
}

}  // namespace graded
