#include "scene/user_model.h"

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/paths.h"
#include "geometry/obj.h"

namespace sandbox::scene {

std::string resolveUserFile(const std::string& path) {
    if (path.empty() || path[0] == '/' || fileExists(path)) return path;
    return sourceRoot() + "/" + path;
}

MeshData loadTexturedModel(const std::string& path) {
    const std::string file = resolveUserFile(path);
    MeshData mesh = loadObj(file);
    if (mesh.uvs.empty())
        throw FileError(file + ": has no texture coordinates (no 'vt' lines used by its faces); "
                               "texture mapping needs uv at every vertex");
    if (mesh.normals.empty())
        throw FileError(file + ": has no normals (no 'vn' lines used by its faces); export it with normals");
    return mesh;
}

glm::mat4 fitModel(const MeshData& mesh, float radius) {
    glm::vec3 lo(mesh.positions.at(0)), hi(lo);
    for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const float halfDiagonal = glm::length(hi - lo) / 2.0f;
    const float scale = halfDiagonal > 0.0f ? radius / halfDiagonal : 1.0f;
    return glm::scale(glm::mat4(1.0f), glm::vec3(scale)) * glm::translate(glm::mat4(1.0f), -(lo + hi) / 2.0f);
}

}  // namespace sandbox::scene
