#pragma once
// Lab 08's scene, shared with its tests: the objects (analytic, so that rays can be cast at
// them exactly), the light, the shadow map's parameters and what every view draws. Every
// position and direction is in WORLD space (right-handed, +y up) unless it says LIGHT VIEW
// space (the light camera's eye space, looking down -z), LIGHT CLIP space (after its
// projection) or SHADOW-MAP space (light clip / w, mapped to [0, 1]^3: xy the map's texture
// coordinates, z the depth the map stores). The lighting is the lab 03 Blinn-Phong (the
// student's own), its direct part times the visibility V in [0, 1] (1 lit, 0 in shadow):
//     L = ka Ia + V (Ld + Ls).
// Colours are clamped to [0, 1], no gamma. Background kClearColour. Panels in reading order
// from the top left (scene/panels.h).
#include <array>
#include <string>

#include <glm/glm.hpp>

#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace shadow_mapping {

using sandbox::scene::PanelLayout;

// The student's GLSL file (the tests include it to check its functions on the GPU).
inline constexpr const char* kShadowFile = "08_shadow_mapping/shadow_mapping.glsl";

// ---- the objects: a floor, a box and a sphere standing on it, and a thin pole holding a
// sign high above the floor: a blocker far from its receiver, for a wide penumbra.
struct Box {
    glm::vec3 centre, halfSize;  // axis-aligned
    glm::vec3 kd;
};
struct Ball {
    glm::vec3 centre;
    float radius;
    glm::vec3 kd;
};
inline constexpr float kFloorHalfSize = 3.0f;
// An object of this kd takes the parameters' kd and ka (--set kd, ka).
inline const glm::vec3 kParameterKd{-1.0f};  // the floor: y = 0, |x|, |z| <= this, facing +y
inline const glm::vec3 kFloorKd{0.75f, 0.75f, 0.72f};
inline const std::array<Box, 3> kBoxes = {{
    {{-1.1f, 0.5f, 0.3f}, {0.5f, 0.5f, 0.5f}, kParameterKd},              // the box
    {{0.0f, 0.95f, -0.7f}, {0.05f, 0.95f, 0.05f}, {0.55f, 0.55f, 0.6f}},  // the pole
    {{0.0f, 1.95f, -0.7f}, {0.65f, 0.05f, 0.45f}, {0.25f, 0.45f, 0.8f}},  // the sign on it
}};
inline const Ball kBall{{1.3f, 0.55f, 0.9f}, 0.55f, {0.3f, 0.7f, 0.35f}};
inline constexpr int kBallSegments = 64, kBallRings = 32;
// The scene's bounding box (world space), what the light camera is fitted around.
inline const glm::vec3 kSceneMin{-kFloorHalfSize, 0.0f, -kFloorHalfSize};
inline const glm::vec3 kSceneMax{kFloorHalfSize, 2.0f, kFloorHalfSize};
// Every object's specular part is the parameters' ks and p (the lab 03 defaults); the box's kd
// and ka are the parameters' too, every other object's ka its kd.

// ---- the light (--set light_type=directional | spot)
// directional: from the direction kLightDirection (towards the light, --set light_dir), one
// intensity everywhere: a point light kDirectionalDistance away along it, with the intensity
// kDirectionalIrradiance * distance^2 (so that I / r^2 is kDirectionalIrradiance where the
// scene is; --set I does not change it). Its light camera is orthographic.
// spot: a point light at --set light (default kSpotPosition), intensity --set I; its light
// camera is perspective, looking at the scene's centre. The soft and ray_traced views always
// use the spot light.
inline const glm::vec3 kLightDirection{-0.45f, 1.0f, 0.35f};
inline constexpr float kDirectionalDistance = 1.0e4f;
inline constexpr float kDirectionalIrradiance = 1.0f;
inline const glm::vec3 kSpotPosition{-1.8f, 5.5f, 1.8f};
inline constexpr float kSpotIntensity = 24.0f;
// The area light of soft shadows: a square of side --set light_size (world units) centred on
// the spot position, facing the scene's centre. 0: a point light, hard shadows only.
inline constexpr float kDefaultLightSize = 0.6f;

