#include "scene/shape_meshes.h"

#include "geometry/mesh.h"
#include "scene/optional_uniform.h"
#include "scene/uniform_names.h"

namespace sandbox::scene {
namespace {
constexpr float kUnitSide = 1.0f;
constexpr int kQuadDivisions = 1;  // lighting is per fragment: a flat quad needs no more
}  // namespace

void setModel(const Program& program, const glm::mat4& model) {
    program.set(uniform::kModel, model);
    setIfUsed(program, uniform::kNormalMatrix, normalMatrix(model));
}

ShapeMeshes::ShapeMeshes() : unitQuad_(makePlane(kUnitSide, kUnitSide, kQuadDivisions, kQuadDivisions)) {}

void ShapeMeshes::draw(const Program& program, const Sphere& sphere, const glm::mat4& view,
                       const glm::mat4& projection) const {
    setModel(program, sphere.model());
    unitSpheres_.forRadius(onScreenRadius(sphere.centre, sphere.radius, view, projection, viewportHeight())).draw();
}

void ShapeMeshes::draw(const Program& program, const Quad& quad) const {
    setModel(program, quad.model());
    unitQuad_.draw();
}

}  // namespace sandbox::scene
