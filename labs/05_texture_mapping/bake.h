#pragma once
// The bake view's CPU half (将着色结果绘制到纹理中): every triangle of a mesh rasterised in
// TEXTURE space, texel by texel, with barycentric weights. At each texel centre inside a
// triangle, the world position and normal are interpolated from its corners; the GPU then
// shades each texel once (bake.frag) and the object wears the result as its texture.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "app/app.h"
#include "framebuffer/framebuffer.h"
#include "geometry/gpu_mesh.h"
#include "geometry/mesh.h"
#include "scene/lighting.h"

namespace texture_mapping {

// The student's functions (barycentric.h), or the reference's.
struct BarycentricFunctions {
    glm::vec3 (*barycentric)(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c);
    glm::vec3 (*interpolate)(glm::vec3 weights, glm::vec3 fi, glm::vec3 fj, glm::vec3 fk);
};

// What lies under each texel of a width x height texture (row 0 at the bottom, v = 0).
struct TexelSurface {
    int width = 0, height = 0;
    std::vector<glm::vec3> positions;  // world space (the mesh's object space, model = identity)
    std::vector<glm::vec3> normals;    // world space, unit; (0, 0, 0) where uncovered
    std::vector<std::uint8_t> covered;  // 1: a triangle covers the texel centre (or padding filled it)
};

// Texel (x, y) is covered by the first triangle whose weights at its centre
// ((x + 0.5) / width, (y + 0.5) / height), measured in texels, are all >= 0. Weights that are
// not finite count as outside. The mesh needs uvs and normals.
TexelSurface rasteriseInTextureSpace(const sandbox::MeshData& mesh, int width, int height,
                                     const BarycentricFunctions& functions);

// `rounds` times: every uncovered texel with a covered neighbour (4-neighbourhood, in the
// order left, right, below, above) takes that neighbour's position and normal.
void padUncovered(TexelSurface& surface, int rounds);

// One point per covered texel, for GpuMesh::drawPoints with shaders/05_texture_mapping/
// texture_space.vert: its position and normal, and the texel centre as its uv.
sandbox::MeshData texelPoints(const TexelSurface& surface);

// The whole bake: the mesh rasterised in texture space once (setup), then every covered texel
// shaded once by `program` (texture_space.vert + bake.frag) into a width x height RGBA8
// texture, again only when that program was rebuilt (a shader file reloaded).
class TextureBake {
public:
    TextureBake(const sandbox::Program& program, const sandbox::MeshData& mesh, int width, int height,
                int paddingTexels, const BarycentricFunctions& functions);
    // Blinn-Phong with `lighting`, seen from `eye` (world space); leaves the screen bound.
    void shade(const sandbox::App& app, const sandbox::scene::Lighting& lighting, const glm::vec3& eye);
    GLuint texture() const { return target_.colorTexture(); }

private:
    const sandbox::Program& program_;
    sandbox::GpuMesh points_;
    sandbox::Framebuffer target_;
    std::uint64_t shadedWith_ = 0;  // the build of the program that shaded target_
};

}  // namespace texture_mapping
