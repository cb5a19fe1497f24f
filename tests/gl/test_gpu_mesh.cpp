// GpuMesh uploads (common/geometry/gpu_mesh.h) under a headless context.
#include <stdexcept>
#include <utility>

#include "geometry/gpu_mesh.h"
#include "geometry/mesh.h"
#include "gl_fixture.h"

namespace {

using GpuMeshTest = sandbox::testing::GLTest;

TEST_F(GpuMeshTest, UploadsASphere) {
    const sandbox::MeshData sphere = sandbox::makeUVSphere(1.0f, 24, 12);
    while (glGetError() != GL_NO_ERROR) {}  // start from a clean error state
    const sandbox::GpuMesh mesh(sphere);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(mesh.indexCount(), sphere.indices.size());
    EXPECT_EQ(mesh.indexCount(), 3 * sphere.triangleCount());
}

TEST_F(GpuMeshTest, UploadsPositionsOnly) {
    sandbox::MeshData positionsOnly = sandbox::makeCube(1.0f);
    positionsOnly.normals.clear();
    positionsOnly.uvs.clear();
    positionsOnly.tangents.clear();
    const sandbox::GpuMesh mesh(positionsOnly);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    // The upload leaves no vertex array bound, so later GL code starts from a known state.
    GLint boundVertexArray = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &boundVertexArray);
    EXPECT_EQ(boundVertexArray, 0);
    EXPECT_EQ(mesh.indexCount(), 36u);
}

TEST_F(GpuMeshTest, MovesOwnership) {
    sandbox::GpuMesh first(sandbox::makePlane(1.0f, 1.0f, 2, 2));
    const size_t count = first.indexCount();
    sandbox::GpuMesh second(std::move(first));
    EXPECT_EQ(second.indexCount(), count);
    EXPECT_EQ(first.indexCount(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty
    first = std::move(second);
    EXPECT_EQ(first.indexCount(), count);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GpuMeshTest, RejectsAnInconsistentMesh) {
    sandbox::MeshData broken = sandbox::makeCube(1.0f);
    broken.indices.push_back(0);  // no longer whole triangles
    EXPECT_THROW(sandbox::GpuMesh{broken}, std::invalid_argument);
}

}  // namespace
