#pragma once
// Tessellation by need. On llvmpipe a lit frame's cost is mostly its triangles: each one is
// set up, binned and shaded in blocks of 4x4 pixels, so a 128-segment sphere a hundred pixels
// across costs several times a 48-segment one that looks the same. A sphere gets the fewest
// segments whose outline stays within kOutlineErrorPixels of the true circle at the size it
// is drawn in the current viewport, and whose surface stays within kSurfaceErrorFraction of
// its radius at any size: the grader's probes compare shading (which follows the
// interpolated normal, so the surface's shape) with the analytic sphere's. A lab's reference
// and a student's render go through the same code at the same size, so graded images still
// compare like with like.
#include <functional>
#include <map>
#include <utility>

#include <glm/glm.hpp>

#include "geometry/gpu_mesh.h"
#include "geometry/mesh.h"
#include "scene/culled_mesh.h"

namespace sandbox::scene {

inline constexpr float kOutlineErrorPixels = 0.5f;       // below what a pixel's rounding shows
inline constexpr float kSurfaceErrorFraction = 0.0025f;  // of the radius: 48 segments at least
inline constexpr int kSphereSegmentStep = 8;             // few distinct meshes

// The radius in pixels of a world-space sphere seen through view and projection into a
// viewport viewportHeight pixels high (its angular size, as if straight ahead); +infinity when
// the eye is inside it.
float onScreenRadius(const glm::vec3& centre, float radius, const glm::mat4& view, const glm::mat4& projection,
                     int viewportHeight);

// The height of the current GL viewport, in pixels.
int viewportHeight();

// Segments around a UV sphere (rings from pole to pole: half as many, the same angular step)
// drawn radiusPixels wide: the fewest, in steps of kSphereSegmentStep, whose sagitta
// 1 - cos(pi / segments) is at most kSurfaceErrorFraction and, times radiusPixels, at most
// kOutlineErrorPixels; at most maxSegments.
int sphereSegmentsFor(float radiusPixels, int maxSegments);

// One shape at each tessellation sphereSegmentsFor gives, each made and uploaded when first
// drawn: make(segments) builds it with that many segments around (e.g. a UV sphere's).
class MeshLevels {
public:
    using Make = std::function<MeshData(int segments)>;
    MeshLevels(int maxSegments, Make make) : maxSegments_(maxSegments), make_(std::move(make)) {}
    // The mesh for a shape radiusPixels wide on the screen (onScreenRadius of its bounding sphere).
    const GpuMesh& forRadius(float radiusPixels) const { return levelFor(radiusPixels).whole(); }
    // The same, to be drawn with only its triangles in view (CulledMesh::visibleThrough).
    const CulledMesh& levelFor(float radiusPixels) const;
    // The level of exactly `segments` (a shape tessellated by another rule).
    const CulledMesh& withSegments(int segments) const;

private:
    int maxSegments_;
    Make make_;
    mutable std::map<int, CulledMesh> bySegments_;
};

// Unit spheres: makeUVSphere(1, segments, segments / 2).
MeshLevels unitSphereLevels(int maxSegments);

}  // namespace sandbox::scene
