#pragma once
// The scene the Blinn-Phong labs share (01_diffuse, 02_specular, 03_ambient): one sphere
// at the origin, a camera in front of it, a point light above, to the left and in front,
// and the lecture's typical surface parameters as the defaults of the --set parameters.
// Multi-panel views draw this same scene in every panel, changing only what they compare.
//
// Every position is in WORLD space: right-handed, +y up; the camera looks down -z.
// The colour of a pixel is the shaded value L itself, clamped to [0, 1] (no gamma, no tone
// mapping): 8-bit value = round(255 * clamp(L, 0, 1)).
#include <glm/glm.hpp>

#include "camera/camera.h"
#include "scene/lighting.h"
#include "scene/shapes.h"

namespace sandbox::scene {

inline const Sphere kSphere{{0.0f, 0.0f, 0.0f}, 1.0f};

inline const glm::vec3 kSphereEye{0.0f, 0.0f, 3.5f};  // the default camera
inline const glm::vec3 kSphereTarget{0.0f, 0.0f, 0.0f};
// Every camera of the labs uses this lens; the projection is scene::fittedProjection
// (scene/camera_uniforms.h): on a portrait panel the vertical field of view widens.
inline constexpr Perspective kLens{45.0f, 0.1f, 100.0f};

// Light: above, to the left and in front, so the highlight sits on the upper left.
inline const glm::vec3 kDefaultLightPosition{-2.5f, 3.0f, 4.0f};
// I: about 0.95 = I / r^2 reaches the sphere's nearest point to the light (r = 4.59).
inline constexpr float kDefaultLightIntensity = 20.0f;

// The lecture's typical values: a coloured diffuse surface, a white highlight with p in
// 100-200, and an ambient coefficient equal to kd ("呈现一点物体原本的颜色").
inline const glm::vec3 kDefaultKd{0.80f, 0.45f, 0.25f};
inline const glm::vec3 kDefaultKs{0.70f, 0.70f, 0.70f};
inline const glm::vec3 kDefaultKa = kDefaultKd;
inline constexpr float kDefaultP = 150.0f;
inline const glm::vec3 kDefaultAmbientIntensity{0.25f, 0.25f, 0.25f};  // I_a

inline const Lighting kDefaultLighting{{kDefaultKa, kDefaultKd, kDefaultKs, kDefaultP},
                                       {kDefaultLightPosition, kDefaultLightIntensity},
                                       kDefaultAmbientIntensity};

// Behind every object: dark, but not black, so that unlit surfaces (black) stand out.
inline const glm::vec3 kClearColour{0.08f, 0.08f, 0.10f};

// The default camera, as an orbit camera (scene/view_cameras.h).
inline OrbitCamera sphereCamera() { return OrbitCamera(kSphereEye, kSphereTarget, kLens); }

}  // namespace sandbox::scene
