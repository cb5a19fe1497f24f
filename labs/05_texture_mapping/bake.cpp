#include "bake.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gl/gl.h"
#include "scene/optional_uniform.h"
#include "scene/sphere_scene.h"

namespace texture_mapping {
namespace {

bool inside(const glm::vec3& w) {
    return std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z) && w.x >= 0.0f && w.y >= 0.0f &&
           w.z >= 0.0f;
}

}  // namespace

TexelSurface rasteriseInTextureSpace(const sandbox::MeshData& mesh, int width, int height,
                                     const BarycentricFunctions& functions) {
    if (mesh.uvs.empty() || mesh.normals.empty())
        throw std::invalid_argument("rasteriseInTextureSpace: the mesh needs uvs and normals");
    TexelSurface s;
    s.width = width;
    s.height = height;
    const size_t count = size_t(width) * size_t(height);
    s.positions.assign(count, glm::vec3(0.0f));
    s.normals.assign(count, glm::vec3(0.0f));
    s.covered.assign(count, 0);
    const glm::vec2 size(width, height);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
        // The corners in texels: texel (x, y) has its centre at (x + 0.5, y + 0.5).
        const glm::vec2 a = mesh.uvs[i] * size, b = mesh.uvs[j] * size, c = mesh.uvs[k] * size;
        const glm::vec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
        const int x0 = std::max(0, int(std::floor(lo.x))), x1 = std::min(width - 1, int(std::ceil(hi.x)));
        const int y0 = std::max(0, int(std::floor(lo.y))), y1 = std::min(height - 1, int(std::ceil(hi.y)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const size_t texel = size_t(y) * size_t(width) + size_t(x);
                if (s.covered[texel]) continue;
                const glm::vec3 w = functions.barycentric(glm::vec2(x + 0.5f, y + 0.5f), a, b, c);
                if (!inside(w)) continue;
                const glm::vec3 n = functions.interpolate(w, mesh.normals[i], mesh.normals[j], mesh.normals[k]);
                const float length = glm::length(n);
                s.positions[texel] = functions.interpolate(w, mesh.positions[i], mesh.positions[j], mesh.positions[k]);
                s.normals[texel] = std::isfinite(length) && length > 0.0f ? n / length : glm::vec3(0.0f);
                s.covered[texel] = 1;
            }
    }
    return s;
}

void padUncovered(TexelSurface& s, int rounds) {
    const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
    for (int round = 0; round < rounds; ++round) {
        const std::vector<std::uint8_t> before = s.covered;
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x) {
                const size_t texel = size_t(y) * size_t(s.width) + size_t(x);
                if (before[texel]) continue;
                for (int d = 0; d < 4; ++d) {
                    const int nx = x + dx[d], ny = y + dy[d];
                    if (nx < 0 || ny < 0 || nx >= s.width || ny >= s.height) continue;
                    const size_t from = size_t(ny) * size_t(s.width) + size_t(nx);
                    if (!before[from]) continue;
                    s.positions[texel] = s.positions[from];
                    s.normals[texel] = s.normals[from];
                    s.covered[texel] = 1;
                    break;
                }
            }
    }
}

sandbox::MeshData texelPoints(const TexelSurface& s) {
    sandbox::MeshData points;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const size_t texel = size_t(y) * size_t(s.width) + size_t(x);
            if (!s.covered[texel]) continue;
            points.positions.push_back(s.positions[texel]);
            points.normals.push_back(s.normals[texel]);
            points.uvs.emplace_back((x + 0.5f) / float(s.width), (y + 0.5f) / float(s.height));
        }
    return points;
}

TextureBake::TextureBake(const sandbox::Program& program, const sandbox::MeshData& mesh, int width, int height,
                         int paddingTexels, const BarycentricFunctions& functions)
    : program_(program),
      points_([&] {
          TexelSurface surface = rasteriseInTextureSpace(mesh, width, height, functions);
          padUncovered(surface, paddingTexels);
          return texelPoints(surface);
      }()),
      target_(width, height, sandbox::ColorFormat::RGBA8, sandbox::DepthAttachment::None) {}

void TextureBake::shade(const sandbox::App& app, const sandbox::scene::Lighting& lighting, const glm::vec3& eye) {
    if (shadedWith_ == program_.buildSerial()) return;
    shadedWith_ = program_.buildSerial();
    target_.bind();
    glDisable(GL_DEPTH_TEST);
    const glm::vec3& clear = sandbox::scene::kClearColour;
    glClearColor(clear.r, clear.g, clear.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    program_.use();
    sandbox::scene::setLighting(program_, lighting);
    sandbox::scene::setIfUsed(program_, "uEye", eye);
    points_.drawPoints();
    glEnable(GL_DEPTH_TEST);
    app.bindScreen();
}

}  // namespace texture_mapping
