#pragma once
// What lab 05's views draw with: its parameters, meshes, textures and samplers, made once per
// setup (scene.h says where each is used). Loading a model or image the user named fails with
// a message that names the file.
#include <array>
#include <string>

#include <glm/glm.hpp>

#include "app/params.h"
#include "geometry/gpu_mesh.h"
#include "texture/texture.h"

namespace texture_mapping {

// --set parameters besides the lighting ones.
inline constexpr const char* kModelParam = "model";
inline constexpr const char* kTextureParam = "texture";
inline constexpr const char* kUvColoursParam = "uv_colours";
void declareInputParams(sandbox::Params& params);

// The floor of the perspective and filtering views (scene.h), uv reaching `tiles` at the far corner.
sandbox::MeshData makeFloor(glm::vec2 tiles);

// One panel of the filtering view: which texture, seen through which sampler, and whether the
// student's bilinear() filters it instead of GL.
struct Filtering {
    const sandbox::Texture2D* texture;
    const sandbox::Sampler* sampler;
    bool byHand;
};

struct LabInputs {
    explicit LabInputs(const sandbox::Params& params);
    LabInputs(const LabInputs&) = delete;
    LabInputs& operator=(const LabInputs&) = delete;

    sandbox::MeshData bakeSphere, modelData;
    sandbox::GpuMesh spacesSphere, outlinedTriangle, texturedSphere, model, floor, fineFloor, textureSquare,
        bakeSphereGpu;
    glm::mat4 earthModel, modelFit;
    sandbox::Texture2D earth, checker, modelTexture, magnified, fineChecker, mipColours;
    sandbox::Sampler nearest, bilinear, trilinear;
    std::array<Filtering, 6> filtering;
};

}  // namespace texture_mapping
