#include "geometry/gpu_mesh.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sandbox {

namespace {

template <typename Vec>
GLsizeiptr byteSize(const std::vector<Vec>& values) {
    return static_cast<GLsizeiptr>(values.size() * sizeof(Vec));
}

// Copies one attribute array into the bound GL_ARRAY_BUFFER at `offset` and points `location`
// at it. The arrays lie one after the other in the buffer (not interleaved), so each is tightly
// packed. An empty array leaves the attribute disabled.
template <typename Vec>
void uploadAttribute(GLuint location, const std::vector<Vec>& values, GLintptr& offset) {
    if (values.empty()) return;
    glBufferSubData(GL_ARRAY_BUFFER, offset, byteSize(values), values.data());
    glVertexAttribPointer(location, Vec::length(), GL_FLOAT, GL_FALSE, sizeof(Vec),
                          reinterpret_cast<const void*>(offset));
    glEnableVertexAttribArray(location);
    offset += byteSize(values);
}

}  // namespace

GpuMesh::GpuMesh(const MeshData& mesh) {
    validateMesh(mesh);
    if (mesh.indices.size() > size_t(std::numeric_limits<GLsizei>::max())) {
        throw std::invalid_argument("GpuMesh: " + std::to_string(mesh.indices.size()) +
                                    " indices are more than one draw call takes");
    }
    indexCount_ = mesh.indices.size();
    vertexCount_ = mesh.vertexCount();
    closed_ = mesh.closed;

    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &vertexBuffer_);
    glGenBuffers(1, &indexBuffer_);
    glBindVertexArray(vertexArray_);

    glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    const GLsizeiptr total =
        byteSize(mesh.positions) + byteSize(mesh.normals) + byteSize(mesh.uvs) + byteSize(mesh.tangents);
    glBufferData(GL_ARRAY_BUFFER, total, nullptr, GL_STATIC_DRAW);
    GLintptr offset = 0;
    uploadAttribute(kAttribPosition, mesh.positions, offset);
    uploadAttribute(kAttribNormal, mesh.normals, offset);
    uploadAttribute(kAttribUv, mesh.uvs, offset);
    uploadAttribute(kAttribTangent, mesh.tangents, offset);

    // The element buffer binding is part of the VAO's state, so it is bound while the VAO is.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, byteSize(mesh.indices), mesh.indices.data(), GL_STATIC_DRAW);

    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

GpuMesh::~GpuMesh() { release(); }

void GpuMesh::setIndices(const std::vector<uint32_t>& indices) {
    if (indices.size() % 3 != 0)
        throw std::invalid_argument("GpuMesh::setIndices: " + std::to_string(indices.size()) + " indices are not whole triangles");
    for (const uint32_t i : indices)
        if (i >= vertexCount_)
            throw std::invalid_argument("GpuMesh::setIndices: index " + std::to_string(i) + " of " +
                                        std::to_string(vertexCount_) + " vertices");
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, byteSize(indices), indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    indexCount_ = indices.size();
}

// The members start at 0 (owning nothing), so moving is assigning.
GpuMesh::GpuMesh(GpuMesh&& other) noexcept { *this = std::move(other); }

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept {
    if (this != &other) {
        release();
        vertexArray_ = std::exchange(other.vertexArray_, 0);
        vertexBuffer_ = std::exchange(other.vertexBuffer_, 0);
        indexBuffer_ = std::exchange(other.indexBuffer_, 0);
        indexCount_ = std::exchange(other.indexCount_, 0);
        vertexCount_ = std::exchange(other.vertexCount_, 0);
        closed_ = std::exchange(other.closed_, false);
    }
    return *this;
}

void GpuMesh::release() {
    // A moved-from mesh owns nothing and must not touch GL (its context may be gone).
    if (vertexArray_ == 0) return;
    glDeleteVertexArrays(1, &vertexArray_);
    glDeleteBuffers(1, &vertexBuffer_);
    glDeleteBuffers(1, &indexBuffer_);
    vertexArray_ = vertexBuffer_ = indexBuffer_ = 0;
    indexCount_ = 0;
    vertexCount_ = 0;
}

void GpuMesh::drawVertices(GLenum mode) const {
    if (vertexCount_ == 0) return;
    glBindVertexArray(vertexArray_);
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertexCount_));
    glBindVertexArray(0);
}

void GpuMesh::drawPoints() const { drawVertices(GL_POINTS); }
void GpuMesh::drawLines() const { drawVertices(GL_LINES); }

void GpuMesh::draw() const {
    if (indexCount_ == 0) return;  // nothing to draw; VAO 0 would be an error in the core profile
    const bool culling = glIsEnabled(GL_CULL_FACE);
    if (closed_) glEnable(GL_CULL_FACE);
    glBindVertexArray(vertexArray_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indexCount_), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    if (closed_ && !culling) glDisable(GL_CULL_FACE);
}

ScreenTriangle::ScreenTriangle() { glGenVertexArrays(1, &vertexArray_); }

ScreenTriangle::~ScreenTriangle() { glDeleteVertexArrays(1, &vertexArray_); }

void ScreenTriangle::draw() const {
    glBindVertexArray(vertexArray_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace sandbox
