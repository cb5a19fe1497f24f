#pragma once
// Lab 04's own meshes, built from the constants of scene.h (header-only, so that the grader
// builds exactly the same ones). Object space = world space here: every model matrix of
// lab 04 is the identity (sandbox::scene::kSphere is the unit sphere at the origin).
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "geometry/mesh.h"

namespace shading_frequency {

// A longitude/latitude sphere whose vertices are SHARED by all the triangles that meet there:
// no seam column, one vertex per pole (unlike sandbox::makeUVSphere, which duplicates both
// for its uvs). Positions and indices only, no normals: the mesh that computeVertexNormals
// gets. The layout:
//   vertex 0                      the south pole (0, -radius, 0)
//   vertex 1 + (row-1)*segments + column, row = 1 .. rings-1 (south to north), column =
//                                 0 .. segments-1: polar angle phi = pi (1 - row / rings),
//                                 longitude theta = 2 pi column / segments, at
//                                 radius * (sin phi cos theta, cos phi, -sin phi sin theta)
//   vertex 1 + (rings-1)*segments the north pole (0, radius, 0)
// Cells are split as in makeUVSphere, counter-clockwise seen from outside: for row 0 .. rings-1
// and column c, with c' = (c + 1) mod segments, the triangles (row, c), (row, c'), (row+1, c')
// and (row, c), (row+1, c'), (row+1, c), the one that collapses at a pole left out.
// Vertices: 2 + segments * (rings - 1). Triangles: 2 * segments * (rings - 1).
inline sandbox::MeshData makeSharedSphere(float radius, int segments, int rings) {
    sandbox::MeshData mesh;
    const auto at = [&](int row, int column) -> std::uint32_t {
        if (row == 0) return 0;
        if (row == rings) return std::uint32_t(1 + (rings - 1) * segments);
        return std::uint32_t(1 + (row - 1) * segments + (column % segments));
    };
    mesh.positions.push_back({0.0f, -radius, 0.0f});
    for (int row = 1; row < rings; ++row) {
        const float phi = glm::pi<float>() * (1.0f - float(row) / float(rings));
        for (int column = 0; column < segments; ++column) {
            const float theta = glm::two_pi<float>() * float(column) / float(segments);
            mesh.positions.push_back(radius * glm::vec3(std::sin(phi) * std::cos(theta), std::cos(phi),
                                                        -std::sin(phi) * std::sin(theta)));
        }
    }
    mesh.positions.push_back({0.0f, radius, 0.0f});
    for (int row = 0; row < rings; ++row) {
        for (int column = 0; column < segments; ++column) {
            const std::uint32_t lowerLeft = at(row, column), lowerRight = at(row, column + 1);
            const std::uint32_t upperLeft = at(row + 1, column), upperRight = at(row + 1, column + 1);
            if (row > 0) mesh.indices.insert(mesh.indices.end(), {lowerLeft, lowerRight, upperRight});
            if (row + 1 < rings) mesh.indices.insert(mesh.indices.end(), {lowerLeft, upperRight, upperLeft});
        }
    }
    return mesh;
}

// The unit normal of a sphere centred at the origin, at `position`: the analytic normal
// ("从基础几何体获取顶点法线的最佳方式"). (0, 0, 0) at the centre, which has none.
inline glm::vec3 analyticSphereNormal(const glm::vec3& position) {
    const float length = glm::length(position);
    return length > 0.0f ? position / length : glm::vec3(0.0f);
}

}  // namespace shading_frequency
