// Single-file overrides (the grader's way to take one lab's student file from a submission
// and the rest from the solutions) win over the search path, for stage files and includes.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/paths.h"
#include "shader/source.h"
#include "temp_dir.h"

using namespace sandbox;

namespace {

class ShaderOverrides : public ::testing::Test {
protected:
    void SetUp() override { setShaderRoot(root_.str()); }
    void TearDown() override {
        setShaderOverrides({});
        setShaderRoot("");
    }
    sandbox::testing::TempDir root_;
    sandbox::testing::TempDir elsewhere_;
};


TEST_F(ShaderOverrides, IncludeOfAnOverriddenFileReadsTheOverride) {
    root_.write("01_lab/student.glsl", "float answer() { return 0.0; }  // starter\n");
    root_.write("02_lab/shade.frag", "#version 330 core\n#include \"01_lab/student.glsl\"\nvoid main() {}\n");
    const std::string replacement = elsewhere_.write("student.glsl", "float answer() { return 42.0; }\n");

    EXPECT_NE(preprocess("02_lab/shade.frag").text.find("return 0.0"), std::string::npos);
    setShaderOverrides({{"01_lab/student.glsl", replacement}});
    const ShaderSource source = preprocess("02_lab/shade.frag");
    EXPECT_NE(source.text.find("return 42.0"), std::string::npos);
    EXPECT_EQ(source.text.find("return 0.0"), std::string::npos);
    ASSERT_EQ(source.files.size(), 2u);
    EXPECT_EQ(source.files[1], replacement) << "errors must name the file that was really compiled";
}

TEST_F(ShaderOverrides, IncludeRelativeToTheIncluderIsOverriddenToo) {
    root_.write("01_lab/student.glsl", "// starter\n");
    root_.write("01_lab/shade.frag", "#version 330 core\n#include \"student.glsl\"\nvoid main() {}\n");
    const std::string replacement = elsewhere_.write("student.glsl", "// submitted\n");
    setShaderOverrides({{"01_lab/student.glsl", replacement}});
    EXPECT_NE(preprocess("01_lab/shade.frag").text.find("// submitted"), std::string::npos);
}

TEST_F(ShaderOverrides, StageFileAndMissingOverride) {
    root_.write("01_lab/shade.frag", "#version 330 core\nvoid main() {}\n");
    setShaderOverrides({{"01_lab/shade.frag", elsewhere_ / "missing.frag"}});
    EXPECT_EQ(resolveShaderPath("01_lab/shade.frag"), elsewhere_ / "missing.frag");
    try {
        preprocess("01_lab/shade.frag");
        FAIL() << "a missing override must not fall back to the project's file";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.frag"), std::string::npos) << e.what();
    }
}

TEST_F(ShaderOverrides, AMissingOverriddenIncludeIsAnErrorNotTheProjectFile) {
    root_.write("01_lab/student.glsl", "// starter\n");
    root_.write("02_lab/shade.frag", "#version 330 core\n#include \"01_lab/student.glsl\"\nvoid main() {}\n");
    setShaderOverrides({{"01_lab/student.glsl", elsewhere_ / "shaders/01_lab/student.glsl"}});
    try {
        preprocess("02_lab/shade.frag");
        FAIL() << "the starter was used in place of the submission's missing file";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("shade.frag:2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("student.glsl"), std::string::npos) << e.what();
    }
}

}  // namespace
