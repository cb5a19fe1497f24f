#pragma once
// Labs 01-03: the sphere views whose probe pixels each function test also asks about
// (view_probes.h), drawn as each lab's main.cpp draws them (the default scene, WORLD space),
// and each lab's fragment shader's composition of the student's functions.
#include "01_diffuse/scene.h"
#include "public/lab01_inputs.h"
#include "public/lab02_inputs.h"
#include "public/lab02_views.h"
#include "public/lab03_inputs.h"
#include "public/lab03_views.h"
#include "scene/sphere_scene.h"
#include "view_probes.h"

namespace graded {

// Lab 01's shaded, kd_rgb and two_views, at the sizes of its view tests.
inline ViewAgreement lab01Views() {
    namespace scene = sandbox::scene;
    namespace diffuse = ::diffuse;
    constexpr scene::PanelLayout kOnePanel{1, 1};
    const sandbox::RenderSettings kShaded{128, 128}, kKdRgb{160, 160}, kTwoViews{256, 128};
    const scene::Lighting lighting = scene::kDefaultLighting;
    ViewAgreement a{"01_diffuse", {{"shaded", kShaded, kOnePanel, 0, scene::sphereCamera(), lighting}},
                    lab01::kIncludes,
                    "result = vec4(lambertDiffuse(kd, I, squaredDistance(P, L), N, toLight(P, L)), 1.0);",
                    "toLight, squaredDistance and lambertDiffuse"};
    for (int i = 0; i < diffuse::kKdRgbLayout.count(); ++i) {
        scene::Lighting coloured = lighting;
        coloured.material.kd = diffuse::kKdRgb[size_t(i)];
        a.panels.push_back({"kd_rgb", kKdRgb, diffuse::kKdRgbLayout, i, scene::sphereCamera(), coloured});
    }
    a.panels.push_back({"two_views", kTwoViews, diffuse::kTwoViewsLayout, 0, scene::sphereCamera(), lighting});
    a.panels.push_back({"two_views", kTwoViews, diffuse::kTwoViewsLayout, 1,
                        sandbox::OrbitCamera(diffuse::kSecondEye, diffuse::kSecondTarget, scene::kLens), lighting});
    return a;
}

// Lab 02's shaded view (Blinn-Phong: uPhong false), as specular.frag composes Ld + Ls.
inline ViewAgreement lab02Views() {
    namespace scene = sandbox::scene;
    constexpr scene::PanelLayout kOnePanel{1, 1};
    return {lab02::kLab,
            {{"shaded", lab02::viewSettings("shaded"), kOnePanel, 0, scene::sphereCamera(), scene::kDefaultLighting}},
            lab02::kIncludes,
            "vec3 l = toLight(P, L), v = toLight(P, eye); float r2 = squaredDistance(P, L); "
            "result = vec4(lambertDiffuse(kd, I, r2, N, l) + blinnPhongSpecular(ks, I, r2, N, v, l, shininess), 1.0);",
            "blinnPhongSpecular (with the lab-01 functions)"};
}

// Lab 03's sum view, as blinn_phong.frag composes it (uTerm: blinnPhong).
inline ViewAgreement lab03Views() {
    namespace scene = sandbox::scene;
    constexpr scene::PanelLayout kOnePanel{1, 1};
    return {lab03::kLab,
            {{"sum", {lab03::kViewSize, lab03::kViewSize}, kOnePanel, 0, scene::sphereCamera(), scene::kDefaultLighting}},
            lab03::kIncludes,
            "result = vec4(blinnPhong(Material(ka, kd, ks, shininess), PointLight(L, I), Ia, P, N, eye), 1.0);",
            "ambient and blinnPhong (with the lab-01 and lab-02 functions)"};
}

}  // namespace graded
