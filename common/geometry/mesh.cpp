#include "geometry/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <glm/gtc/constants.hpp>

namespace sandbox {

namespace {

// Handedness of every generated tangent frame: the generators lay +v along cross(normal, tangent).
constexpr float kRightHanded = 1.0f;
// The coarsest tessellations that still enclose something (or, for the plane, exist).
constexpr int kMinAroundSegments = 3;  // a closed ring needs three sides
constexpr int kMinSphereRings = 2;     // pole, equator, pole
constexpr int kMinPlaneDivisions = 1;
// Indices are uint32_t, so no mesh may have more vertices than that can address.
constexpr uint64_t kMaxVertexCount = std::numeric_limits<uint32_t>::max();
// The largest subdivision whose vertex count (1 + 10 * 4^n + 11 * 2^n) fits kMaxVertexCount.
constexpr int kMaxIcosphereSubdivisions = 14;

// ---- parameter checks -------------------------------------------------------------------

template <typename T>
[[noreturn]] void invalid(const char* function, const char* name, T value, const std::string& rule) {
    std::ostringstream message;
    message << function << ": " << name << " must be " << rule << ", got " << value;
    throw std::invalid_argument(message.str());
}

void requirePositive(const char* function, const char* name, float value) {
    // Written so that NaN fails too.
    if (!(value > 0.0f && std::isfinite(value))) invalid(function, name, value, "a positive finite number");
}

void requireAtLeast(const char* function, const char* name, int value, int minimum) {
    if (value < minimum) invalid(function, name, value, ">= " + std::to_string(minimum));
}

void requireIndexable(const char* function, uint64_t vertexCount) {
    if (vertexCount > kMaxVertexCount) {
        throw std::invalid_argument(std::string(function) + ": the tessellation needs " +
                                    std::to_string(vertexCount) + " vertices, more than 32-bit indices address");
    }
}

// ---- parametric surfaces ----------------------------------------------------------------

// One point of a parametric surface, in object space.
struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;   // unit, outward
    glm::vec3 tangent;  // unit, along +u
};
using Surface = std::function<SurfacePoint(float u, float v)>;

// Whether the rows v = 0 and v = 1 each collapse to a single point (a sphere's poles).
enum class Poles { None, Both };

// Samples `surface` on a columns x rows grid of cells over u, v in [0,1] with two triangles per
// cell, counter-clockwise in uv. Each surface puts +v along cross(normal, tangent), so
// counter-clockwise in uv is counter-clockwise seen from outside. u = 0 and u = 1 are separate
// vertices, so a closed surface's seam never wraps the uvs inside a triangle.
// A pole row holds one vertex per cell, at the cell's centre u, and the cell keeps only the one
// triangle that does not collapse.
MeshData makeGrid(int columns, int rows, Poles poles, const Surface& surface) {
    const auto isPole = [&](int row) { return poles == Poles::Both && (row == 0 || row == rows); };
    MeshData mesh;
    std::vector<uint32_t> rowStart(rows + 1);
    for (int row = 0; row <= rows; ++row) {
        rowStart[row] = static_cast<uint32_t>(mesh.positions.size());
        const float v = float(row) / float(rows);
        const int count = isPole(row) ? columns : columns + 1;
        const float offset = isPole(row) ? 0.5f : 0.0f;
        for (int column = 0; column < count; ++column) {
            const float u = (float(column) + offset) / float(columns);
            const SurfacePoint point = surface(u, v);
            mesh.positions.push_back(point.position);
            mesh.normals.push_back(point.normal);
            mesh.uvs.push_back({u, v});
            mesh.tangents.push_back(glm::vec4(point.tangent, kRightHanded));
        }
    }
    for (int row = 0; row < rows; ++row) {
        for (int column = 0; column < columns; ++column) {
            // The cell's corners; on a pole row both corners are that cell's pole vertex.
            const uint32_t lowerLeft = rowStart[row] + column;
            const uint32_t lowerRight = isPole(row) ? lowerLeft : lowerLeft + 1;
            const uint32_t upperLeft = rowStart[row + 1] + column;
            const uint32_t upperRight = isPole(row + 1) ? upperLeft : upperLeft + 1;
            if (lowerLeft != lowerRight) mesh.indices.insert(mesh.indices.end(), {lowerLeft, lowerRight, upperRight});
            if (upperLeft != upperRight) mesh.indices.insert(mesh.indices.end(), {lowerLeft, upperRight, upperLeft});
        }
    }
    return mesh;
}

// Unit vector at longitude theta (about +y) and polar angle phi (0 at +y, pi at -y).
// Longitude grows to the right seen from outside, so it is the +u direction of the spheres.
glm::vec3 sphereDirection(float theta, float phi) {
    return {std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)};
}

// Unit direction of growing longitude: horizontal, and defined at the poles too.
glm::vec3 longitudeTangent(float theta) {
    return {-std::sin(theta), 0.0f, -std::cos(theta)};
}

