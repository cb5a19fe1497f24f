#pragma once
// Lab 04's scenes, shared with its tests: what every view draws, where, lit by what, and at
// which shading frequency (着色频率: 面 Face, 顶点 Vertex, 像素 Pixel).
// Every position and direction is in WORLD space (right-handed, +y up). ALL LIGHTING IS IN
// WORLD SPACE: the shading point, the normals, the light and the camera position uEye.
//
// The model is the lab-03 Blinn-Phong reflection (the student's blinnPhong()):
//   L = ka Ia + kd (I/r^2) max(0, n . l) + ks (I/r^2) max(0, n . h)^p
// with the parameters' material and light (--set ka, kd, ks, p, I, Ia, light; defaults
// sandbox::scene::kDefaultLighting, scene/sphere_scene.h). What changes between the
// frequencies is WHERE it is evaluated and with WHICH normal (Frequency below). Colours are
// clamped to [0, 1], no gamma: 8-bit value = round(255 * clamp(L, 0, 1)).
// Backgrounds are sandbox::scene::kClearColour. Every model matrix is the identity (object
// space = world space). The lab enables back-face culling for its draws (all meshes are
// counter-clockwise seen from outside / from the camera).
// Cameras: OrbitCamera(eye, target, sandbox::scene::kLens); projection
// sandbox::scene::fittedProjection(kLens, panel aspect) (scene/camera_uniforms.h).
// Multi-panel views: sandbox::scene::panelAt(layout, W, H, index) (scene/panels.h), panels
// in reading order from the top left.
#include <array>
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "meshes.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace shading_frequency {

using sandbox::scene::PanelLayout;

// ---- the three shading frequencies, and the student's GLSL files that implement them.
enum class Frequency : int {
    // 平面着色 Flat shading: one normal and one colour per triangle. The fragment shader
    // (shaders/04_shading_frequency/flat.frag) calls flatShading(m, light, Ia, facePoint,
    // dFdx(p), dFdy(p), eye) = blinnPhong(m, light, Ia, facePoint, faceNormal(dFdx(p), dFdy(p)), eye)
    // with p the fragment's world position and facePoint the position of the triangle's LAST
    // vertex (GL's provoking vertex, a `flat` varying), so every input is the same for all
    // the pixels of a triangle: the face normal N = normalize(cross(dp/dx, dp/dy)) of its
    // plane, and one shading point. (Evaluated per fragment, with a result per triangle.)
    Flat = 0,
    // 高德洛着色 Gouraud shading: blinnPhong at every VERTEX (the vertex shader
    // shaders/04_shading_frequency/gouraud.vert calls gouraudShading(m, light, Ia, p_i, n_i,
    // eye) = blinnPhong(m, light, Ia, p_i, normalize(n_i), eye) with the vertex's world
    // position and normal), then the colours, unclamped, interpolated over the triangle:
    // color(x) = color(x_i) phi_i + color(x_j) phi_j + color(x_k) phi_k (perspective-correct).
    Gouraud = 1,
    // Phong 着色法 Phong shading: blinnPhong at every PIXEL (shaders/04_shading_frequency/
    // phong.frag calls phongShading(m, light, Ia, p, n, eye) = blinnPhong(m, light, Ia, p,
    // interpolatedNormal(n), eye)) with the pixel's world position p and the vertex normals
    // interpolated with the same weights, normal(x) = normal(x_i) phi_i + ..., re-normalised.
    // Not the Blinn-Phong reflection model: a shading frequency (the same person invented it).
    Phong = 2,
};

// The student's GLSL files (a grader includes them to test their functions on the GPU).
inline constexpr const char* kFlatShadingFile = "04_shading_frequency/flat_shading.glsl";
inline constexpr const char* kGouraudShadingFile = "04_shading_frequency/gouraud_shading.glsl";
inline constexpr const char* kPhongShadingFile = "04_shading_frequency/phong_shading.glsl";

// A sphere tessellation: sandbox::makeUVSphere(radius, segments, rings), with its analytic
// (unit, outward) vertex normals. Vertices: (segments + 1) * (rings - 1) + 2 * segments,
// triangles: 2 * segments * (rings - 1) (geometry/mesh.h).
struct Tessellation {
    int segments;  // around world +y
    int rings;     // pole to pole
    int vertexCount() const { return (segments + 1) * (rings - 1) + 2 * segments; }
    int triangleCount() const { return 2 * segments * (rings - 1); }
};

// Every sphere of the sphere views is sandbox::scene::kSphere (centre at the origin, radius 1)
// seen from sandbox::scene::kSphereEye, lit by the parameters' light (default
// sandbox::scene::kDefaultLightPosition, above, left and in front).

// --- grid (the lecture's comparison): rows from coarse to fine tessellation (top to bottom),
//     columns flat / Gouraud / Phong (left to right). Panel (row r, column c) is
//     kGridTessellations[r] shaded at kGridColumns[c].
inline constexpr PanelLayout kGridLayout{3, 3};
inline constexpr std::array<Frequency, 3> kGridColumns = {Frequency::Flat, Frequency::Gouraud, Frequency::Phong};
inline constexpr std::array<Tessellation, 3> kGridTessellations = {{{10, 5}, {24, 12}, {96, 48}}};

// --- flat, gouraud, phong: one panel, kSingleTessellation shaded at that frequency.
inline constexpr Tessellation kSingleTessellation = kGridTessellations[1];

