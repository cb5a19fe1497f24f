#pragma once
// Lab 06's scenes, shared with its tests: what every view draws and with which environment.
// Every position and direction is in WORLD space (right-handed, +y up); every model matrix is
// the identity unless a view says otherwise. The environment is "infinitely far": it depends
// on direction only, so it looks the same from every point of the scene.
// Environments come in three encodings, all of the same picture (texture/texture.h has the
// conventions): the lat-long (spherical) map, the cube map (six faces, made from the lat-long
// map by cubeFacesFromLatLong, the student's C++), and the mirror-ball probe (made from the
// lat-long map by makeMirrorBallProbe below's rule). Colours are clamped to [0, 1], no gamma.
// Backgrounds: the environment itself (the skybox), except where a view says otherwise.
// Cameras: OrbitCamera(eye, target, sandbox::scene::kLens) with scene::fittedProjection;
// panels in reading order from the top left (scene/panels.h).
#include <array>

#include <glm/glm.hpp>

#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace environment_mapping {

using sandbox::scene::PanelLayout;

// The student's GLSL file (the tests include it to check its functions on the GPU).
inline constexpr const char* kEnvironmentFile = "06_environment_mapping/environment.glsl";

// ---- the environments
// The default: a procedural outdoor panorama, kPanoramaWidth x kPanoramaHeight, lat-long:
// makeSkyEquirect's sky and sun above the horizon, and below it a ground checkerboard of
// kGroundSquaresAround squares around the horizon by kGroundSquaresDown from the horizon to
// straight down (squares of equal angle), kGroundLight and kGroundDark.
inline constexpr int kPanoramaWidth = 1024;
inline constexpr int kPanoramaHeight = 512;
inline constexpr int kGroundSquaresAround = 32;
inline constexpr int kGroundSquaresDown = 8;
inline constexpr glm::u8vec4 kGroundLight{205, 190, 160, 255};
inline constexpr glm::u8vec4 kGroundDark{95, 80, 65, 255};
// The cube map's faces, kFaceSize square (cubeFacesFromLatLong), trilinear with seamless
// filtering across face edges (GL_TEXTURE_CUBE_MAP_SEAMLESS).
inline constexpr int kFaceSize = 256;
// A user's panorama (--set env) is usually a photograph: its faces get more texels.
inline constexpr int kUserFaceSize = 512;
// The mirror-ball probe, kProbeSize square: pixel (x, y) (bottom row first) at
// (s, t) = ((x + 0.5) / size, (y + 0.5) / size) shows, inside the disc |(2s-1, 2t-1)| <= 1,
// the environment in the direction r = 2 (n . z) n - z, n = (2s-1, 2t-1, sqrt(1 - ...)),
// z = +Z; outside the disc it is black (kProbeOutside).
inline constexpr int kProbeSize = 512;
inline constexpr glm::u8vec4 kProbeOutside{0, 0, 0, 255};

// --set env=PATH: any lat-long panorama instead: an image stb_image reads (PNG, JPEG, ...) as
// it is, or a high-dynamic-range one (Radiance .hdr, OpenEXR .exr) scaled by 2^exposure,
// tone mapped c / (1 + c) (Reinhard) and gamma-encoded (c^(1/kDisplayGamma)) to 8 bits.
inline constexpr float kDisplayGamma = 2.2f;

// ---- the mirror objects of mirror_cube, mirror_latlong, mirror_probe and metal:
// a sphere (radius kMirrorSphereRadius at kMirrorSphereCentre) and a torus (kTorusMajor,
// kTorusMinor around +y, at kTorusCentre, tilted kTorusTiltDegrees about +x), seen from the
// default camera kMirrorEye, far enough that both fit a square panel (and so, with the fitted
// projection, every panel). Each pixel shows environment(reflectDirection(n, v)), n the unit
// normal and v the unit vector from the pixel's surface point to the camera.
inline const glm::vec3 kMirrorEye{0.0f, 0.8f, 6.0f};
inline const glm::vec3 kMirrorTarget{0.0f, 0.0f, 0.0f};
inline const glm::vec3 kMirrorSphereCentre{-1.15f, 0.0f, 0.0f};
inline constexpr float kMirrorSphereRadius = 0.9f;
inline const glm::vec3 kTorusCentre{1.2f, 0.0f, 0.0f};
inline constexpr float kTorusMajor = 0.75f;
inline constexpr float kTorusMinor = 0.3f;
inline constexpr float kTorusTiltDegrees = 60.0f;
// The most segments around the sphere and the torus (rings, and around the tube: half as many);
// fewer where they are small on the screen (scene/tessellation.h).
inline constexpr int kMaxObjectSegments = 96;

