#pragma once
// What lab 07's views draw: its parameters, the height map and the normal map, and the
// meshes with tangents from computeTangents (the student's C++, or the reference with
// --solution), made once per setup (scene.h says where each is used). A model, texture or
// normal map the user named that cannot be loaded fails with a message naming the file.
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "app/params.h"
#include "camera/camera.h"
#include "geometry/gpu_mesh.h"
#include "scene/culled_mesh.h"
#include "scene/panels.h"
#include "scene/tessellation.h"
#include "texture/texture.h"

namespace bump_mapping {

// --set parameters besides the lighting ones.
inline constexpr const char* kModelParam = "model";
inline constexpr const char* kTextureParam = "texture";
inline constexpr const char* kNormalMapParam = "normal_map";
void declareInputParams(sandbox::Params& params);

using TangentsFunction = std::function<std::vector<glm::vec4>(
    const std::vector<glm::vec3>&, const std::vector<glm::vec3>&, const std::vector<glm::vec2>&,
    const std::vector<std::uint32_t>&)>;
// The student's computeTangents (tangents.cpp), or with `solution` or where it is not linked
// (the grader builds the student's C++ on its own) the reference.
TangentsFunction tangentsFunction(bool solution);
// Makes the tangent-space normal map of a height map (the lab's bake, bump_draw.h).
using NormalMapBake = std::function<sandbox::Texture2D(const sandbox::Texture2D& height)>;

// `mesh` with its tangents replaced by tangents(...) of its positions, normals, uvs and
// triangles. Throws sandbox::Error (exit 1, naming tangents.cpp) when tangents() returns another
// count than one per vertex.
sandbox::MeshData withTangents(sandbox::MeshData mesh, const TangentsFunction& tangents);
// The tangent frame of every vertex as coloured lines (scene.h's tangent_frame), for
// GpuMesh::drawLines with frame.vert: positions and, in the normals' slot, the colours. At
// most `maxFrames` vertices get one, evenly spread over the vertex list.
sandbox::MeshData frameLines(const sandbox::MeshData& mesh, float length, size_t maxFrames);

// A model of the user's (--set model), its frames drawn at most kMaxModelFrames vertices.
struct UserModel {
    sandbox::GpuMesh mesh, frames;
    glm::mat4 fit;
};

struct BumpInputs {
    BumpInputs(const sandbox::Params& params, const TangentsFunction& tangents, const NormalMapBake& bake);
    BumpInputs(const BumpInputs&) = delete;
    BumpInputs& operator=(const BumpInputs&) = delete;

    sandbox::MeshData wallData, frameSphereData;  // with tangents, for their frames too
    sandbox::Texture2D height, white;
    // normal_map's textures: the user's files (--set texture, normal_map), else white and the
    // normal map baked from the height map.
    sandbox::Texture2D albedo, normalMap;
    bool userAlbedo, userNormalMap;
    sandbox::GpuMesh wall, smallSphere, frameSphere, wallFrames, sphereFrames;
    std::optional<UserModel> model;

    // The bumped sphere tessellated for its size in the panel (its viewport set), with the
    // tangents of `tangents`, with only its triangles in view (model: the identity).
    const sandbox::GpuMesh& sphereFor(const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel) const;
    // The sphere that displacement moves, tessellated for its size in the panel (its viewport
    // set; displacedSegmentsFor in scene.h), with the tangents of `tangents`; its vertices are
    // what counts (BumpDraw::displaced moves them and culls the moved mesh).
    const sandbox::scene::CulledMesh& displacedSphereFor(const sandbox::OrbitCamera& camera,
                                                         const sandbox::scene::Panel& panel) const;

private:
    float sphereRadiusPixels(const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel) const;
    sandbox::scene::MeshLevels spheres_;  // by segments, bumped and displaced alike
};

}  // namespace bump_mapping
