#include "bump_inputs.h"

#include <algorithm>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "geometry/mesh.h"
#include "scene.h"
#include "scene/camera_uniforms.h"
#include "scene/user_model.h"
#include "tangents.h"
#include "texture/procedural.h"

// The lab program links the student's tangents.cpp; the grader links this lab without it.
// Weak, so that both link: where no definition is linked, the reference is used.
[[gnu::weak]] std::vector<glm::vec4> computeTangents(const std::vector<glm::vec3>& positions,
                                                     const std::vector<glm::vec3>& normals,
                                                     const std::vector<glm::vec2>& uvs,
                                                     const std::vector<std::uint32_t>& indices);

namespace bump_mapping {
namespace {

// Lines start this far above the surface (world units), so that the surface does not hide them.
constexpr float kFrameLift = 0.004f;
const glm::u8vec4 kWhite{255, 255, 255, 255};

// `mesh` with its positions and frames moved by `model` (a rotation and translation).
sandbox::MeshData transformed(sandbox::MeshData mesh, const glm::mat4& model) {
    const glm::mat3 rotation(model);
    for (glm::vec3& p : mesh.positions) p = glm::vec3(model * glm::vec4(p, 1.0f));
    for (glm::vec3& n : mesh.normals) n = rotation * n;
    for (glm::vec4& t : mesh.tangents) t = glm::vec4(rotation * glm::vec3(t), t.w);
    return mesh;
}

// scene.h's wall: two halves in z = 0 facing +z, the right one's u mirrored.
sandbox::MeshData makeWall() {
    const glm::mat4 faceFront = glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), glm::vec3(1, 0, 0));  // +y -> +z
    sandbox::MeshData wall;
    for (const float side : {-1.0f, 1.0f}) {
        sandbox::MeshData half = sandbox::makePlane(kWallSize / 2, kWallSize, kWallDivisions, kWallDivisions);
        for (glm::vec2& uv : half.uvs) uv = glm::vec2(side < 0 ? uv.x : 1.0f - uv.x, uv.y * kWallTiles);
        const glm::mat4 place = glm::translate(glm::mat4(1.0f), glm::vec3(side * kWallSize / 4, 0, 0)) * faceFront;
        half = transformed(half, place);
        const auto base = uint32_t(wall.positions.size());
        wall.positions.insert(wall.positions.end(), half.positions.begin(), half.positions.end());
        wall.normals.insert(wall.normals.end(), half.normals.begin(), half.normals.end());
        wall.uvs.insert(wall.uvs.end(), half.uvs.begin(), half.uvs.end());
        for (const uint32_t i : half.indices) wall.indices.push_back(base + i);
    }
    return wall;
}

// One white texel: kd and ka as they are. Nearest: every filter reads it alike, and llvmpipe
// then skips a mipmapped lookup's level of detail and its eight texel reads per fragment.
sandbox::Texture2D whiteTexture() {
    return sandbox::Texture2D(sandbox::Image(1, 1, kWhite), {sandbox::TextureWrap::Repeat, sandbox::TextureFilter::Nearest});
}

sandbox::MeshData makeSphere(int segments, int rings) {
    sandbox::MeshData sphere = sandbox::makeUVSphere(kSphereRadius, segments, rings);
    for (glm::vec2& uv : sphere.uvs) uv *= kSphereTiles;
    return sphere;
}

// The image file the user named, else the default made by `otherwise`.
template <class Default>
sandbox::Texture2D userImageOr(const std::string& path, Default otherwise) {
    if (path.empty()) return otherwise();
    return sandbox::Texture2D::fromFile(sandbox::scene::resolveUserFile(path));
}

UserModel loadModel(const std::string& path, const TangentsFunction& tangents) {
    const sandbox::MeshData mesh = withTangents(sandbox::scene::loadTexturedModel(path), tangents);
    return {sandbox::GpuMesh(mesh), sandbox::GpuMesh(frameLines(mesh, kFrameLength, kMaxModelFrames)),
            sandbox::scene::fitModel(mesh, kModelFitRadius)};
}

}  // namespace

TangentsFunction tangentsFunction(bool solution) {
    if (solution || !computeTangents) return referenceComputeTangents;
    return computeTangents;
}

