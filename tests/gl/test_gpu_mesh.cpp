// GpuMesh uploads (common/geometry/gpu_mesh.h) under a headless context.
#include <fstream>
#include <stdexcept>
#include <utility>

#include "geometry/gpu_mesh.h"
#include "framebuffer/framebuffer.h"
#include "geometry/mesh.h"
#include "shader/program.h"
#include "gl_fixture.h"
#include "temp_dir.h"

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

TEST_F(GpuMeshTest, DrawsEveryVertexAsOnePoint) {
    // Three points at pixel centres of a 4x1 target, no indices: exactly those pixels are drawn.
    sandbox::MeshData points;
    for (int x : {0, 2, 3}) points.positions.emplace_back((x + 0.5f) / 2.0f - 1.0f, 0.0f, 0.0f);
    const sandbox::GpuMesh mesh(points);
    EXPECT_EQ(mesh.indexCount(), 0u);
    const sandbox::Framebuffer target(4, 1);
    target.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const sandbox::testing::TempDir dir;
    std::ofstream(dir / "points.vert")
        << "#version 330 core\nlayout(location = 0) in vec3 aPosition;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }\n";
    std::ofstream(dir / "white.frag") << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    const sandbox::Program program = sandbox::Program::fromFiles(dir / "points.vert", dir / "white.frag");
    program.use();
    mesh.drawPoints();
    const sandbox::Image drawn = target.readColor();
    for (int x = 0; x < 4; ++x) EXPECT_EQ(drawn.at(x, 0).r, x == 1 ? 0 : 255) << "pixel " << x;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GpuMeshTest, RejectsAnInconsistentMesh) {
    sandbox::MeshData broken = sandbox::makeCube(1.0f);
    broken.indices.push_back(0);  // no longer whole triangles
    EXPECT_THROW(sandbox::GpuMesh{broken}, std::invalid_argument);
}

}  // namespace
