#pragma once
// Lab 02's scenes, shared with its tests: what every view draws, where, lit by what.
// Every position and direction is in WORLD space (right-handed, +y up).
//
// Every view is sandbox::scene::kSphere (centre at the origin, radius 1) seen from the view's
// camera (default sandbox::scene::kSphereEye, looking at the origin) and lit by the point
// light of the `light` and `I` parameters. The shader is shaders/02_specular/specular.frag:
//   L = Ld + Ls,  Ld = kd (I/r^2) max(0, n . l),  Ls = ks (I/r^2) max(0, n . h)^p
// (n the unit normal, l the unit vector to the light, v the unit vector to the camera,
// h = (v + l) / |v + l|), clamped to [0, 1], no gamma: 8-bit value = round(255 * clamp(L, 0, 1)).
// Backgrounds are sandbox::scene::kClearColour. Parameters (--set): kd, ks, p, I, light, with
// defaults sandbox::scene::kDefaultKd, kDefaultKs, kDefaultP, kDefaultLightIntensity,
// kDefaultLightPosition; and phong_p_scale (kDefaultPhongPScale).
// Cameras: OrbitCamera(eye, target, sandbox::scene::kLens); projection
// sandbox::scene::fittedProjection(kLens, panel aspect) (scene/camera_uniforms.h).
// Multi-panel views: sandbox::scene::panelAt(layout, W, H, index) (scene/panels.h), panels
// in reading order from the top left; every panel uses the same camera and light.
#include <array>

#include <glm/glm.hpp>

#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace specular {

using sandbox::scene::PanelLayout;

// --- shaded: one panel, Ld + Ls with the parameters' kd, ks, p.

// --- ks_p_grid (the lecture's grid): ks grows down the rows, p along the columns.
//     Panel (row r, column c) has ks = kGridKs[r] (all three channels), p = kGridP[c], and
//     the `kd` parameter; the `ks` and `p` parameters are not used here.
inline constexpr PanelLayout kGridLayout{4, 3};
inline constexpr std::array<float, 3> kGridKs = {0.15f, 0.4f, 0.8f};           // top to bottom
inline constexpr std::array<float, 4> kGridP = {10.0f, 50.0f, 150.0f, 400.0f};  // left to right

// --- phong_vs_blinn: the same sphere twice, L = Ld + Ls with the parameters' kd, ks, p.
//     Left panel: Phong, Ls = ks (I/r^2) max(0, R . v)^(p * phong_p_scale), R = reflect(-l, n)
//     (shaders/02_specular/phong.glsl). Right panel: Blinn-Phong (your blinnPhongSpecular).
//     With the same exponent (phong_p_scale = 1) Phong's highlight is smaller: the angle
//     between R and v is about twice the angle between n and h. phong_p_scale = 0.25 makes
//     the two about the same size.
inline constexpr PanelLayout kPhongVsBlinnLayout{2, 1};
inline constexpr float kDefaultPhongPScale = 1.0f;

// --- cosine_power (余弦指数): one panel per exponent, left to right, Ls with the `ks`
//     parameter and p = kCosinePowers[i]; a faint diffuse kd = kCosinePowerKd (not the
//     parameter) shows the sphere's outline. The larger p, the narrower the highlight.
inline constexpr PanelLayout kCosinePowerLayout{5, 1};
inline constexpr std::array<float, 5> kCosinePowers = {1.0f, 10.0f, 50.0f, 150.0f, 500.0f};
inline const glm::vec3 kCosinePowerKd{0.15f, 0.15f, 0.15f};

}  // namespace specular