void declareInputParams(sandbox::Params& params) {
    params.declare(kModelParam, std::string(), "normal_map, tangent_frame: an OBJ file (with uvs and normals) instead of the sphere");
    params.declare(kTextureParam, std::string(), "normal_map: the colour texture, kd = ka (any file stb reads; empty: white)");
    params.declare(kNormalMapParam, std::string(), "normal_map: a tangent-space normal map file (empty: the one made from the bricks)");
}

sandbox::MeshData withTangents(sandbox::MeshData mesh, const TangentsFunction& tangents) {
    std::vector<glm::vec4> computed = tangents(mesh.positions, mesh.normals, mesh.uvs, mesh.indices);
    if (computed.size() != mesh.positions.size())
        throw sandbox::Error(sandbox::ExitCode::Failure, "labs/07_bump_mapping/tangents.cpp: computeTangents returned " + std::to_string(computed.size()) + " tangents for " +
                             std::to_string(mesh.positions.size()) + " vertices: it must return one per vertex");
    mesh.tangents = std::move(computed);
    return mesh;
}

sandbox::MeshData frameLines(const sandbox::MeshData& mesh, float length, size_t maxFrames) {
    sandbox::MeshData lines;
    const size_t stride = std::max<size_t>(1, (mesh.positions.size() + maxFrames - 1) / maxFrames);
    for (size_t i = 0; i < mesh.positions.size(); i += stride) {
        const glm::vec3 n = mesh.normals[i], t(mesh.tangents[i]);
        const glm::vec3 b = mesh.tangents[i].w * glm::cross(n, t);
        const glm::vec3 start = mesh.positions[i] + kFrameLift * n;
        for (const auto& [axis, colour] : {std::pair{t, kTangentColour}, {b, kBitangentColour}, {n, kNormalColour}}) {
            lines.positions.insert(lines.positions.end(), {start, start + length * axis});
            lines.normals.insert(lines.normals.end(), {colour, colour});
        }
    }
    return lines;
}

BumpInputs::BumpInputs(const sandbox::Params& params, const TangentsFunction& tangents, const NormalMapBake& bake)
    : wallData(withTangents(makeWall(), tangents)),
      frameSphereData(withTangents(makeSphere(kFrameSphereSegments, kFrameSphereRings), tangents)),
      height(sandbox::makeBricksHeight(kHeightMapSize, kBricks)),
      white(whiteTexture()),
      albedo(userImageOr(params.getString(kTextureParam), whiteTexture)),
      normalMap(userImageOr(params.getString(kNormalMapParam), [&] { return bake(height); })),
      userAlbedo(!params.getString(kTextureParam).empty()),
      userNormalMap(!params.getString(kNormalMapParam).empty()),
      wall(wallData),
      smallSphere(withTangents(makeSphere(kSmallSphereSegments, kSmallSphereRings), tangents)),
      frameSphere(frameSphereData),
      wallFrames(frameLines(wallData, kFrameLength, wallData.positions.size())),
      sphereFrames(frameLines(frameSphereData, kFrameLength, frameSphereData.positions.size())),
      spheres_(kFineSphereSegments, [tangents](int segments) { return withTangents(makeSphere(segments, segments / 2), tangents); }) {
    const std::string& modelPath = params.getString(kModelParam);
    if (!modelPath.empty()) model.emplace(loadModel(modelPath, tangents));
}

float BumpInputs::sphereRadiusPixels(const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel) const {
    return sandbox::scene::onScreenRadius(glm::vec3(0.0f), kSphereRadius, camera.view(),
                                          sandbox::scene::fittedProjection(camera.lens(), panel.aspect()),
                                          sandbox::scene::viewportHeight());
}

const sandbox::GpuMesh& BumpInputs::sphereFor(const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel) const {
    const glm::mat4 projection = sandbox::scene::fittedProjection(camera.lens(), panel.aspect());
    return spheres_.levelFor(sphereRadiusPixels(camera, panel)).visibleThrough(projection * camera.view(), {panel.width, panel.height});
}

const sandbox::scene::CulledMesh& BumpInputs::displacedSphereFor(const sandbox::OrbitCamera& camera,
                                                                 const sandbox::scene::Panel& panel) const {
    return spheres_.withSegments(displacedSegmentsFor(sphereRadiusPixels(camera, panel)));
}

}  // namespace bump_mapping
