#pragma once
// Lab 05's draws: a textured mesh from a camera, a mesh laid out in texture space, and the
// outline of a triangle over either (GL's line mode).
#include <glm/glm.hpp>

#include "camera/camera.h"
#include "geometry/gpu_mesh.h"
#include "scene/panels.h"
#include "shader/program.h"
#include "texture/texture.h"

namespace texture_mapping {

// perspective.frag's uUvSource: where the floor's uv comes from.
enum class UvSource : int { Affine = 0, Yours = 1, Smooth = 2 };

// The texture unit the textured programs read uAlbedo from.
inline constexpr int kAlbedoUnit = 0;
// Points uAlbedo at kAlbedoUnit, where the program reads it (a starter may not).
void setAlbedo(const sandbox::Program& program);

// Uses `program` (made from textured.vert) and sets its camera for `panel` and its model
// matrix (object -> world).
void placeCamera(const sandbox::Program& program, const sandbox::OrbitCamera& camera,
                 const sandbox::scene::Panel& panel, const glm::mat4& model);
// `mesh` seen by `camera` in `panel` (placeCamera), e.g. with unlit_textured.frag: the
// texture's colour.
void drawTextured(const sandbox::Program& program, const sandbox::OrbitCamera& camera,
                  const sandbox::scene::Panel& panel, const sandbox::GpuMesh& mesh, const glm::mat4& model);
// The edges of `mesh` in `colour`, drawn as lines over what is there (pulled towards the
// camera so the surface underneath does not hide them) with a program that ends in unlit.frag,
// its vertex shader's uniforms already set (placeCamera for textured.vert).
void drawOutline(const sandbox::Program& program, const sandbox::GpuMesh& mesh, const glm::vec3& colour);
// drawOutline, over the mesh filled with `colour` at kHighlightOpacity: a triangle that stands
// out on any picture.
void drawHighlight(const sandbox::Program& program, const sandbox::GpuMesh& mesh, const glm::vec3& colour);
// `mesh` in texture space over the whole viewport, with a program made from
// texture_space.vert: unlit_textured.frag, the student's bilinear() when byHand.
void drawFlat(const sandbox::Program& program, const sandbox::GpuMesh& mesh, bool byHand);
// The spaces view's texture-space panel: `texture` at its own aspect in `panel`, bound to the
// albedo unit and drawn on `square` with `flat` (drawFlat), and over it `mesh`'s triangles where
// their uvs put them in kLayoutColour, `outlined` highlighted in kOutlineColour (scene.h), with
// `outline` (texture_space.vert + unlit.frag).
void drawTextureSpace(const sandbox::Program& flat, const sandbox::Program& outline, const sandbox::Texture2D& texture,
                      const sandbox::GpuMesh& square, const sandbox::GpuMesh& mesh, const sandbox::GpuMesh& outlined,
                      const sandbox::scene::Panel& panel);
// The perspective view's floor seen by `camera` in `panel` with `program` (perspective.vert and
// .frag), its uv from `source`, shown as colours when showUv; the texture on the albedo unit.
void drawFloor(const sandbox::Program& program, const sandbox::GpuMesh& floor, const sandbox::OrbitCamera& camera,
               const sandbox::scene::Panel& panel, UvSource source, bool showUv);

}  // namespace texture_mapping
