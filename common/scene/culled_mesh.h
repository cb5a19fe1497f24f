#pragma once
// A fine mesh drawn with only the triangles that can show. llvmpipe shades every vertex and
// clips or culls every triangle it is handed on the thread that draws, before any pixel is
// shaded: a fine sphere seen from close by, most of it outside the view, or from afar, half of
// it facing away, costs that for nothing. Left out are only triangles that GL would not draw
// anyway, each decided with a margin (below) so that the GPU's rounding cannot draw one that
// was left out; the rest keep their order, so the picture is the same.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "geometry/gpu_mesh.h"
#include "geometry/mesh.h"

namespace sandbox::scene {

// llvmpipe snaps window positions to 1/256 pixel: a back face is left out only when moving its
// corners twice that far (each way) cannot turn it to face the eye.
inline constexpr double kSnapMarginPixels = 2.0 / 256.0;
// A vertex is outside a plane of the view volume only when it is beyond it by this share of its
// clip coordinates' size, far more than float rounding moves it.
inline constexpr double kClipMarginFraction = 1.0e-5;

// The indices of the triangles of `mesh` that GL could draw through clipFromObject
// (projection * view * model) into a viewport of viewportPixels: all but those whose three
// corners are outside one plane of the view volume and, of a closed mesh (GpuMesh culls its
// back faces; GL's default counter-clockwise front faces), those facing away from the eye.
std::vector<uint32_t> visibleTriangles(const MeshData& mesh, const glm::mat4& clipFromObject, glm::ivec2 viewportPixels);

class CulledMesh {
public:
    explicit CulledMesh(MeshData mesh);

    const MeshData& data() const { return data_; }
    // The uploaded vertices, with whichever triangles the last view left: for
    // GpuMesh::drawPoints, which draws every vertex and no triangle.
    const GpuMesh& vertices() const { return gpu_; }
    // The mesh with all its triangles.
    const GpuMesh& whole() const;
    // The mesh with visibleTriangles() for this view only, found again only when the view
    // changed since the last call.
    const GpuMesh& visibleThrough(const glm::mat4& clipFromObject, glm::ivec2 viewportPixels) const;

private:
    struct View {
        glm::mat4 clipFromObject;
        glm::ivec2 viewportPixels;
        bool operator==(const View& other) const {
            return clipFromObject == other.clipFromObject && viewportPixels == other.viewportPixels;
        }
    };
    MeshData data_;
    mutable GpuMesh gpu_;
    mutable std::optional<View> culledFor_;  // what gpu_'s triangles are; none: all of them
};

}  // namespace sandbox::scene