// --- normals: the normal each frequency shades with, as a colour n * 0.5 + 0.5 (world
//     space), on kNormalsTessellation. Three panels, left to right, the values of
//     uNormalSource in shaders/04_shading_frequency/normals.frag:
enum class NormalSource : int {
    Face = 0,          // flat: faceNormal(dFdx(p), dFdy(p)), one per triangle
    Interpolated = 1,  // Gouraud: the vertex normals as colours, interpolated: the interpolated
                       // normal NOT re-normalised (shorter in the middle of a face: greyer)
    Renormalised = 2,  // Phong: interpolatedNormal(interpolated normal), unit length
};
inline constexpr PanelLayout kNormalsLayout{3, 1};
inline constexpr std::array<NormalSource, 3> kNormalsPanels = {NormalSource::Face, NormalSource::Interpolated,
                                                               NormalSource::Renormalised};
inline constexpr Tessellation kNormalsTessellation = kGridTessellations[0];

// --- face_vs_vertex ("计算每个顶点的法向量"): a low-poly sphere mesh WITHOUT normals, Phong
//     shaded (phongShading) in both panels; only the vertex normals differ.
//     Left: computeVertexNormals (the student's C++, labs/04_shading_frequency/
//     vertex_normals.cpp; --solution: the reference), the lecture's "simple scheme"
//     N_v = sum_i N_i / |sum_i N_i|. Right: the analytic sphere normals
//     analyticSphereNormal(position), "the best way, from the underlying geometry".
//     The mesh is faceVsVertexMesh(): makeSharedSphere(kSphere.radius, kLowPolyTessellation)
//     (shared vertices, meshes.h) plus, as meshes read from files often have, one zero-area
//     triangle kDegenerateFace (appended after the others) and one vertex that no triangle
//     uses, kUnusedVertexPosition (the last vertex). Neither may disturb the picture: the
//     degenerate face adds nothing to its vertices' normals (and is not rasterised), the
//     unused vertex gets (0, 0, 0) and is never drawn. A NaN from either would spread over
//     the triangles around the north pole.
inline constexpr PanelLayout kFaceVsVertexLayout{2, 1};
inline constexpr Tessellation kLowPolyTessellation{10, 6};
inline constexpr std::uint32_t kLowPolyNorthPole = 1 + (kLowPolyTessellation.rings - 1) * kLowPolyTessellation.segments;
// The north pole twice and one vertex of the ring below it: zero area.
inline constexpr std::array<std::uint32_t, 3> kDegenerateFace = {kLowPolyNorthPole, kLowPolyNorthPole,
                                                                 kLowPolyNorthPole - 1};
inline const glm::vec3 kUnusedVertexPosition{0.0f, 0.0f, 0.0f};

inline sandbox::MeshData faceVsVertexMesh() {
    sandbox::MeshData mesh = makeSharedSphere(sandbox::scene::kSphere.radius, kLowPolyTessellation.segments,
                                              kLowPolyTessellation.rings);
    mesh.indices.insert(mesh.indices.end(), kDegenerateFace.begin(), kDegenerateFace.end());
    mesh.positions.push_back(kUnusedVertexPosition);
    return mesh;
}

// --- highlight: one large triangle whose vertex normals bend outwards as if it were a piece
//     of a sphere (each normal points away from kHighlightNormalCentre, behind the triangle).
//     The mirror direction of the light falls in the triangle's middle, far from every
//     vertex: Gouraud (left panel) evaluates Blinn-Phong at the three vertices only, where
//     max(0, n . h)^p is ~0, so it misses the highlight; Phong shading (right panel) evaluates
//     it at every pixel with the interpolated normal and shows it. The light is this view's
//     own (the `light` parameter does not move it); its intensity and the material are the
//     parameters'. Triangle (0, 1, 2) is counter-clockwise seen from the camera (+z).
inline constexpr PanelLayout kHighlightLayout{2, 1};
inline constexpr std::array<Frequency, 2> kHighlightColumns = {Frequency::Gouraud, Frequency::Phong};
inline const std::array<glm::vec3, 3> kHighlightVertices = {{
    {0.0f, 1.5f, 0.0f},          // top
    {-1.299038f, -0.75f, 0.0f},  // bottom left  (1.5 (cos 210, sin 210))
    {1.299038f, -0.75f, 0.0f},   // bottom right (1.5 (cos 330, sin 330))
}};
inline const glm::vec3 kHighlightNormalCentre{0.0f, 0.0f, -2.0f};
// normalize(vertex - kHighlightNormalCentre): (0, 0.6, 0.8), (-0.52, -0.3, 0.8), (0.52, -0.3, 0.8).
inline glm::vec3 highlightNormal(int vertex) {
    return glm::normalize(kHighlightVertices[std::size_t(vertex)] - kHighlightNormalCentre);
}
inline const glm::vec3 kHighlightEye{0.0f, 0.0f, 4.2f};
inline const glm::vec3 kHighlightTarget{0.0f, 0.0f, 0.0f};
inline const glm::vec3 kHighlightLightPosition{-0.8f, 1.2f, 5.0f};

inline sandbox::MeshData highlightTriangle() {
    sandbox::MeshData mesh;
    for (int i = 0; i < 3; ++i) {
        mesh.positions.push_back(kHighlightVertices[std::size_t(i)]);
        mesh.normals.push_back(highlightNormal(i));
    }
    mesh.indices = {0, 1, 2};
    return mesh;
}

// ---- counting the lighting evaluations (--set count=true, view grid): see main.cpp and the
//      README. Per grid row: flat, the lecture's one evaluation per triangle
//      (Tessellation::triangleCount(); this lab's flat.frag evaluates per covered pixel, with
//      the same result in every pixel of a triangle); Gouraud, one per vertex
//      (Tessellation::vertexCount()); Phong, one per covered pixel (GL_SAMPLES_PASSED).

}  // namespace shading_frequency