// ---- the shadow map (pass 1, 阴影图生成阶段): the depth of the scene from the light, a
// --set map_size square, 32-bit float depth, nearest, clamp to border (depth 1 outside: lit).
inline constexpr int kDefaultMapSize = 2048;
// The bias (--set bias, in shadow-map depth, [0, 1]) and the slope-scaled bias (--set
// slope_bias, times tan of the angle between n and l): slopeScaledBias() in the student's file.
// slope_bias is for a kBiasMapSize map: a map n texels wide has texels kBiasMapSize / n times
// as large, over which a slope rises as much more, so the lab scales the slope part by that.
inline constexpr float kDefaultBias = 0.0015f;
inline constexpr float kDefaultSlopeBias = 0.0015f;
inline constexpr int kBiasMapSize = 2048;
// PCF's kernel radius in texels (--set pcf): a (2 kPcfTapsPerSide + 1)^2 grid of taps
// spread over [-radius, radius]^2 texels around the point.
inline constexpr float kDefaultPcfRadius = 1.5f;
inline constexpr int kPcfTapsPerSide = 3;
// PCSS: the light's side in texels at the near plane (lightSizeTexels); the blocker search's
// radius is where a blocker can hide part of the light from the receiver at dR: half of
// lightSizeTexels (dR - near) / dR (lit.glsl).

// ---- the camera
inline const glm::vec3 kEye{3.6f, 3.4f, 4.8f};
inline const glm::vec3 kTarget{0.0f, 0.5f, -0.2f};

// ---- the views, the lecture's sequence first
// --- without_shadows: V = 1 everywhere.  with_shadows: V from one shadow test per pixel.
// --- light_view: the scene seen from the light camera, shaded (what pass 1 sees).
// --- light_depth: the shadow map's depths as grey (black near, white far); a spot light's,
//     linearised: (view-space distance - near) / (far - near).
// --- compare (阴影测试阶段, "绿色表示二者的值大致相等"): from the camera, each point projected
//     into the shadow map: kCompareGreen where its depth is within the bias of the map's, the
//     scene unshadowed where not (the shadow).
// --- result: the final picture, PCF with the --set pcf kernel.
inline const glm::vec3 kCompareGreen{0.2f, 0.85f, 0.25f};
// --- acne: with a kAcneMapSize map (large texels, so that the slope matters): bias 0 (shadow
//     acne), the constant bias, the slope-scaled bias, and
//     kPeterPanningBias (too large: the shadow leaves the pole's foot, peter panning), closer
//     to the pole (kAcneEye).
inline constexpr PanelLayout kAcneLayout{2, 2};
inline constexpr int kAcneMapSize = 512;
inline constexpr float kPeterPanningBias = 0.08f;
// Seen from the side the pole's shadow falls to (away from the light), so that its foot shows.
inline const glm::vec3 kAcneEye{2.0f, 1.1f, -2.4f};
inline const glm::vec3 kAcneTarget{0.3f, 0.1f, -0.9f};
// --- resolution: the with_shadows picture at each of kResolutions (aliasing, 走样).
inline constexpr std::array<int, 4> kResolutions = {64, 256, 1024, 4096};
inline constexpr PanelLayout kResolutionLayout{2, 2};
// --- soft (spot light, area light of light_size): hard | PCF kSoftPcfRadii[0] | PCF [1] /
//     PCSS | ray traced | PCSS with the umbra (本影, V = 0) kUmbraColour and the penumbra
//     (半影, 0 < V < 1) kPenumbraColour marked.
inline constexpr PanelLayout kSoftLayout{3, 2};
inline constexpr std::array<float, 2> kSoftPcfRadii = {2.0f, 6.0f};
inline const glm::vec3 kUmbraColour{0.85f, 0.15f, 0.15f};
inline const glm::vec3 kPenumbraColour{0.95f, 0.8f, 0.2f};
// --- ray_traced: the reference (shadow rays cast from every pixel's surface point at the
//     analytic objects: one ray to a point light, kRaySamplesPerSide^2 stratified over the
//     area light) | the shadow map (PCSS, or one test for a point light) | |V difference| as
//     grey.
inline constexpr PanelLayout kRayTracedLayout{3, 1};
inline constexpr int kRaySamplesPerSide = 8;

// The panels of the view of that name: the layouts above, else one.
inline PanelLayout viewLayout(const std::string& view) {
    if (view == "acne") return kAcneLayout;
    if (view == "resolution") return kResolutionLayout;
    if (view == "soft") return kSoftLayout;
    return view == "ray_traced" ? kRayTracedLayout : PanelLayout{1, 1};
}

}  // namespace shadow_mapping
