#include "lab_inputs.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/paths.h"
#include "scene/user_model.h"
#include "scene.h"
#include "texture/procedural.h"

namespace texture_mapping {
namespace {

using sandbox::scene::kSphere;

// A square in texture space: drawn with texture_space.vert it fills the viewport, uv 0..1.
sandbox::MeshData makeTextureSquare() {
    sandbox::MeshData m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

sandbox::MeshData sphere(const Tessellation& t) { return sandbox::makeUVSphere(kSphere.radius, t.segments, t.rings); }

// The triangle of `mesh` whose corners' mean uv is nearest `uv`, alone.
sandbox::MeshData triangleNear(const sandbox::MeshData& mesh, glm::vec2 uv) {
    size_t t = 0;
    float best = INFINITY;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::vec2 mean =
            (mesh.uvs[mesh.indices[i]] + mesh.uvs[mesh.indices[i + 1]] + mesh.uvs[mesh.indices[i + 2]]) / 3.0f;
        if (glm::distance(mean, uv) < best) best = glm::distance(mean, uv), t = i / 3;
    }
    sandbox::MeshData one;
    for (int corner = 0; corner < 3; ++corner) {
        const uint32_t v = mesh.indices.at(size_t(3 * t + corner));
        one.positions.push_back(mesh.positions[v]);
        one.normals.push_back(mesh.normals[v]);
        one.uvs.push_back(mesh.uvs[v]);
        one.indices.push_back(uint32_t(corner));
    }
    return one;
}

sandbox::Texture2D checkerTexture() {
    return sandbox::Texture2D(sandbox::makeChecker(kCheckerSize, kCheckerSquares, kCheckerLight, kCheckerDark));
}

sandbox::Texture2D earthTexture() {
    if (!sandbox::fileExists(kEarthTexture))
        throw sandbox::FileError(std::string(kEarthTexture) +
                                 ": not found; it comes with Debian's xplanet-images "
                                 "(scripts/install-deps, or: apt-get install xplanet-images)");
    return sandbox::Texture2D::fromFile(kEarthTexture);
}

}  // namespace

void declareInputParams(sandbox::Params& params) {
    params.declare(kModelParam, std::string(kDefaultModel), "textured: the OBJ file (with uvs and normals) on the right");
    params.declare(kTextureParam, std::string(), "textured: the image on the model (any file stb reads; empty: a checkerboard)");
    params.declare(kUvColoursParam, false, "perspective: show uv as a colour (red u, green v) instead of the texture");
}

sandbox::MeshData makeFloor(glm::vec2 tiles) {
    sandbox::MeshData m;
    for (const glm::vec3& corner : kFloorCorners) {
        m.positions.push_back(corner);
        m.normals.emplace_back(0.0f, 1.0f, 0.0f);
        m.uvs.push_back(floorUv(corner) / kFloorTiles * tiles);
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

LabInputs::LabInputs(const sandbox::Params& params)
    : bakeSphere(sphere(kBakeTessellation)),
      modelData(sandbox::scene::loadTexturedModel(params.getString(kModelParam))),
      spacesSphere(sphere(kSpacesTessellation)),
      outlinedTriangle(triangleNear(sphere(kSpacesTessellation), kOutlinedUv)),
      texturedSphere(sphere(kTexturedTessellation)),
      model(modelData),
      floor(makeFloor(kFloorTiles)),
      fineFloor(makeFloor(kFineFloorTiles * kFloorTiles / kFloorTiles.x)),
      textureSquare(makeTextureSquare()),
      bakeSphereGpu(bakeSphere),
      earthModel(glm::rotate(glm::mat4(1.0f), glm::radians(kEarthYawDegrees), glm::vec3(0.0f, 1.0f, 0.0f))),
      modelFit(sandbox::scene::fitModel(modelData, kModelFitRadius)),
      earth(earthTexture()),
      checker(checkerTexture()),
      modelTexture(params.getString(kTextureParam).empty()
                       ? checkerTexture()
                       : sandbox::Texture2D::fromFile(sandbox::scene::resolveUserFile(params.getString(kTextureParam)))),
      magnified(makeMagnifiedGlyph(),
                {sandbox::TextureWrap::Repeat, sandbox::TextureFilter::Nearest}),
      fineChecker(sandbox::makeChecker(kFineCheckerSize, kFineCheckerSquares, kCheckerLight, kCheckerDark)),
      mipColours(sandbox::Texture2D::fromMipLevels(sandbox::makeMipLevelColours(kMipLevelsSize))),
      nearest(sandbox::TextureFilter::Nearest),
      bilinear(sandbox::TextureFilter::Linear),
      trilinear(sandbox::TextureFilter::LinearMipmap),
      filtering{{{&magnified, &nearest, false},
                 {&magnified, &nearest, true},
                 {&magnified, &bilinear, false},
                 {&fineChecker, &bilinear, false},
                 {&fineChecker, &trilinear, false},
                 {&mipColours, &trilinear, false}}} {}

}  // namespace texture_mapping
