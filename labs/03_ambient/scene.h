#pragma once
// Lab 03's scenes, shared with its tests: what every view draws, where, lit by what.
// Every position and direction is in WORLD space (right-handed, +y up).
//
// Every view is sandbox::scene::kSphere (centre at the origin, radius 1) seen from the view's
// camera (default sandbox::scene::kSphereEye, looking at the origin) and lit by the point
// light of the `light` and `I` parameters and the ambient light Ia. The shader is
// shaders/03_ambient/blinn_phong.frag; it draws one term (Term below):
//   La = ka Ia,  Ld = kd (I/r^2) max(0, n . l),  Ls = ks (I/r^2) max(0, n . h)^p,
//   L = La + Ld + Ls (blinnPhong)
// (n the unit normal, l the unit vector to the light, v the unit vector to the camera,
// h = (v + l) / |v + l|), clamped to [0, 1], no gamma: 8-bit value = round(255 * clamp(., 0, 1)).
// Backgrounds are sandbox::scene::kClearColour. Parameters (--set): ka, kd, ks, p, I, Ia,
// light, with defaults sandbox::scene::kDefaultKa, kDefaultKd, kDefaultKs, kDefaultP,
// kDefaultLightIntensity, kDefaultAmbientIntensity, kDefaultLightPosition.
// Cameras: OrbitCamera(eye, target, sandbox::scene::kLens); projection
// sandbox::scene::fittedProjection(kLens, panel aspect) (scene/camera_uniforms.h).
// Multi-panel views: sandbox::scene::panelAt(layout, W, H, index) (scene/panels.h), panels
// in reading order from the top left; every panel uses the same camera and light.
#include <array>

#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace ambient {

using sandbox::scene::PanelLayout;

// Which term a draw shows: the values of uTerm in shaders/03_ambient/blinn_phong.frag.
enum class Term : int {
    Ambient = 0,     // ambient(ka, Ia)
    Diffuse = 1,     // lambertDiffuse(kd, I, r^2, n, l)
    Specular = 2,    // blinnPhongSpecular(ks, I, r^2, n, v, l, p)
    BlinnPhong = 3,  // blinnPhong(material, light, Ia, p, n, eye) = La + Ld + Ls
};

// --- ambient, diffuse, specular, sum: one panel, the term alone (sum: blinnPhong()).

// --- blinn_phong: "Ambient + Diffuse + Specular = Blinn-Phong Reflection", four panels
//     side by side, left to right.
inline constexpr PanelLayout kStripLayout{4, 1};
inline constexpr std::array<Term, 4> kStripTerms = {Term::Ambient, Term::Diffuse, Term::Specular,
                                                    Term::BlinnPhong};

}  // namespace ambient
