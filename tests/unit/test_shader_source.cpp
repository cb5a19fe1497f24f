// #include resolution, #line directives and driver-log mapping (common/shader/source.h).
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"
#include "shader/source.h"
#include "temp_dir.h"

namespace sandbox {
namespace {

// Files with a marker line each, at lines chosen by writeMarked().
struct MarkedProgram {
    std::string stage, lib, inner;
};

// A fresh folder per test that is also the shader root.
class ShaderSourceTest : public ::testing::Test {
protected:
    void SetUp() override { setShaderRoot(root_.str()); }
    void TearDown() override {
        setShaderRoot("");
        setShaderOverlays({});
    }

    // Writes root/relative and returns its absolute path.
    std::string write(const std::string& relative, const std::string& text) {
        return root_.write(relative, text);
    }

    // The stage file includes lib.glsl, which includes inner.glsl; the stage file then
    // includes inner.glsl again (skipped). MARK_* lines sit at the numbered lines.
    MarkedProgram writeMarked(const std::string& versionLine) {
        MarkedProgram p;
        p.stage = write("a.frag", versionLine + "\n"           // 1
                                  "#include \"lib.glsl\"\n"     // 2
                                  "#include \"inner.glsl\"\n"   // 3
                                  "\n"                          // 4
                                  "MARK_STAGE\n");              // 5
        p.lib = write("lib.glsl", "// lib\n"                    // 1
                                  "#include \"inner.glsl\"\n"   // 2
                                  "\n"                          // 3
                                  "MARK_LIB\n");                // 4
        p.inner = write("inner.glsl", "\n\n\n\n\n\nMARK_INNER\n");  // 7
        return p;
    }

