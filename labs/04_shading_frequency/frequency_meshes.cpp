#include "frequency_meshes.h"

#include <iostream>
#include <vector>

#include "meshes.h"
#include "vertex_normals.h"

// The lab program links the student's computeVertexNormals (lab_04_shading_frequency_student,
// cmake/Lab.cmake); the grader links this lab without it (it builds the student's C++ on its
// own). Weak, so that both link: where no definition is linked, the reference is used.
[[gnu::weak]] std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                                          const std::vector<std::uint32_t>& indices);

namespace shading_frequency {
namespace {

// The student's vertex normals, or the reference's with `solution` (or where the student's
// are not linked, see above). A result of the wrong size is padded or cut to one normal per
// vertex (with a warning), so that the other views still run.
std::vector<glm::vec3> vertexNormals(bool solution, const sandbox::MeshData& mesh) {
    if (solution || !computeVertexNormals) return referenceComputeVertexNormals(mesh.positions, mesh.indices);
    std::vector<glm::vec3> normals = computeVertexNormals(mesh.positions, mesh.indices);
    if (normals.size() != mesh.positions.size()) {
        std::cerr << "04_shading_frequency: warning: computeVertexNormals returned " << normals.size()
                  << " normals for " << mesh.positions.size() << " vertices (it must return one per vertex)\n";
        normals.resize(mesh.positions.size(), glm::vec3(0.0f));
    }
    return normals;
}

sandbox::MeshData withAveragedNormals(bool solution) {
    sandbox::MeshData mesh = faceVsVertexMesh();
    mesh.normals = vertexNormals(solution, mesh);
    return mesh;
}

sandbox::MeshData withAnalyticNormals() {
    sandbox::MeshData mesh = faceVsVertexMesh();
    for (const glm::vec3& p : mesh.positions) mesh.normals.push_back(analyticSphereNormal(p));
    return mesh;
}

}  // namespace

FrequencyMeshes::FrequencyMeshes(bool solution)
    : averagedSphere(withAveragedNormals(solution)), analyticSphere(withAnalyticNormals()), triangle(highlightTriangle()) {
    std::vector<Tessellation> used(kGridTessellations.begin(), kGridTessellations.end());
    used.insert(used.end(), {kSingleTessellation, kNormalsTessellation});
    for (const Tessellation& t : used)
        if (!spheres_.count({t.segments, t.rings}))
            spheres_.emplace(std::make_pair(t.segments, t.rings), sandbox::makeUVSphere(sandbox::scene::kSphere.radius, t.segments, t.rings));
}

}  // namespace shading_frequency
