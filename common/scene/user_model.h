#pragma once
// Files the user names with --set (a model, a texture, a normal map): found from the working
// folder or the project's root, loaded with a message that names the file when they cannot be.
#include <string>

#include <glm/glm.hpp>

#include "geometry/mesh.h"

namespace sandbox::scene {

// `path` as given when it is absolute or exists from the working folder, else below the
// project's root (so "assets/models/vase.obj" works from anywhere).
std::string resolveUserFile(const std::string& path);

// An OBJ file with texture coordinates and normals (resolveUserFile). Throws sandbox::FileError
// naming the file when it cannot be read or parsed, or has no texture coordinates (vt) or no
// normals (vn). No tangents: a lab that needs them computes them.
MeshData loadTexturedModel(const std::string& path);

// The model matrix (object -> world) that puts the mesh's bounding-box centre at the origin and
// makes its half diagonal `radius`.
glm::mat4 fitModel(const MeshData& mesh, float radius);

}  // namespace sandbox::scene