// Appends `part` to `mesh`, shifting its indices past the vertices already there.
void append(MeshData& mesh, const MeshData& part) {
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
    mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
    mesh.uvs.insert(mesh.uvs.end(), part.uvs.begin(), part.uvs.end());
    mesh.tangents.insert(mesh.tangents.end(), part.tangents.begin(), part.tangents.end());
    for (uint32_t index : part.indices) mesh.indices.push_back(base + index);
}

// ---- icosphere --------------------------------------------------------------------------

// The icosahedron's net in uv: 5.5 columns (one per 72 degrees of longitude) by 3 rows.
constexpr float kNetColumns = 5.5f;
constexpr float kNetRows = 3.0f;
constexpr int kNetStrips = 5;  // the net is 5 strips of 4 triangles

// Unit icosahedron unfolded into its net: a pole on +y and on -y and two rings of five vertices
// at latitude +-atan(1/2), the lower ring turned by half a column. In uv:
//   row 3: north pole, one copy per strip (columns 0.5 .. 4.5)
//   row 2: upper ring (columns 0 .. 5; column 5 is column 0 again)
//   row 1: lower ring (columns 0.5 .. 5.5; column 5.5 is column 0.5 again)
//   row 0: south pole, one copy per strip (columns 1 .. 5)
// Columns follow longitude and rows latitude as on the UV sphere, so triangles counter-clockwise
// in uv are counter-clockwise seen from outside.
MeshData makeIcosahedronNet() {
    const float ringPolarAngle = glm::half_pi<float>() - std::atan(0.5f);
    const float radiansPerColumn = glm::two_pi<float>() / float(kNetStrips);
    MeshData mesh;
    const auto addVertex = [&](float column, float row, float polarAngle) {
        mesh.positions.push_back(sphereDirection(column * radiansPerColumn, polarAngle));
        mesh.uvs.push_back({column / kNetColumns, row / kNetRows});
        return static_cast<uint32_t>(mesh.positions.size() - 1);
    };
    std::vector<uint32_t> north, upper, lower, south;
    for (int k = 0; k < kNetStrips; ++k) north.push_back(addVertex(k + 0.5f, 3, 0.0f));
    for (int k = 0; k <= kNetStrips; ++k) upper.push_back(addVertex(float(k), 2, ringPolarAngle));
    for (int k = 0; k <= kNetStrips; ++k) lower.push_back(addVertex(k + 0.5f, 1, glm::pi<float>() - ringPolarAngle));
    for (int k = 0; k < kNetStrips; ++k) south.push_back(addVertex(k + 1.0f, 0, glm::pi<float>()));
    for (int k = 0; k < kNetStrips; ++k) {
        mesh.indices.insert(mesh.indices.end(), {upper[k], upper[k + 1], north[k]});
        mesh.indices.insert(mesh.indices.end(), {upper[k], lower[k], upper[k + 1]});
        mesh.indices.insert(mesh.indices.end(), {lower[k], lower[k + 1], upper[k + 1]});
        mesh.indices.insert(mesh.indices.end(), {lower[k], south[k], lower[k + 1]});
    }
    return mesh;
}

