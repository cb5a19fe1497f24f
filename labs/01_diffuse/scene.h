#pragma once
// Lab 01's scenes, shared with its tests: what every view draws, where, lit by what.
// Every position and direction is in WORLD space (right-handed, +y up).
//
// All views draw with shaders/01_diffuse/diffuse.frag, whose colour is the diffuse term
//   Ld = kd (I / r^2) max(0, n . l)      (n the unit normal, l the unit vector to the light)
// clamped to [0, 1], no gamma: 8-bit value = round(255 * clamp(Ld, 0, 1)).
// Backgrounds are sandbox::scene::kClearColour. Parameters (--set): kd, I, light, with the
// defaults sandbox::scene::kDefaultKd, kDefaultLightIntensity, kDefaultLightPosition.
// Cameras: OrbitCamera(eye, target, sandbox::scene::kLens); projection
// sandbox::scene::fittedProjection(kLens, panel aspect) (scene/camera_uniforms.h).
// Multi-panel views: sandbox::scene::panelAt(layout, W, H, index) (scene/panels.h), panels
// in reading order from the top left.
#include <array>

#include <glm/glm.hpp>

#include "scene/panels.h"
#include "scene/shapes.h"
#include "scene/sphere_scene.h"

namespace diffuse {

using sandbox::scene::PanelLayout;
using sandbox::scene::Quad;
using sandbox::scene::Sphere;

// --- shaded: sandbox::scene::kSphere seen from kSphereEye, lit by the `light` parameter
//     with intensity I and kd from --set. One panel (the whole screen).

// --- falloff (光线衰减可视化, "离光源越远，物体越暗"): a large floor, darker and darker away
//     from a light near one end.
// The light is this view's own (the `light` parameter does not move it); its intensity is
// the `I` parameter, kd the `kd` parameter. The floor receives
//   Ld = kd (I / r^2) cos(theta) = kd I h / r^3   (h the light's height above the floor).
// Seen from the front and above: the light stands above the floor's left end, and the floor
// runs to the right, away from it, so distance from the light grows from left to right.
inline const Quad kFalloffFloor{{6.0f, 0.0f, 0.0f}, {20.0f, 16.0f}};  // x in [-4, 16], z in [-8, 8]
inline const glm::vec3 kFalloffLightPosition{0.0f, 4.5f, 0.0f};       // I / h^2 = 0.99 below it
inline const glm::vec3 kFalloffEye{6.0f, 21.0f, 24.0f};
inline const glm::vec3 kFalloffTarget{6.0f, 0.0f, 0.0f};
// A small unlit sphere marks the light (shaders/common/unlit.frag): its pixels are this colour.
inline const Sphere kFalloffLightMarker{kFalloffLightPosition, 0.4f};
inline const glm::vec3 kLightMarkerColour{1.0f, 1.0f, 0.85f};

// --- kd_rgb: "对 RGB 通道分别定义 k_d, 会产生不同的颜色". 2 x 2 panels, each
//     sandbox::scene::kSphere from kSphereEye under the `light` parameter, with its own kd
//     (the `kd` parameter is not used here).
inline constexpr PanelLayout kKdRgbLayout{2, 2};
inline const std::array<glm::vec3, 4> kKdRgb = {{
    {0.8f, 0.0f, 0.0f},  // top left: red
    {0.0f, 0.8f, 0.0f},  // top right: green
    {0.0f, 0.0f, 0.8f},  // bottom left: blue
    {0.8f, 0.8f, 0.8f},  // bottom right: white (grey)
}};

// --- two_views: "着色与观察方向无关" — the same sphere, light and kd from two cameras.
//     Left panel: the view's camera (default kSphereEye; the mouse orbits it in a window).
//     Right panel: kSecondEye, fixed. A surface point has the same colour in both.
inline constexpr PanelLayout kTwoViewsLayout{2, 1};
inline const glm::vec3 kSecondEye{-3.1f, 1.0f, 1.3f};
inline const glm::vec3 kSecondTarget{0.0f, 0.0f, 0.0f};

// --- cosine (朗伯余弦定律, the solar panel): one square panel per viewport, each tilted a
//     little more about world +x, under a far light straight above its centre. Panel i is
//     Quad{kSolarPanelCentre, kSolarPanelSize, kCosineTiltDegrees[i]}; its normal is
//     (0, cos t, sin t). The light is this view's own (the `light` and `I` parameters are not
//     used): far enough that its rays are nearly parallel, like the lecture's sunlight, and
//     I / h^2 = 1, so a panel receives Ld = kd cos t (within 3 % over the whole panel).
//     kd is the parameter.
inline constexpr PanelLayout kCosineLayout{4, 1};
inline constexpr std::array<float, 4> kCosineTiltDegrees = {0.0f, 30.0f, 60.0f, 90.0f};
inline const glm::vec3 kSolarPanelCentre{0.0f, 0.0f, 0.0f};
inline const glm::vec2 kSolarPanelSize{1.2f, 1.2f};
inline constexpr float kCosineLightHeight = 40.0f;  // h above each panel's centre
inline const glm::vec3 kCosineLightPosition{0.0f, kCosineLightHeight, 0.0f};
inline constexpr float kCosineLightIntensity = kCosineLightHeight * kCosineLightHeight;  // I / h^2 = 1
inline const glm::vec3 kCosineEye{0.0f, 1.2f, 1.8f};
inline const glm::vec3 kCosineTarget{0.0f, 0.0f, 0.0f};

}  // namespace diffuse