// --- skybox: the environment behind everything, from the default camera: each pixel shows the
//     cube map (the GPU's samplerCube) in the direction of its view ray; depth at the far plane.
// --- mirror_cube: the mirror objects, the environment through cubeLookup() (the student's
//     face rule and face coordinates, sampling the faces as a 2D array), over the skybox.
// --- mirror_latlong: the same through the lat-long map at latLongUv(r) (the student's), over
//     the skybox through the lat-long map too. Mipmapped; at the u = 1 -> 0 seam the
//     derivatives are taken from u shifted by half a turn, so no one-pixel line appears.
// --- mirror_probe: left the probe image itself (its own aspect, 1 : 1), right the mirror
//     objects through it at mirrorBallUv(r) (the student's), over the skybox through the cube
//     map (the probe's whole rim is the one direction straight ahead, -Z: behind the mirrors it
//     would be one smear).
inline constexpr PanelLayout kProbeLayout{2, 1};

// --- distortion ("容易出现变形, 特别是上面和下面的部分"): the panorama makeEqualAreaCells() makes
//     (environments.h), cells
//     of EQUAL SOLID ANGLE: kCellsAround around the vertical axis by kCellBands bands of equal
//     height in y = sin(latitude) (Archimedes: equal height, equal area on the sphere),
//     coloured in a checkerboard of kCellLight and kCellDark. Left: its lat-long image (2 : 1):
//     the cells grow taller towards the top and bottom, where more texels cover the same solid
//     angle. Right: the cube made from it by cubeFacesFromLatLong, unfolded as a cross (4 : 3,
//     faces seen from inside: -X | -Z | +X | +Z, see kCrossCells), whose cells stay within a factor of
//     ~5 in size (a cube corner's texel covers 1/(3 sqrt 3) of a face centre's solid angle).
inline constexpr PanelLayout kDistortionLayout{2, 1};
inline constexpr int kCellsAround = 24;
inline constexpr int kCellBands = 12;
inline constexpr glm::u8vec4 kCellLight{230, 230, 230, 255};
inline constexpr glm::u8vec4 kCellDark{60, 90, 160, 255};
// The cross: 4 x 3 cells, each a face as seen from inside looking along its axis (so it reads
// the right way round, unlike a face image, texture.h), by (column, row from the top):
// +Y at (1, 0); -X, -Z, +X, +Z at (0, 1), (1, 1), (2, 1), (3, 1); -Y at (1, 2). Elsewhere
// kClearColour.
struct CrossCell {
    int face, column, row;
};
inline constexpr std::array<CrossCell, 6> kCrossCells = {{
    {0, 2, 1}, {1, 0, 1}, {2, 1, 0}, {3, 1, 2}, {4, 3, 1}, {5, 1, 1},
}};

// --- faces: the labelled room (makeLabelledCubeFaces(kRoomFaceSize)) seen from its centre,
//     looking towards kFacesLookAt (a corner region: three faces meet), left through
//     cubeLookup() (the student's), right through the GPU's samplerCube; a cross-hair
//     (kCrossHairColour) marks the centre pixel, whose face both must agree on. A wide lens
//     (kFacesLens), so that each face's label shows.
inline constexpr PanelLayout kFacesLayout{2, 1};
inline constexpr int kRoomFaceSize = 128;
inline const glm::vec3 kFacesEye{0.0f, 0.0f, 0.0f};
inline const glm::vec3 kFacesLookAt{0.7f, 0.45f, -1.0f};
inline constexpr sandbox::Perspective kFacesLens{110.0f, 0.1f, 100.0f};
inline const glm::vec3 kCrossHairColour{1.0f, 0.2f, 0.2f};
inline constexpr int kCrossHairHalfLength = 8;  // pixels

// --- metal: the mirror objects as metal: L = blinnPhong(...) (the student's lab-03 model,
//     with the parameters' light and material) + ks * environment(r), the cube map (the GPU's
//     samplerCube). Left polished: mip level 0. Right rough: the mip level kRoughLod of the
//     cube map (a blurred environment), so the reflection blurs as on brushed metal; the sky
//     behind both is the sharp cube map. The torus does not reflect the sphere, nor itself: an
//     environment map knows only the far world.
inline constexpr PanelLayout kMetalLayout{2, 1};
inline constexpr float kRoughLod = 4.0f;

}  // namespace environment_mapping