    testing::TempDir root_;  // per test and process; removed with the fixture
};

std::string errorOf(const std::string& path) {
    try {
        preprocess(path);
    } catch (const ShaderError& e) {
        return e.what();
    }
    return "(no error)";
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// Where a GLSL compiler places `marker` in the preprocessed text: (source string, line),
// following the #line rule of GLSL >= 3.30 (`nextLineIsL`) or of older versions.
std::pair<int, int> driverLocation(const std::string& text, const std::string& marker,
                                   bool nextLineIsL = true) {
    static const std::regex lineDirective(R"(^#line (\d+) (\d+)$)");
    std::istringstream lines(text);
    int source = 0, line = 1;
    for (std::string l; std::getline(lines, l); ++line) {
        std::smatch m;
        if (std::regex_match(l, m, lineDirective)) {
            source = std::stoi(m[2]);
            line = std::stoi(m[1]) - (nextLineIsL ? 1 : 0);  // the loop adds 1 for the next line
        } else if (l.find(marker) != std::string::npos) {
            return {source, line};
        }
    }
    ADD_FAILURE() << marker << " not in the preprocessed text";
    return {-1, -1};
}

TEST_F(ShaderSourceTest, IncludeNextToTheIncludingFile) {
    const std::string stage = write("lab/a.frag", "#version 330 core\n#include \"helper.glsl\"\nvoid main() {}\n");
    const std::string helper = write("lab/helper.glsl", "float helper() { return 1.0; }\n");
    const ShaderSource source = preprocess(stage);
    ASSERT_EQ(source.files.size(), 2u);
    EXPECT_EQ(source.files[0], stage);
    EXPECT_EQ(source.files[1], helper);
    EXPECT_NE(source.text.find("float helper()"), std::string::npos);
    EXPECT_EQ(source.text.find("#include"), std::string::npos);
}

TEST_F(ShaderSourceTest, IncludeFallsBackToTheShaderRoot) {
    const std::string stage = write("lab/a.frag", "#version 330 core\n#include \"common/util.glsl\"\n");
    const std::string util = write("common/util.glsl", "float util() { return 2.0; }\n");
    const ShaderSource source = preprocess(stage);
    ASSERT_EQ(source.files.size(), 2u);
    EXPECT_EQ(source.files[1], util);
}

TEST_F(ShaderSourceTest, IncludingFolderWinsOverTheRoot) {
    const std::string stage = write("lab/a.frag", "#version 330 core\n#include \"x.glsl\"\n");
    write("x.glsl", "float fromRoot;\n");
    const std::string local = write("lab/x.glsl", "float fromLab;\n");
    const ShaderSource source = preprocess(stage);
    EXPECT_EQ(source.files.at(1), local);
    EXPECT_NE(source.text.find("fromLab"), std::string::npos);
    EXPECT_EQ(source.text.find("fromRoot"), std::string::npos);
}

TEST_F(ShaderSourceTest, RelativeStagePathIsRelativeToTheShaderRoot) {
    const std::string stage = write("lab/a.vert", "#version 330 core\nvoid main() {}\n");
    EXPECT_EQ(preprocess("lab/a.vert").files.at(0), stage);
}

TEST_F(ShaderSourceTest, NestedIncludesResolveFromEachIncluder) {
    const std::string stage = write("lab/a.frag", "#version 330 core\n#include \"../lib/b.glsl\"\n");
    const std::string b = write("lib/b.glsl", "#include \"c.glsl\"\nfloat b;\n");
    const std::string c = write("lib/c.glsl", "float c;\n");
    const ShaderSource source = preprocess(stage);
    ASSERT_EQ(source.files.size(), 3u);
    EXPECT_EQ(source.files[1], b);
    EXPECT_EQ(source.files[2], c);
    EXPECT_LT(source.text.find("float c;"), source.text.find("float b;"));
}

TEST_F(ShaderSourceTest, EachFileIsIncludedOnce) {
    const std::string stage = write("a.frag",
                                    "#version 330 core\n#include \"b.glsl\"\n#include \"c.glsl\"\n"
                                    "#include \"./d.glsl\"\nvoid main() {}\n");
    write("b.glsl", "#include \"d.glsl\"\nfloat b;\n");
    write("c.glsl", "#include \"d.glsl\"\nfloat c;\n");
    write("d.glsl", "float shared_d;\n");
    const ShaderSource source = preprocess(stage);
    EXPECT_EQ(count(source.text, "float shared_d;"), 1);
    EXPECT_EQ(source.files.size(), 4u);  // a, b, d, c
}

TEST_F(ShaderSourceTest, MissingIncludeNamesTheIncluderAndLine) {
    const std::string stage = write("a.frag", "#version 330 core\n#include \"b.glsl\"\n");
    const std::string b = write("b.glsl", "// helper\n\n#include \"nope.glsl\"\n");
    EXPECT_EQ(errorOf(stage).rfind(b + ":3: cannot include \"nope.glsl\": no such file in ", 0), 0u)
        << errorOf(stage);
}

TEST_F(ShaderSourceTest, MissingIncludeIsWatchedForHotReload) {
    const std::string stage = write("lab/a.frag", "#version 330 core\n#include \"later.glsl\"\n");
    ShaderSource partial;
    EXPECT_THROW(preprocessInto(stage, partial), ShaderError);
    ASSERT_GE(partial.files.size(), 2u);
    EXPECT_EQ(partial.files[0], stage);
    EXPECT_EQ(partial.files[1], root_ / "lab/later.glsl");
}

TEST_F(ShaderSourceTest, IncludeCycleIsAnError) {
    const std::string stage = write("a.frag", "#version 330 core\n#include \"b.glsl\"\n");
    const std::string b = write("b.glsl", "float b;\n#include \"a.frag\"\n");
    const std::string error = errorOf(stage);
    EXPECT_EQ(error.rfind(b + ":2: cannot include \"a.frag\": include cycle", 0), 0u) << error;
}

TEST_F(ShaderSourceTest, MissingStageFile) {
    EXPECT_EQ(errorOf("lab/none.frag"), (root_ / "lab/none.frag") + ": cannot open shader file");
}

TEST_F(ShaderSourceTest, MalformedIncludeNamesTheLine) {
    const std::string stage = write("a.frag", "#version 330 core\n\n#include <b.glsl>\n");
    EXPECT_EQ(errorOf(stage).rfind(stage + ":3: malformed #include", 0), 0u) << errorOf(stage);
}

TEST_F(ShaderSourceTest, IncludeLineShapes) {
    write("b.glsl", "float b;\n");
    // Spaces around '#', a trailing comment, a CRLF ending: still an include.
    const std::string spaced = write("a.frag", "#version 330 core\n  #  include   \"b.glsl\"  // why\r\n");
    EXPECT_EQ(preprocess(spaced).files.size(), 2u);
    // No space before the name, text after it, an empty name: malformed, at their line.
    for (const char* line : {"#include\"b.glsl\"", "#include \"b.glsl\" float", "#include \"\""}) {
        const std::string stage = write("c.frag", std::string("#version 330 core\n") + line + "\n");
        EXPECT_EQ(errorOf(stage).rfind(stage + ":2: malformed #include", 0), 0u) << line << ": " << errorOf(stage);
    }
    // A longer word is no #include: left for the GLSL compiler.
    const std::string other = write("d.frag", "#version 330 core\n#includes \"b.glsl\"\n");
    EXPECT_EQ(preprocess(other).files.size(), 1u);
}

TEST_F(ShaderSourceTest, VersionStaysTheFirstLine) {
    const std::string stage = write("a.frag", "#version 330 core\n#include \"b.glsl\"\nvoid main() {}\n");
    write("b.glsl", "float b;\n");
    EXPECT_EQ(preprocess(stage).text.rfind("#version 330 core\n", 0), 0u);
}

TEST_F(ShaderSourceTest, VersionOnlyInTheStageFile) {
    const std::string stage = write("a.frag", "#version 330 core\n#include \"b.glsl\"\n");
    const std::string b = write("b.glsl", "// helper\n#version 330 core\n");
    EXPECT_EQ(errorOf(stage).rfind(b + ":2: #version belongs in the stage file", 0), 0u) << errorOf(stage);
}

TEST_F(ShaderSourceTest, VersionBeforeAnyInclude) {
    const std::string stage = write("a.frag", "#include \"b.glsl\"\n#version 330 core\n");
    write("b.glsl", "float b;\n");
    EXPECT_EQ(errorOf(stage).rfind(stage + ":2: #version must come before any #include", 0), 0u)
        << errorOf(stage);
}

// What mapLog() makes of a Mesa error at the place a driver gives `marker`.
std::string mappedMarker(const ShaderSource& source, const std::string& marker, bool nextLineIsL = true) {
    const auto [index, line] = driverLocation(source.text, marker, nextLineIsL);
    return mapLog(std::to_string(index) + ":" + std::to_string(line) + "(1): error: here", source.files);
}

TEST_F(ShaderSourceTest, LineDirectivesPointAtTheOriginalLines) {
    const MarkedProgram p = writeMarked("#version 330 core");
    const ShaderSource source = preprocess(p.stage);
    ASSERT_EQ(source.files.size(), 3u);
    EXPECT_EQ(mappedMarker(source, "MARK_STAGE"), p.stage + ":5: error: here");
    EXPECT_EQ(mappedMarker(source, "MARK_LIB"), p.lib + ":4: error: here");
    EXPECT_EQ(mappedMarker(source, "MARK_INNER"), p.inner + ":7: error: here");
}

TEST_F(ShaderSourceTest, LineDirectivesFollowTheOldRuleBeforeGlsl330) {
    const MarkedProgram p = writeMarked("#version 150");
    const ShaderSource source = preprocess(p.stage);
    EXPECT_EQ(mappedMarker(source, "MARK_STAGE", false), p.stage + ":5: error: here");
    EXPECT_EQ(mappedMarker(source, "MARK_LIB", false), p.lib + ":4: error: here");
    EXPECT_EQ(mappedMarker(source, "MARK_INNER", false), p.inner + ":7: error: here");
}

TEST_F(ShaderSourceTest, LineDirectivesFollowTheNewRuleInGlslEs) {
    const MarkedProgram p = writeMarked("#version 300 es");
    const ShaderSource source = preprocess(p.stage);
    EXPECT_EQ(mappedMarker(source, "MARK_STAGE"), p.stage + ":5: error: here");
    EXPECT_EQ(mappedMarker(source, "MARK_INNER"), p.inner + ":7: error: here");
}

TEST_F(ShaderSourceTest, MapLogFindsTheFileWhenMesaSaysSourceZero) {
    // Mesa 22 gives semantic errors source string 0 even inside an included file.
    const MarkedProgram p = writeMarked("#version 330 core");
    const ShaderSource source = preprocess(p.stage);
    const int line = driverLocation(source.text, "MARK_INNER").second;
    EXPECT_EQ(mapLog("0:" + std::to_string(line) + "(5): error: `x' undeclared", source.files),
              p.inner + ":7: error: `x' undeclared");
}

TEST_F(ShaderSourceTest, MapLogUnderstandsMesaNvidiaAndAmd) {
    const MarkedProgram p = writeMarked("#version 330 core");
    const ShaderSource source = preprocess(p.stage);
    const auto [index, line] = driverLocation(source.text, "MARK_INNER");
    const std::string at = std::to_string(index) + ":" + std::to_string(line);
    const std::string expected = p.inner + ":7: error: syntax error";

    EXPECT_EQ(mapLog(at + "(3): error: syntax error\n", source.files), expected);
    EXPECT_EQ(mapLog(std::to_string(index) + "(" + std::to_string(line) + ") : error: syntax error",
                     source.files),
              expected);
    EXPECT_EQ(mapLog("ERROR: " + at + ": syntax error", source.files), expected);
    EXPECT_EQ(mapLog("WARNING: " + at + ": unused", source.files), p.inner + ":7: warning: unused");
}

TEST_F(ShaderSourceTest, MapLogMapsEveryLineAndKeepsUnknownOnes) {
    const MarkedProgram p = writeMarked("#version 330 core");
    const ShaderSource source = preprocess(p.stage);
    const auto stage = driverLocation(source.text, "MARK_STAGE");
    const auto lib = driverLocation(source.text, "MARK_LIB");
    const std::string log = std::to_string(stage.first) + ":" + std::to_string(stage.second) +
                            "(1): error: a\n\n" + std::to_string(lib.first) + ":" +
                            std::to_string(lib.second) + "(2): warning: b\n"
                            "error: something without a place\n"
                            "9:3(1): error: file index outside the table\n";
    EXPECT_EQ(mapLog(log, source.files), p.stage + ":5: error: a\n" + p.lib +
                                             ":4: warning: b\n"
                                             "error: something without a place\n"
                                             "9:3(1): error: file index outside the table");
}

TEST(ShaderDisplayPath, RelativeInsideTheProjectRoot) {
    EXPECT_EQ(displayPath(sourceRoot() + "/shaders/lab01/a.frag"), "shaders/lab01/a.frag");
    EXPECT_EQ(displayPath("/elsewhere/a.frag"), "/elsewhere/a.frag");
}

TEST_F(ShaderSourceTest, OverlaidFileFindsTheProjectsNeighbours) {
    // A solution overlay replaces a.frag only; its include still finds lab/helper.glsl.
    const std::string overlaid = write("solutions/lab/a.frag", "#version 330 core\n#include \"helper.glsl\"\n");
    const std::string helper = write("lab/helper.glsl", "float helper;\n");
    setShaderOverlays({root_ / "solutions"});
    const ShaderSource source = preprocess("lab/a.frag");
    EXPECT_EQ(source.files.at(0), overlaid);
    EXPECT_EQ(source.files.at(1), helper);
}

}  // namespace
}  // namespace sandbox
