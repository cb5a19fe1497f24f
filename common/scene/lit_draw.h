#pragma once
// One lit draw: the camera, the lighting and the model matrices of a shape set on a lit
// program (one built from shaders/common/world.vert), then the shape drawn.
#include "camera/camera.h"
#include "scene/lighting.h"
#include "scene/shape_meshes.h"

namespace sandbox::scene {

// The shaders every lit lab program is built from, and the unlit one (e.g. light markers).
inline constexpr const char* kWorldVertexShader = "common/world.vert";
inline constexpr const char* kUnlitFragmentShader = "common/unlit.frag";

// What a lit draw needs besides the shape; `aspect` is the viewport's (Panel::aspect()).
struct LitDraw {
    const Program& program;
    const ShapeMeshes& meshes;
    const OrbitCamera& camera;
    float aspect;
    Lighting lighting;
};

void drawLit(const LitDraw& draw, const Sphere& sphere);
void drawLit(const LitDraw& draw, const Quad& quad);

// An unlit sphere in one colour, e.g. the marker that shows where a light is. `program` is
// built from kWorldVertexShader and kUnlitFragmentShader.
void drawUnlit(const Program& program, const ShapeMeshes& meshes, const OrbitCamera& camera, float aspect,
               const glm::vec3& colour, const Sphere& sphere);

}  // namespace sandbox::scene
