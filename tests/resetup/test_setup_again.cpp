// The window re-runs a lab's setup() when a panel parameter changes (App::setupAgain). Every
// lab must survive that: the same pictures after it, and no GL objects or programs piling up.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "app/app.h"
#include "app/lab_registry.h"
#include "gl_fixture.h"
#include "image/compare.h"

using namespace sandbox;

namespace {

constexpr int kSize = 96;
constexpr int kSetupsAgain = 3;
// Names asked at least: a driver may hand out the lowest free name again (Mesa 25), so a
// name made now is not always above every live one.
constexpr GLuint kNamesAsked = 1 << 14;

// How many GL objects of each kind are alive: every name up to the newest one, and at least
// kNamesAsked, is asked.
struct LiveObjects {
    int textures = 0, buffers = 0, vertexArrays = 0, framebuffers = 0, renderbuffers = 0, programs = 0;
    bool operator==(const LiveObjects& o) const {
        return textures == o.textures && buffers == o.buffers && vertexArrays == o.vertexArrays &&
               framebuffers == o.framebuffers && renderbuffers == o.renderbuffers && programs == o.programs;
    }
};

std::ostream& operator<<(std::ostream& out, const LiveObjects& l) {
    return out << l.textures << " textures, " << l.buffers << " buffers, " << l.vertexArrays << " vertex arrays, "
               << l.framebuffers << " framebuffers, " << l.renderbuffers << " renderbuffers, " << l.programs
               << " programs";
}

int countLive(void (*gen)(GLsizei, GLuint*), void (*del)(GLsizei, const GLuint*), GLboolean (*is)(GLuint)) {
    GLuint newest = 0;
    gen(1, &newest);
    del(1, &newest);
    int live = 0;
    for (GLuint name = 1; name < std::max(newest, kNamesAsked); ++name) live += is(name) ? 1 : 0;
    return live;
}

LiveObjects liveObjects() {
    LiveObjects l;
    l.textures = countLive(glGenTextures, glDeleteTextures, glIsTexture);
    l.buffers = countLive(glGenBuffers, glDeleteBuffers, glIsBuffer);
    l.vertexArrays = countLive(glGenVertexArrays, glDeleteVertexArrays, glIsVertexArray);
    l.framebuffers = countLive(glGenFramebuffers, glDeleteFramebuffers, glIsFramebuffer);
    l.renderbuffers = countLive(glGenRenderbuffers, glDeleteRenderbuffers, glIsRenderbuffer);
    const GLuint newest = glCreateProgram();  // programs and shaders share one name counter
    glDeleteProgram(newest);
    for (GLuint name = 1; name < std::max(newest, kNamesAsked); ++name) l.programs += glIsProgram(name) ? 1 : 0;
    return l;
}

std::vector<Image> renderAll(App& app, Lab& lab) {
    std::vector<Image> images;
    for (const View& view : lab.views()) {
        app.renderFrame(lab, view);
        images.push_back(app.readScreen());
    }
    return images;
}

class SetupAgain : public sandbox::testing::GLTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(SetupAgain, SamePicturesNoObjectsPilingUp) {
    std::unique_ptr<Lab> lab = makeLab(GetParam());
    Options o;
    o.headless = true;
    o.width = o.height = kSize;
    Params params;
    lab->declareParams(params);
    App app(o, sandbox::testing::testContext(), params);
    lab->setup(app);
    const std::vector<Image> first = renderAll(app, *lab);
    const size_t programs = app.programCount();
    app.setupAgain(*lab);  // the first re-run may make what a lab keeps for later (caches)
    renderAll(app, *lab);
    glFinish();
    const LiveObjects before = liveObjects();
    for (int k = 0; k < kSetupsAgain; ++k) {
        app.setupAgain(*lab);
        EXPECT_EQ(app.programCount(), programs) << "setup " << k + 3;
        const std::vector<Image> again = renderAll(app, *lab);
        ASSERT_EQ(again.size(), first.size());
        for (size_t v = 0; v < again.size(); ++v) {
            const CompareResult c = compareImages(first[v], again[v]);
            EXPECT_TRUE(c.passed()) << lab->views()[v].name << " after setup " << k + 3 << ": " << c.badPixels
                                    << " pixels differ, worst by " << c.maxChannelDiff;
        }
    }
    glFinish();
    EXPECT_EQ(liveObjects(), before) << "GL objects alive after " << kSetupsAgain << " more setups";
}

INSTANTIATE_TEST_SUITE_P(EveryLab, SetupAgain, ::testing::ValuesIn(registeredLabs()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return "lab" + info.param; });

}  // namespace
