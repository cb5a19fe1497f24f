#pragma once
// Lab 07's scenes, shared with its tests: what every view draws, with which height and which
// strength. Every position and vector is in WORLD space (right-handed, +y up) unless it says
// TANGENT space: x along the tangent T (+u of the texture), y along the bitangent B (+v), z
// along the surface normal N. The lighting is the --set parameters' (the lab 03 Blinn-Phong,
// scene/sphere_scene.h's light above, to the left and in front); colours are clamped to
// [0, 1], no gamma. Backgrounds: kClearColour. Cameras: OrbitCamera(eye, target, kLens) with
// scene::fittedProjection; panels in reading order from the top left (scene/panels.h).
#include <array>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "scene/panels.h"
#include "scene/sphere_scene.h"
#include "texture/procedural.h"

namespace bump_mapping {

using sandbox::scene::PanelLayout;

// The student's GLSL file (the tests include it to check its functions on the GPU).
inline constexpr const char* kBumpFile = "07_bump_mapping/bump_mapping.glsl";

// ---- the height map ("纹理可以存储高度"): makeBricksHeight(kHeightMapSize, kBricks), the height
// h(u, v) = its red channel in [0, 1] (mortar 0, a brick's top 1), GL_REPEAT in u and v and
// trilinear (mipmapped), so that a surface's uv may run past 1 and the bricks tile.
inline constexpr int kHeightMapSize = 256;
inline constexpr sandbox::BrickPattern kBricks{8, 4, 4, 6};  // rows, bricks per row, mortar, bevel (texels)

// ---- sizes and strengths. One repetition of the height map covers kTileWorldSize x
// kTileWorldSize world units on every surface (on the sphere: at its equator).
inline constexpr float kTileWorldSize = glm::half_pi<float>();
// kn: the bricks' relief, world units from the mortar to a brick's top. Displacement moves a
// point by kn h along its normal (p' = p + kn h n).
inline constexpr float kKn = 0.03f;
// kh: texels per world unit. GAMES101's difference dU = kh kn (h(u + 1/w, v) - h(u, v)) is
// then the displaced surface's slope (its rise kn dh over one texel, 1/kh world units long),
// so bump mapping shades the bricks as displacement would build them.
inline constexpr float kKh = float(kHeightMapSize) / kTileWorldSize;

// ---- the surfaces
// The wall: kWallSize x kWallSize in z = 0 facing +z, centred on the origin, in two halves of
// kWallDivisions x kWallDivisions cells. The left half's u grows along +x, the right half's
// along -x (mirrored, as symmetric game assets share one texture: its tangent frame is
// left-handed, w = -1); v grows along +y on both. kWallTiles repetitions across the whole wall.
inline constexpr float kWallTiles = 2.0f;
inline constexpr float kWallSize = kWallTiles * kTileWorldSize;
inline constexpr int kWallDivisions = 8;
// The sphere: radius kSphereRadius at the origin (makeUVSphere), uv scaled by kSphereTiles, so
// kSphereTiles.x repetitions around and kSphereTiles.y from pole to pole (square at the equator).
inline constexpr float kSphereRadius = 1.0f;
inline const glm::vec2 kSphereTiles{4.0f, 2.0f};
// Tessellated by need (scene/tessellation.h; on llvmpipe a frame's cost is mostly its
// triangles): bump mapping needs none for its detail, so the bumped sphere's are only for a
// smooth outline at the size it is drawn, up to the fine sphere's; the strength row's small
// spheres get few.
inline constexpr int kSmallSphereSegments = 48, kSmallSphereRings = 24;
// The finely tessellated sphere that displacement moves, tessellated for its size too: at most
// kFineSphereSegments (4 texels per vertex, so that a brick's bevel, kBricks' 6 texels, spans
// one or two vertices: finer shows nothing more) and at least kCoarsestDisplacedSegments (8
// texels, 4 vertices over each course of bricks, so that every course's bump and mortar shows on
// the outline); in between, the most whose quads are at least kMinDisplacedQuadPixels wide at
// the sphere's centre (2 pi r / segments for a sphere r pixels in radius): smaller ones cost
// llvmpipe more shading than they show, since it shades 4 x 4-pixel blocks, however little of
// one a triangle covers. Rings: half the segments.
inline constexpr int kFineSphereSegments = 256, kCoarsestDisplacedSegments = 128;
inline constexpr float kMinDisplacedQuadPixels = 8.0f;
// The segments of the displaced sphere drawn radiusPixels in radius (the rule above), a power of
// two times kCoarsestDisplacedSegments.
inline int displacedSegmentsFor(float radiusPixels) {
    int segments = kCoarsestDisplacedSegments;
    while (segments < kFineSphereSegments && glm::two_pi<float>() * radiusPixels / float(2 * segments) >= kMinDisplacedQuadPixels)
        segments *= 2;
    return segments;
}
// The coarse sphere whose tangent frames tangent_frame draws, one at every vertex.
inline constexpr int kFrameSphereSegments = 24, kFrameSphereRings = 12;

// ---- cameras: the wall's views from kWallEye, the sphere's from scene/sphere_scene.h's
// kSphereEye, both towards kTarget through its kLens.
inline const glm::vec3 kWallEye{0.0f, 0.0f, 4.6f};
inline const glm::vec3 kTarget{0.0f, 0.0f, 0.0f};
// silhouette: close to the sphere's left limb (the lit one), along the view from the default camera.
inline const glm::vec3 kLimbTarget{-kSphereRadius, 0.0f, 0.0f};
inline const glm::vec3 kLimbEye{-kSphereRadius, 0.0f, 1.6f};
inline constexpr sandbox::Perspective kLimbLens{25.0f, 0.1f, 100.0f};

// ---- the views
// --- height: left the height map itself (its own aspect, bilinear; black mortar, white bricks),
//     right the wall shaded with its interpolated normal only: flat Blinn-Phong, no bricks.
inline constexpr PanelLayout kHeightLayout{2, 1};
// --- bump: the wall (left) and the sphere (right), each pixel shaded by Blinn-Phong with the
//     perturbed normal bumpNormal(h, uv, kKh, kKn, n, tangent) (the student's: height ->
//     normal -> shading), the tangent from computeTangents (the student's C++).
inline constexpr PanelLayout kBumpLayout{2, 1};
// --- normals: the sphere's normals as colours, n * 0.5 + 0.5 in WORLD space: left the
//     interpolated normal, right the perturbed one.
inline constexpr PanelLayout kNormalsLayout{2, 1};
// --- normal_map: left the tangent-space normal map made from the height map (each texel
//     (x, y), at uv its centre, stores tangentSpaceNormal(heightDifferences(h, uv, kKh, kKn))
//     * 0.5 + 0.5 in 8 bits; the student's functions run by the project's bake), middle the
//     sphere bump-mapped from the height map, right the sphere normal-mapped: the normal
//     normalize(tangentFrame(n, tangent) * decodeNormal(the map's colour)). The same picture,
//     stored differently. The user's files replace each part: --set model=PATH.obj the sphere,
//     --set texture=PATH the white colour (then kd = ka = the texture's colour), --set
//     normal_map=PATH the bricks' map (then the middle panel shows the surface with its
//     interpolated normal: what the map starts from).
inline constexpr PanelLayout kNormalMapLayout{3, 1};
// --- displacement: left the sphere bump-mapped, right a finer one (displacedSegmentsFor) displaced: every vertex moved to
//     displacedPosition(p, n, h(uv), kKn) (the student's, in the vertex shader) and shaded with
//     the same perturbed normal. Inside they look alike; the right one's outline is bumpy.
inline constexpr PanelLayout kDisplacementLayout{2, 1};
// --- silhouette: the same two from kLimbEye, close to the limb, both on the fine sphere ("添加曲面细节而不添加更多三角形":
//     the bump-mapped outline is the smooth sphere's, the displaced one has the bricks).
inline constexpr PanelLayout kSilhouetteLayout{2, 1};
// --- strength: the small sphere bump-mapped with kn scaled by each of kStrengthScales (kh kn grows
//     from 0, which is flat shading exactly, to 4 times the default).
inline constexpr std::array<float, 5> kStrengthScales = {0.0f, 0.5f, 1.0f, 2.0f, 4.0f};
inline constexpr PanelLayout kStrengthLayout{5, 1};
// --- tangent_frame: flat-shaded, with the tangent frame of computeTangents (the student's C++)
//     at every vertex as three lines kFrameLength long: T in kTangentColour, B = w cross(N, T)
//     in kBitangentColour, N in kNormalColour. Left the wall (the right half's T points -x and
//     its B still +y), right the coarse sphere (T east along the circles of latitude, B
//     towards the north pole), or with --set model the model; both from the wall's camera.
inline constexpr PanelLayout kFrameLayout{2, 1};
inline constexpr float kFrameLength = 0.12f;  // world units
inline const glm::vec3 kTangentColour{1.0f, 0.25f, 0.2f};
inline const glm::vec3 kBitangentColour{0.25f, 0.9f, 0.25f};
inline const glm::vec3 kNormalColour{0.3f, 0.5f, 1.0f};

// The panels of the view of that name (the layouts above).
inline PanelLayout viewLayout(const std::string& view) {
    if (view == "height") return kHeightLayout;
    if (view == "bump") return kBumpLayout;
    if (view == "normals") return kNormalsLayout;
    if (view == "normal_map") return kNormalMapLayout;
    if (view == "displacement") return kDisplacementLayout;
    if (view == "silhouette") return kSilhouetteLayout;
    return view == "strength" ? kStrengthLayout : kFrameLayout;
}

// The model (--set model) is fitted as lab 05 fits it: its bounding box centred on the origin,
// its half diagonal kModelFitRadius, seen from its view's camera. tangent_frame draws the
// frames of at most kMaxModelFrames of its vertices, evenly spread, so that they stay readable.
inline constexpr float kModelFitRadius = 1.0f;
inline constexpr size_t kMaxModelFrames = 400;

}  // namespace bump_mapping
