#pragma once
// A MeshData uploaded to the GPU: one vertex array object with its buffers.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/mesh.h"
#include "gl/gl.h"

namespace sandbox {

// Owns a VAO, a vertex buffer and an index buffer; deletes them when destroyed, so it must
// be created and destroyed while the GL context is current. Move-only: a GL object has one owner.
class GpuMesh {
public:
    // Uploads positions, normals, uvs and tangents to the attribute locations kAttribPosition,
    // kAttribNormal, kAttribUv and kAttribTangent (geometry/mesh.h). An empty array leaves its
    // attribute disabled, so the shader reads the attribute's current value instead.
    // Throws std::invalid_argument for an inconsistent mesh (see validateMesh).
    explicit GpuMesh(const MeshData& mesh);
    ~GpuMesh();

    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&& other) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Draws the triangles with whatever program is in use; a closed mesh's back faces culled
    // (llvmpipe would set up each one, and shade those drawn before the front faces that
    // cover them), the cull state left as it was.
    void draw() const;
    // Draws every vertex as one point, the indices unused (e.g. one point per texel).
    void drawPoints() const;
    // Draws vertices 2k and 2k + 1 as one line each, the indices unused (e.g. tangent frames).
    void drawLines() const;
    size_t indexCount() const { return indexCount_; }
    // Replaces the triangles (e.g. with a subset of them): indices of the vertices uploaded.
    // Throws std::invalid_argument for a count that is not a multiple of 3 or an index out of range.
    void setIndices(const std::vector<uint32_t>& indices);

private:
    void release();
    void drawVertices(GLenum mode) const;

    GLuint vertexArray_ = 0;
    GLuint vertexBuffer_ = 0;
    GLuint indexBuffer_ = 0;
    size_t indexCount_ = 0;
    size_t vertexCount_ = 0;
    bool closed_ = false;  // MeshData::closed
};

// One triangle that covers the whole viewport, its corners made by the vertex shader from
// gl_VertexID (no vertex data): a skybox, a picture in a panel. Owns the empty vertex array
// the core profile needs for any draw.
class ScreenTriangle {
public:
    ScreenTriangle();  // needs a current GL context
    ~ScreenTriangle();
    ScreenTriangle(const ScreenTriangle&) = delete;
    ScreenTriangle& operator=(const ScreenTriangle&) = delete;
    void draw() const;  // three vertices, with whatever program is in use

private:
    GLuint vertexArray_ = 0;
};

}  // namespace sandbox
