#pragma once
// Lab 04's meshes on the GPU, made once per setup from scene.h's constants: the spheres of
// every tessellation its views use, face_vs_vertex's mesh without normals given the student's
// vertex normals (or the reference's) and the analytic ones, and highlight's triangle. Object
// space = world space (every model matrix of lab 04 is the identity).
#include <map>
#include <utility>

#include "geometry/gpu_mesh.h"
#include "scene.h"

namespace shading_frequency {

class FrequencyMeshes {
public:
    // solution: the reference's computeVertexNormals, not the student's.
    explicit FrequencyMeshes(bool solution);

    const sandbox::GpuMesh& sphere(const Tessellation& t) const { return spheres_.at({t.segments, t.rings}); }
    const sandbox::GpuMesh averagedSphere, analyticSphere, triangle;

private:
    std::map<std::pair<int, int>, sandbox::GpuMesh> spheres_;  // makeUVSphere by (segments, rings)
};

}  // namespace shading_frequency
