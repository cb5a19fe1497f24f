// Program against the real driver: mapped compile errors, link errors, uniforms, hot reload.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "core/paths.h"
#include "gl_fixture.h"
#include "shader/program.h"
#include "temp_dir.h"

namespace sandbox {
namespace {
namespace fs = std::filesystem;

const char* const kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 aPosition;\n"
    "void main() { gl_Position = vec4(aPosition, 1.0); }\n";

const char* const kFragment =
    "#version 330 core\n"
    "out vec4 fragColor;\n"
    "void main() { fragColor = vec4(1.0); }\n";

// Uses every type set() takes, so that none is optimised out.
const char* const kAllUniforms =
    "#version 330 core\n"
    "uniform float uFloat;\n"
    "uniform int uInt;\n"
    "uniform bool uBool;\n"
    "uniform vec2 uVec2;\n"
    "uniform vec3 uVec3;\n"
    "uniform vec4 uVec4;\n"
    "uniform mat3 uMat3;\n"
    "uniform mat4 uMat4;\n"
    "uniform sampler2D uTexture;\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "    vec3 v = uMat3 * uVec3 + vec3(uVec2, uFloat + float(uInt)) + texture(uTexture, uVec2).rgb;\n"
    "    fragColor = uMat4 * uVec4 + vec4(v, uBool ? 1.0 : 0.0);\n"
    "}\n";

// A temporary shader root per test, with the GL context of the fixture.
class ShaderProgramTest : public testing::GLTest {
protected:
    void SetUp() override {
        GLTest::SetUp();
        setShaderRoot(root_.str());
    }
    void TearDown() override { setShaderRoot(""); }

    // Writes root/relative and returns its absolute path.
    std::string write(const std::string& relative, const std::string& text) {
        return root_.write(relative, text);
    }

    // Rewrites a file with a modification time later than any before: saving twice within
    // the file system's time resolution must still count as a change.
    void edit(const std::string& path, const std::string& text) {
        std::ofstream(path) << text;
        bumps_ += 2;
        fs::last_write_time(path, fs::file_time_type::clock::now() + std::chrono::seconds(bumps_));
    }

