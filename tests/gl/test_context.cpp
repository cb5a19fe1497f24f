#include <gtest/gtest.h>

#include "gl_fixture.h"

using namespace sandbox;

TEST(Context, IsTheRequestedHeadlessBackend) {
    Context& c = sandbox::testing::testContext();
    EXPECT_EQ(c.backend(), sandbox::testing::testBackend());
    EXPECT_TRUE(c.headless());
}

TEST(Context, ProvidesGL33Core) {
    sandbox::testing::testContext();
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    GLInfo info = queryGLInfo();
    EXPECT_FALSE(info.renderer.empty());
    EXPECT_GT(info.maxRenderbufferSize, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
