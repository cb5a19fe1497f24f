#pragma once
// Lab 07's draws: a surface shaded flat, bump-mapped, normal-mapped or displaced (surface.glsl
// and the fragment shaders that call the student's bump_mapping.glsl), its tangent frames as
// lines, a texture as a picture, and the bake that turns the height map into a normal map.
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "app/app.h"
#include "camera/camera.h"
#include "geometry/gpu_mesh.h"
#include "scene/culled_mesh.h"
#include "scene/lighting.h"
#include "scene/panels.h"
#include "scene/picture.h"
#include "scene/shape_meshes.h"
#include "texture/texture.h"

namespace bump_mapping {

enum class Surface {
    Flat,          // the interpolated normal (flat.frag)
    Bumped,        // bumpNormal() from the height map (bumped.frag, the lab's lit program)
    NormalMapped,  // decodeNormal() of the normal map (normal_mapped.frag)
};

// How one surface is drawn: with which textures and which strength.
struct Look {
    Surface surface = Surface::Bumped;
    const sandbox::Texture2D* height = nullptr;  // the height map (Bumped, Displaced)
    const sandbox::Texture2D* normalMap = nullptr;  // NormalMapped
    const sandbox::Texture2D* albedo = nullptr;     // kd and ka are multiplied by its colour
    float knScale = 1.0f;       // the strength view's factor on kn (kh kn)
    bool showNormals = false;   // the normals as colours instead of the shading
};

class BumpDraw {
public:
    // `bumped` is the lab's lit program (surface.vert + bumped.frag).
    BumpDraw(sandbox::App& app, const sandbox::Program& bumped, const sandbox::scene::ShapeMeshes& meshes);

    // The tangent-space normal map of `height` (normal_bake.frag, one texel per fragment), with
    // mipmaps, repeating. The screen is bound again afterwards.
    sandbox::Texture2D bakeNormalMap(const sandbox::Texture2D& height) const;
    // Bakes `map` again from `height` when the bake's program was rebuilt since the last bake
    // (hot reload of a saved edit of the student's file), so that the picture follows the edit.
    void refreshNormalMap(sandbox::Texture2D& map, const sandbox::Texture2D& height) const;

    // `mesh` (model: object -> world) as `look` says, seen by `camera` in `panel`.
    void surface(const sandbox::GpuMesh& mesh, const glm::mat4& model, const Look& look,
                 const sandbox::OrbitCamera& camera, const sandbox::scene::Panel& panel,
                 const sandbox::scene::Lighting& lighting) const;
    // `mesh` (world space) with every vertex moved by displacedPosition() at `look`'s strength,
    // shaded as Bumped. The moved vertices are made by displaced.vert when first drawn, and again
    // only when its program was rebuilt or the strength changed; only the triangles that can show
    // are drawn (scene/culled_mesh.h).
    void displaced(const sandbox::scene::CulledMesh& mesh, const Look& look, const sandbox::OrbitCamera& camera,
                   const sandbox::scene::Panel& panel, const sandbox::scene::Lighting& lighting) const;
    // Lines made by frameLines() (bump_inputs.h), over what is drawn.
    void frames(const sandbox::GpuMesh& lines, const glm::mat4& model, const sandbox::OrbitCamera& camera,
                const sandbox::scene::Panel& panel) const;
    // A texture at its own aspect, centred in the panel.
    void picture(const sandbox::Texture2D& texture, const sandbox::scene::Panel& panel) const;

private:
    sandbox::App& app_;
    const sandbox::Program &bumped_, &flat_, &normalMapped_, &displaced_, &frame_, &bake_;
    const sandbox::scene::ShapeMeshes& meshes_;
    sandbox::scene::PictureDraw picture_;
    sandbox::ScreenTriangle screen_;
    mutable std::uint64_t bakedWith_ = 0;  // the bake program's build at the last bake
    // What displaced() drew last: `from` moved by build `movedWith` of the displaced program over `height` at kn.
    struct Moved {
        const sandbox::scene::CulledMesh* from;
        const sandbox::Texture2D* height;
        std::uint64_t movedWith;  // the displaced program's build
        float kn;
        sandbox::scene::CulledMesh mesh;
    };
    mutable std::optional<Moved> moved_;
    const sandbox::scene::CulledMesh& movedMesh(const sandbox::scene::CulledMesh& mesh, const sandbox::Texture2D& height,
                                                float kn) const;
};

}  // namespace bump_mapping