    testing::TempDir root_;  // per test and process; removed with the fixture
    int bumps_ = 0;
};

std::string buildError(const std::string& vertex, const std::string& fragment) {
    try {
        Program::fromFiles(vertex, fragment);
    } catch (const ShaderError& e) {
        EXPECT_EQ(e.code(), ExitCode::Shader);
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

int count(const std::string& text, const std::string& part) {
    int n = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

TEST_F(ShaderProgramTest, ErrorInAnIncludedFileNamesThatFileAndLine) {
    write("lab/a.vert", kVertex);
    const std::string frag = write("lab/a.frag",
                                   "#version 330 core\n"
                                   "#include \"../lib/noise.glsl\"\n"
                                   "out vec4 fragColor;\n"
                                   "void main() { fragColor = vec4(noise(1.0)); }\n");
    const std::string noise = write("lib/noise.glsl",
                                    "// noise helpers\n"
                                    "\n"
                                    "float noise(float x) {\n"
                                    "    return fract(sin(x) * 43758.5453);\n"
                                    "}\n"
                                    "\n"
                                    "float broken = ;\n");  // line 7
    const std::string error = buildError("lab/a.vert", "lab/a.frag");
    EXPECT_EQ(error.rfind("fragment shader failed to compile (" + frag + "):\n" + noise + ":7: error: ", 0), 0u)
        << error;
}

TEST_F(ShaderProgramTest, SemanticErrorInAnIncludedFileNamesThatFileAndLine) {
    // Mesa reports these with source string 0: the file must come from the line number.
    write("a.vert", kVertex);
    write("a.frag",
          "#version 330 core\n"
          "#include \"lighting.glsl\"\n"
          "out vec4 fragColor;\n"
          "void main() { fragColor = vec4(lambert(vec3(0.0, 0.0, 1.0))); }\n");
    const std::string lighting = write("lighting.glsl",
                                       "uniform vec3 uLightDir;\n"
                                       "float lambert(vec3 n) {\n"
                                       "    return max(dot(n, uLightDirection), 0.0);\n"  // line 3
                                       "}\n");
    const std::string error = buildError("a.vert", "a.frag");
    EXPECT_TRUE(contains(error, "\n" + lighting + ":3: error: `uLightDirection' undeclared")) << error;
}

TEST_F(ShaderProgramTest, ErrorInTheStageFileAfterAnIncludeNamesTheStageLine) {
    write("a.vert", kVertex);
    write("ten_lines.glsl", "\n\n\n\n\n\n\n\nfloat helper() { return 1.0; }\n\n");
    const std::string frag = write("a.frag",
                                   "#version 330 core\n"
                                   "#include \"ten_lines.glsl\"\n"
                                   "out vec4 fragColor;\n"
                                   "void main() {\n"
                                   "    fragColor = vec4(helper());\n"
                                   "    fragColor.x = undeclaredThing;\n"  // line 6
                                   "}\n");
    const std::string error = buildError("a.vert", "a.frag");
    EXPECT_TRUE(contains(error, "\n" + frag + ":6: error: ")) << error;
}

TEST_F(ShaderProgramTest, LineMappingAlsoHoldsForGlsl150) {
    // Before GLSL 3.30 the line after `#line L` is L + 1; the driver follows the version.
    write("a.vert", "#version 150\nin vec3 aPosition;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }\n");
    // Semantic errors, not syntax errors: the compiler goes on and reports both.
    write("lib.glsl", "float lib() { return 1.0; }\n\nfloat broken = undeclaredInLib;\n");  // line 3
    const std::string frag = write("a.frag",
                                   "#version 150\n"
                                   "#include \"lib.glsl\"\n"
                                   "out vec4 fragColor;\n"
                                   "void main() { fragColor = vec4(undeclared); }\n");  // line 4
    const std::string error = buildError("a.vert", "a.frag");
    EXPECT_TRUE(contains(error, (root_ / "lib.glsl") + ":3: error: ")) << error;
    EXPECT_TRUE(contains(error, frag + ":4: error: ")) << error;
}

TEST_F(ShaderProgramTest, ErrorsOfBothStagesAreReportedTogether) {
    const std::string vert = write("a.vert", "#version 330 core\nvoid main() { gl_Position = nope; }\n");
    const std::string frag = write("a.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = nope; }\n");
    const std::string error = buildError("a.vert", "a.frag");
    EXPECT_TRUE(contains(error, "vertex shader failed to compile (" + vert + "):\n" + vert + ":2: error: "))
        << error;
    EXPECT_TRUE(contains(error, "fragment shader failed to compile (" + frag + "):\n" + frag + ":3: error: "))
        << error;
}

TEST_F(ShaderProgramTest, LinkErrorNamesBothStages) {
    const std::string vert = write("a.vert",
                                   "#version 330 core\n"
                                   "out vec4 vColor;\n"
                                   "void main() { vColor = vec4(1.0); gl_Position = vec4(0.0); }\n");
    const std::string frag = write("a.frag",
                                   "#version 330 core\n"
                                   "in vec3 vColor;\n"  // a vec4 in the vertex shader
                                   "out vec4 fragColor;\n"
                                   "void main() { fragColor = vec4(vColor, 1.0); }\n");
    const std::string error = buildError("a.vert", "a.frag");
    EXPECT_EQ(error.rfind("link error (vertex " + vert + ", fragment " + frag + "): ", 0), 0u) << error;
    EXPECT_TRUE(contains(error, "vColor")) << error;
}

TEST_F(ShaderProgramTest, MissingMainIsALinkErrorNamingBothStages) {
    const std::string vert = write("a.vert", kVertex);
    const std::string frag = write("a.frag", "#version 330 core\nout vec4 c;\nvoid notMain() { c = vec4(1.0); }\n");
    const std::string error = buildError("a.vert", "a.frag");
    EXPECT_EQ(error.rfind("link error (vertex " + vert + ", fragment " + frag + "): ", 0), 0u) << error;
}

TEST_F(ShaderProgramTest, MissingFileNamesThePath) {
    write("a.vert", kVertex);
    EXPECT_EQ(buildError("a.vert", "lab/missing.frag"),
              (root_ / "lab/missing.frag") + ": cannot open shader file");
}

TEST_F(ShaderProgramTest, GoodProgramSetsEveryUniformType) {
    write("a.vert", kVertex);
    write("a.frag", kAllUniforms);
    Program program = Program::fromFiles("a.vert", "a.frag");
    ASSERT_NE(program.id(), 0u);
    while (glGetError() != GL_NO_ERROR) {}

    ::testing::internal::CaptureStderr();
    program.set("uFloat", 0.5f);
    program.set("uFloat", 0.25);  // a double literal
    program.set("uInt", 3);
    program.set("uBool", true);
    program.set("uVec2", glm::vec2(1, 2));
    program.set("uVec3", glm::vec3(1, 2, 3));
    program.set("uVec4", glm::vec4(1, 2, 3, 4));
    program.set("uMat3", glm::mat3(2.0f));
    program.set("uMat4", glm::mat4(1.0f));
    program.setTexture("uTexture", 2);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    EXPECT_EQ(static_cast<GLuint>(current), program.id());  // set() made it current
    GLfloat f = 0;
    glGetUniformfv(program.id(), glGetUniformLocation(program.id(), "uFloat"), &f);
    EXPECT_FLOAT_EQ(f, 0.25f);
    GLint unit = 0;
    glGetUniformiv(program.id(), glGetUniformLocation(program.id(), "uTexture"), &unit);
    EXPECT_EQ(unit, 2);
}

TEST_F(ShaderProgramTest, UnknownUniformWarnsOncePerName) {
    write("a.vert", kVertex);
    write("a.frag",
          "#version 330 core\n"
          "uniform float uUnused;\n"  // declared, never used: the compiler removes it
          "out vec4 c;\n"
          "void main() { c = vec4(1.0); }\n");
    Program program = Program::fromFiles("a.vert", "a.frag");
    while (glGetError() != GL_NO_ERROR) {}

    ::testing::internal::CaptureStderr();
    for (int i = 0; i < 3; ++i) {
        program.set("uTypo", 1.0f);
        program.set("uUnused", glm::vec3(1.0f));
    }
    const std::string log = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(count(log, "uniform 'uTypo' not found (unknown name, or unused so the compiler removed it)"), 1)
        << log;
    EXPECT_EQ(count(log, "uniform 'uUnused' not found"), 1) << log;
    EXPECT_TRUE(contains(log, "warning: " + (root_ / "a.vert") + ", " +
                                  (root_ / "a.frag") + ": uniform 'uTypo'"))
        << log;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(ShaderProgramTest, WrongValueTypeWarnsOnceAndSetsNothing) {
    write("a.vert", kVertex);
    write("a.frag", kAllUniforms);
    Program program = Program::fromFiles("a.vert", "a.frag");
    program.set("uFloat", 0.5f);
    while (glGetError() != GL_NO_ERROR) {}

    ::testing::internal::CaptureStderr();
    program.set("uFloat", 3);  // an int for a float uniform: glUniform1i would fail silently
    program.set("uFloat", 3);
    program.set("uVec3", glm::vec4(1.0f));
    const std::string log = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(count(log, "uniform 'uFloat' is declared float in the shader but was set with a C++ int"), 1)
        << log;
    EXPECT_EQ(count(log, "uniform 'uVec3' is declared vec3"), 1) << log;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    GLfloat f = 0;
    glGetUniformfv(program.id(), glGetUniformLocation(program.id(), "uFloat"), &f);
    EXPECT_FLOAT_EQ(f, 0.5f);
}

TEST_F(ShaderProgramTest, ReloadSwapsInTheEditedProgram) {
    write("a.vert", kVertex);
    const std::string frag = write("a.frag", kFragment);
    Program program = Program::fromFiles("a.vert", "a.frag");
    const GLuint before = program.id();
    EXPECT_FALSE(program.reloadIfChanged(true));  // nothing changed

    edit(frag,
         "#version 330 core\n"
         "uniform vec4 uTint;\n"
         "out vec4 fragColor;\n"
         "void main() { fragColor = uTint; }\n");
    ::testing::internal::CaptureStderr();
    EXPECT_TRUE(program.reloadIfChanged(true));
    ::testing::internal::GetCapturedStderr();
    EXPECT_NE(program.id(), before);
    EXPECT_GE(glGetUniformLocation(program.id(), "uTint"), 0);
    while (glGetError() != GL_NO_ERROR) {}
    program.set("uTint", glm::vec4(0, 1, 0, 1));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_FALSE(program.reloadIfChanged(true));
}

TEST_F(ShaderProgramTest, BrokenEditKeepsTheLastGoodProgram) {
    write("a.vert", kVertex);
    write("a.frag",
          "#version 330 core\n"
          "#include \"color.glsl\"\n"
          "out vec4 fragColor;\n"
          "void main() { fragColor = color(); }\n");
    const std::string color = write("color.glsl", "vec4 color() { return vec4(1.0); }\n");
    Program program = Program::fromFiles("a.vert", "a.frag");
    const GLuint good = program.id();

    edit(color, "// color\n\nvec4 color() { return vec4(1.0) }\n");  // line 3: missing ';'
    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(program.reloadIfChanged(true));
    EXPECT_FALSE(program.reloadIfChanged(true));  // same broken state: not reported again
    const std::string log = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(count(log, color + ":3: error: "), 1) << log;
    EXPECT_TRUE(contains(program.lastError(), color + ":3: error: ")) << program.lastError();

    EXPECT_EQ(program.id(), good);
    EXPECT_EQ(glIsProgram(good), GL_TRUE);
    while (glGetError() != GL_NO_ERROR) {}
    program.use();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    edit(color, "vec4 color() { return vec4(0.5); }\n");
    ::testing::internal::CaptureStderr();
    EXPECT_TRUE(program.reloadIfChanged(true));
    ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(program.lastError(), "");
}

TEST_F(ShaderProgramTest, CreatingAMissingIncludeRetriesTheBuild) {
    write("a.vert", kVertex);
    const std::string frag = write("a.frag", kFragment);
    Program program = Program::fromFiles("a.vert", "a.frag");

    edit(frag,
         "#version 330 core\n"
         "#include \"later.glsl\"\n"
         "out vec4 fragColor;\n"
         "void main() { fragColor = later(); }\n");
    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(program.reloadIfChanged(true));
    EXPECT_TRUE(contains(program.lastError(), frag + ":2: cannot include \"later.glsl\"")) << program.lastError();

    write("later.glsl", "vec4 later() { return vec4(1.0); }\n");
    EXPECT_TRUE(program.reloadIfChanged(true));
    ::testing::internal::GetCapturedStderr();
}

TEST_F(ShaderProgramTest, ReloadRebuildsEvenWhenNothingChanged) {
    write("a.vert", kVertex);
    write("a.frag", kFragment);
    Program program = Program::fromFiles("a.vert", "a.frag");
    const GLuint before = program.id();
    ::testing::internal::CaptureStderr();
    EXPECT_TRUE(program.reload());
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              "reloaded " + (root_ / "a.vert") + ", " + (root_ / "a.frag") + "\n");
    EXPECT_NE(program.id(), before);
    EXPECT_EQ(glIsProgram(before), GL_FALSE);
}

// GL reuses a freed program's name, so two builds can share an id(); never a buildSerial().
TEST_F(ShaderProgramTest, EveryBuildHasASerialOfItsOwn) {
    write("a.vert", kVertex);
    write("a.frag", kFragment);
    Program program = Program::fromFiles("a.vert", "a.frag");
    std::vector<std::uint64_t> serials = {program.buildSerial()};
    ::testing::internal::CaptureStderr();
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(program.reload());
        serials.push_back(program.buildSerial());
    }
    ::testing::internal::GetCapturedStderr();
    for (size_t i = 1; i < serials.size(); ++i) EXPECT_GT(serials[i], serials[i - 1]) << "build " << i;
    EXPECT_NE(serials.front(), 0u);  // 0 is what a cache holds before it was made with any build
}

TEST_F(ShaderProgramTest, ReloadChecksAreThrottled) {
    write("a.vert", kVertex);
    const std::string frag = write("a.frag", kFragment);
    Program program = Program::fromFiles("a.vert", "a.frag");
    EXPECT_FALSE(program.reloadIfChanged(true));  // a check just now

    edit(frag, std::string(kFragment) + "// edited\n");
    EXPECT_FALSE(program.reloadIfChanged());  // within the interval: not even looked at
    std::this_thread::sleep_for(Program::kReloadCheckInterval + std::chrono::milliseconds(50));
    ::testing::internal::CaptureStderr();
    EXPECT_TRUE(program.reloadIfChanged());
    ::testing::internal::GetCapturedStderr();
}

TEST_F(ShaderProgramTest, MovedFromProgramIsEmpty) {
    write("a.vert", kVertex);
    write("a.frag", kFragment);
    Program a = Program::fromFiles("a.vert", "a.frag");
    const GLuint id = a.id();
    Program b = std::move(a);
    EXPECT_EQ(b.id(), id);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): moved-from state is documented
    a = Program();
    EXPECT_EQ(glIsProgram(id), GL_TRUE);
}

}  // namespace
}  // namespace sandbox