// Splits every triangle into four at its edge midpoints, pushed out onto the unit sphere.
// A midpoint is shared through its edge's two vertex numbers, so an edge the net cuts (two
// different vertex pairs) gets two midpoints, each with the uv of its side.
void subdivide(MeshData& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    const auto midpoint = [&](uint32_t a, uint32_t b) {
        const std::pair<uint32_t, uint32_t> edge = std::minmax(a, b);
        const auto [it, isNew] = midpoints.try_emplace(edge, static_cast<uint32_t>(mesh.positions.size()));
        if (isNew) {
            mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            mesh.uvs.push_back(0.5f * (mesh.uvs[a] + mesh.uvs[b]));
        }
        return it->second;
    };
    std::vector<uint32_t> triangles;
    triangles.swap(mesh.indices);
    for (size_t i = 0; i < triangles.size(); i += 3) {
        const uint32_t a = triangles[i], b = triangles[i + 1], c = triangles[i + 2];
        const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        mesh.indices.insert(mesh.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
}


}  // namespace

void validateMesh(const MeshData& mesh) {
    const size_t n = mesh.vertexCount();
    const auto checkSize = [n](const char* name, size_t size) {
        if (size != 0 && size != n) {
            throw std::invalid_argument(std::string("mesh has ") + std::to_string(size) + " " + name + " for " +
                                        std::to_string(n) + " positions");
        }
    };
    checkSize("normals", mesh.normals.size());
    checkSize("uvs", mesh.uvs.size());
    checkSize("tangents", mesh.tangents.size());
    if (mesh.indices.size() % 3 != 0) {
        throw std::invalid_argument("mesh has " + std::to_string(mesh.indices.size()) +
                                    " indices, not a multiple of 3");
    }
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
        if (mesh.indices[i] >= n) {
            throw std::invalid_argument("mesh index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                                        ", out of range for " + std::to_string(n) + " vertices");
        }
    }
}

MeshData makeUVSphere(float radius, int segments, int rings) {
    requirePositive("makeUVSphere", "radius", radius);
    requireAtLeast("makeUVSphere", "segments", segments, kMinAroundSegments);
    requireAtLeast("makeUVSphere", "rings", rings, kMinSphereRings);
    requireIndexable("makeUVSphere", (uint64_t(segments) + 1) * (uint64_t(rings) - 1) + 2 * uint64_t(segments));
    MeshData mesh = makeGrid(segments, rings, Poles::Both, [radius](float u, float v) {
        const float theta = glm::two_pi<float>() * u;
        const float phi = glm::pi<float>() * (1.0f - v);  // v = 1 at the north pole
        const glm::vec3 direction = sphereDirection(theta, phi);
        return SurfacePoint{radius * direction, direction, longitudeTangent(theta)};
    });
    mesh.closed = true;
    return mesh;
}

MeshData makeIcosphere(float radius, int subdivisions) {
    requirePositive("makeIcosphere", "radius", radius);
    requireAtLeast("makeIcosphere", "subdivisions", subdivisions, 0);
    if (subdivisions > kMaxIcosphereSubdivisions) {
        invalid("makeIcosphere", "subdivisions", subdivisions,
                "<= " + std::to_string(kMaxIcosphereSubdivisions) + " (32-bit indices)");
    }
    MeshData mesh = makeIcosahedronNet();
    for (int i = 0; i < subdivisions; ++i) subdivide(mesh);
    for (glm::vec3& position : mesh.positions) {
        mesh.normals.push_back(position);  // still on the unit sphere
        position *= radius;
    }
    mesh.closed = true;
    return mesh;
}

MeshData makeCube(float size) {
    requirePositive("makeCube", "size", size);
    // Each face's outward normal and +u direction; +v is cross(normal, tangent), so every
    // face is upright seen from outside (the top and bottom faces are read from the front).
    struct Face {
        glm::vec3 normal, tangent;
    };
    const Face faces[] = {
        {{1, 0, 0}, {0, 0, -1}}, {{-1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {1, 0, 0}},
        {{0, -1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}},  {{0, 0, -1}, {-1, 0, 0}},
    };
    const float half = 0.5f * size;
    MeshData mesh;
    for (const Face& face : faces) {
        const glm::vec3 bitangent = glm::cross(face.normal, face.tangent);
        append(mesh, makeGrid(1, 1, Poles::None, [&](float u, float v) {
                   const glm::vec3 onFace = face.normal + (2 * u - 1) * face.tangent + (2 * v - 1) * bitangent;
                   return SurfacePoint{half * onFace, face.normal, face.tangent};
               }));
    }
    mesh.closed = true;
    return mesh;
}

MeshData makePlane(float width, float depth, int divisionsX, int divisionsZ) {
    requirePositive("makePlane", "width", width);
    requirePositive("makePlane", "depth", depth);
    requireAtLeast("makePlane", "divisionsX", divisionsX, kMinPlaneDivisions);
    requireAtLeast("makePlane", "divisionsZ", divisionsZ, kMinPlaneDivisions);
    requireIndexable("makePlane", (uint64_t(divisionsX) + 1) * (uint64_t(divisionsZ) + 1));
    return makeGrid(divisionsX, divisionsZ, Poles::None, [width, depth](float u, float v) {
        // v grows along -z so that +v = cross(+y, +x).
        return SurfacePoint{{(u - 0.5f) * width, 0.0f, (0.5f - v) * depth}, {0, 1, 0}, {1, 0, 0}};
    });
}

MeshData makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments) {
    requirePositive("makeTorus", "minorRadius", minorRadius);
    requirePositive("makeTorus", "majorRadius", majorRadius);
    if (!(majorRadius > minorRadius)) {
        std::ostringstream rule;
        rule << "greater than minorRadius (" << minorRadius << ")";
        invalid("makeTorus", "majorRadius", majorRadius, rule.str());
    }
    requireAtLeast("makeTorus", "majorSegments", majorSegments, kMinAroundSegments);
    requireAtLeast("makeTorus", "minorSegments", minorSegments, kMinAroundSegments);
    requireIndexable("makeTorus", (uint64_t(majorSegments) + 1) * (uint64_t(minorSegments) + 1));
    MeshData mesh = makeGrid(majorSegments, minorSegments, Poles::None, [=](float u, float v) {
        const float theta = glm::two_pi<float>() * u;  // around the y axis
        const float psi = glm::two_pi<float>() * v;    // around the tube, 0 on the outer equator
        const glm::vec3 outward(std::cos(theta), 0.0f, -std::sin(theta));
        const glm::vec3 normal = std::cos(psi) * outward + std::sin(psi) * glm::vec3(0, 1, 0);
        return SurfacePoint{majorRadius * outward + minorRadius * normal, normal, longitudeTangent(theta)};
    });
    mesh.closed = true;
    return mesh;
}

}  // namespace sandbox
