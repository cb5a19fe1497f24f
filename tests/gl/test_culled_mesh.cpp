// CulledMesh (scene/culled_mesh.h): a fine sphere drawn with only visibleTriangles() gives the
// same pixels as drawn whole, from afar (half of it faces away), close up (most of it outside
// the view), from inside (all of it faces away) and with the eye beside it (corners behind the
// eye); and it does leave triangles out.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "framebuffer/framebuffer.h"
#include "geometry/mesh.h"
#include "gl_fixture.h"
#include "image/image.h"
#include "scene/culled_mesh.h"
#include "shader/program.h"
#include "temp_dir.h"

// A namespace of its own: test programs may compile their files in batches (a unity build),
// where file-local names would meet.
namespace gl_culled_mesh {

using sandbox::scene::CulledMesh;

constexpr int kWidth = 160, kHeight = 90;
constexpr int kSegments = 256, kRings = 128;  // lab 07's fine sphere
constexpr float kFovYDegrees = 40.0f, kNear = 0.1f, kFar = 100.0f;

struct Case {
    const char* name;
    glm::vec3 eye, target;
    double mostKeptShare;  // of the triangles
};
const Case kCases[] = {
    {"afar", {0.3f, 0.8f, 4.0f}, {0.0f, 0.0f, 0.0f}, 0.6},
    {"close to the limb", {-1.0f, 0.0f, 1.3f}, {-1.0f, 0.0f, 0.0f}, 0.3},
    {"inside", {0.0f, 0.2f, 0.3f}, {0.0f, 0.0f, -1.0f}, 0.02},
    {"beside it", {1.05f, 0.0f, 0.0f}, {1.05f, 0.0f, -1.0f}, 0.6},
};

class CulledMeshTest : public sandbox::testing::GLTest {
protected:
    void SetUp() override {
        GLTest::SetUp();
        // Each triangle its own colour (gl_PrimitiveID): a triangle left out or drawn in another
        // order shows as another colour somewhere.
        std::ofstream(dir_ / "clip.vert") << "#version 330 core\nlayout(location = 0) in vec3 aPosition;\n"
                                             "uniform mat4 uClip;\nvoid main() { gl_Position = uClip * vec4(aPosition, 1.0); }\n";
        std::ofstream(dir_ / "id.frag") << "#version 330 core\nout vec4 c;\n"
                                           "void main() { int i = gl_PrimitiveID; c = vec4(ivec3(i, i >> 8, i >> 16) & 255, 255) / 255.0; }\n";
        program_ = sandbox::Program::fromFiles(dir_ / "clip.vert", dir_ / "id.frag");
    }

    sandbox::Image draw(const sandbox::GpuMesh& mesh, const glm::mat4& clip) const {
        const sandbox::Framebuffer target(kWidth, kHeight);
        target.bind();
        glClearColor(0, 0, 0, 0);  // alpha 0: not drawn (triangle 0 is black)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        program_.use();
        program_.set("uClip", clip);
        mesh.draw();
        glDisable(GL_DEPTH_TEST);  // as the other tests of this context expect it
        return target.readColor();
    }

    sandbox::testing::TempDir dir_;
    sandbox::Program program_;
};

// gl_PrimitiveID counts the triangles drawn: a culled draw's ids are of its own list. The
// picture is compared through each pixel's triangle, mapped back to the whole mesh's index.
TEST_F(CulledMeshTest, DrawsTheSamePixelsWithFewerTriangles) {
    sandbox::MeshData sphere = sandbox::makeUVSphere(1.0f, kSegments, kRings);
    ASSERT_TRUE(sphere.closed);
    const CulledMesh culled(sphere);
    const glm::mat4 projection = glm::perspective(glm::radians(kFovYDegrees), float(kWidth) / kHeight, kNear, kFar);
    for (const Case& c : kCases) {
        SCOPED_TRACE(c.name);
        const glm::mat4 clip = projection * glm::lookAt(c.eye, c.target, glm::vec3(0, 1, 0));
        const std::vector<uint32_t> kept = sandbox::scene::visibleTriangles(sphere, clip, {kWidth, kHeight});
        EXPECT_LE(double(kept.size()), c.mostKeptShare * double(sphere.indices.size()));
        // Where each kept triangle was in the whole list.
        std::vector<uint32_t> wholeIndex;
        for (size_t t = 0, w = 0; t < kept.size(); t += 3) {
            while (!std::equal(kept.begin() + long(t), kept.begin() + long(t) + 3, sphere.indices.begin() + long(3 * w))) ++w;
            wholeIndex.push_back(uint32_t(w++));
        }
        const sandbox::Image whole = draw(culled.whole(), clip);
        const sandbox::Image part = draw(culled.visibleThrough(clip, {kWidth, kHeight}), clip);
        EXPECT_EQ(culled.visibleThrough(clip, {kWidth, kHeight}).indexCount(), kept.size());
        int differing = 0, drawnPixels = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const glm::u8vec4 a = whole.at(x, y), b = part.at(x, y);
                const bool drawnWhole = a.a != 0, drawnPart = b.a != 0;
                drawnPixels += drawnWhole;
                const uint32_t idWhole = a.r | a.g << 8 | a.b << 16, idPart = b.r | b.g << 8 | b.b << 16;
                if (drawnWhole != drawnPart || (drawnPart && (idPart >= wholeIndex.size() || wholeIndex[idPart] != idWhole)))
                    ++differing;
            }
        EXPECT_EQ(differing, 0) << "of " << drawnPixels << " pixels drawn";
    }
}

}  // namespace gl_culled_mesh
