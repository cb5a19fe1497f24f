#pragma once
// Triangle meshes on the CPU, and generators for the shapes the labs use.
//
// Every vector here lives in OBJECT SPACE: right-handed, +y up, the shape centred at the
// origin (the plane lies in y = 0). A lab's model matrix takes them to world space.
//
// Tangent frame convention (what a normal-mapping shader must assume):
//   tangent.xyz  unit, orthogonal to the normal, pointing along +u of the texture
//   bitangent  = tangent.w * cross(normal, tangent.xyz), pointing along +v
//   tangent.w  = +1 or -1; -1 only where the texture is mirrored
// Triangles are counter-clockwise seen from outside (OpenGL's default front face).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace sandbox {

// Vertex attribute locations, fixed project-wide. GpuMesh binds its arrays to them and every
// shader declares the same numbers, e.g. `layout(location = 0) in vec3 aPosition;`.
inline constexpr unsigned int kAttribPosition = 0;  // vec3
inline constexpr unsigned int kAttribNormal = 1;    // vec3
inline constexpr unsigned int kAttribUv = 2;        // vec2
inline constexpr unsigned int kAttribTangent = 3;   // vec4, see the tangent convention above

// One array per attribute, all indexed by the same vertex number. normals, uvs and tangents
// are either empty (the mesh has no such attribute) or hold one entry per position.
struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   // unit length, pointing outward
    std::vector<glm::vec2> uvs;       // texture coordinates; in [0,1] for the generators below
    std::vector<glm::vec4> tangents;  // xyz unit tangent (along +u), w = handedness ±1 for the bitangent
    std::vector<uint32_t> indices;    // triangles, counter-clockwise seen from outside
    // A closed surface, seen from outside only: its back faces are always hidden behind its
    // front faces, so GpuMesh culls them (the generators' solids; not a plane, not a file's).
    bool closed = false;

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

// Throws std::invalid_argument if an attribute array has the wrong length, the index count is
// not a multiple of 3 or an index is out of range.
void validateMesh(const MeshData& mesh);

// Generators. All produce positions, unit outward normals and uvs in [0,1], and all but the
// icosphere exact tangents of their parametrisation (a mesh of any other source gets its
// tangents from lab 07's computeTangents, the student's C++); where a
// uv seam or pole needs it, vertices are duplicated so no triangle's uvs wrap around.
// Invalid parameters throw std::invalid_argument naming the parameter and its value.

// Longitude/latitude sphere. segments >= 3 around the y axis (u), rings >= 2 from pole to pole
// (v = 0 at the south pole, 1 at the north pole). The seam column u = 0 / u = 1 is duplicated;
// each pole is one vertex per segment (at the segment's centre u) so every pole triangle has
// its own pole uv and a well-defined tangent.
// Vertices: (segments + 1) * (rings - 1) + 2 * segments. Triangles: 2 * segments * (rings - 1).
MeshData makeUVSphere(float radius, int segments, int rings);

// Icosahedron with every triangle split into four, `subdivisions` times (0..14), points pushed
// onto the sphere. uvs follow the classic icosahedron net (5.5 columns x 3 rows, columns along
// longitude), so vertices on the net's cut edges are duplicated. No tangents.
// Vertices: 1 + 10 * 4^n + 11 * 2^n. Triangles: 20 * 4^n.
MeshData makeIcosphere(float radius, int subdivisions);

// Axis-aligned cube with edge length `size`: 4 vertices per face with the face normal (hard
// edges), each face's uvs covering [0,1]^2. 24 vertices, 12 triangles.
MeshData makeCube(float size);

// Rectangle in y = 0 facing +y: width along x, depth along z, divided into a
// divisionsX x divisionsZ grid (each >= 1). u grows along +x, v along -z.
// Vertices: (divisionsX + 1) * (divisionsZ + 1). Triangles: 2 * divisionsX * divisionsZ.
MeshData makePlane(float width, float depth, int divisionsX, int divisionsZ);

// Ring torus around the y axis: the tube's centre circle has radius majorRadius (which must
// exceed minorRadius, so the surface does not cross itself), the tube radius minorRadius.
// u runs around the y axis (majorSegments >= 3), v around the tube (minorSegments >= 3).
// Vertices: (majorSegments + 1) * (minorSegments + 1). Triangles: 2 * majorSegments * minorSegments.
MeshData makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments);

}  // namespace sandbox
