#pragma once
// The GPU meshes of the shapes in scene/shapes.h: each draw sets the model matrix and the
// normal matrix (uModel, uNormalMatrix of shaders/common/world.vert) and draws.
#include "geometry/gpu_mesh.h"
#include "scene/shapes.h"
#include "scene/tessellation.h"

namespace sandbox {
class Program;
}

namespace sandbox::scene {

// Sets uModel and uNormalMatrix (the latter skipped where the program does not read it, as
// an unlit shader does not).
void setModel(const Program& program, const glm::mat4& model);

class ShapeMeshes {
public:
    ShapeMeshes();  // uploads a unit quad; needs a current GL context

    // The sphere tessellated for its size in the current viewport, seen through view and
    // projection (those of the draw: scene/camera_uniforms.h).
    void draw(const Program& program, const Sphere& sphere, const glm::mat4& view, const glm::mat4& projection) const;
    void draw(const Program& program, const Quad& quad) const;

private:
    MeshLevels unitSpheres_ = unitSphereLevels(kSphereSegments);  // radius 1 at the origin
    GpuMesh unitQuad_;                                             // 1 x 1 in y = 0, facing +y
};

}  // namespace sandbox::scene
