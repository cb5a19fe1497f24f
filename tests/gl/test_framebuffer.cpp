// Render targets, read-back orientation (down to the PNG file), depth maps, and textures
// sampled by the GPU in the directions the CPU conventions promise.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.h"
#include "cube_views.h"
#include "framebuffer/framebuffer.h"
#include "gl_fixture.h"
#include "image/image.h"
#include "png_file.h"
#include "temp_dir.h"
#include "texture/procedural.h"
#include "texture/texture.h"

using namespace sandbox;
using sandbox::testing::kCubeFaceViews;
using sandbox::testing::TempDir;
using sandbox::testing::TopDownPng;

namespace {

const glm::u8vec4 kRed{255, 0, 0, 255};
const glm::u8vec4 kBlack{0, 0, 0, 255};
// 8-bit targets may round a cleared float colour either way.
constexpr int kRoundingTolerance = 1;

int channelGap(glm::u8vec4 a, glm::u8vec4 b) {
    int gap = 0;
    for (int c = 0; c < 4; ++c) gap = std::max(gap, std::abs(int(a[c]) - int(b[c])));
    return gap;
}

void clearColour(glm::vec4 c) {
    glClearColor(c.r, c.g, c.b, c.a);
    glClear(GL_COLOR_BUFFER_BIT);
}

// A program that fills the target with one sample of a texture: `lookup` is a GLSL
// expression using the uniforms `where` (vec3) and `tex` (the sampler).
class SampleProgram {
public:
    SampleProgram(const std::string& samplerType, const std::string& lookup) {
        const std::string vertex = R"(#version 330 core
            void main() {  // one triangle covering the target
                vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
                gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
            })";
        const std::string fragment = "#version 330 core\nuniform " + samplerType +
                                     " tex;\nuniform vec3 where;\nout vec4 colour;\n"
                                     "void main() { colour = " + lookup + "; }\n";
        program_ = glCreateProgram();
        for (auto [stage, source] : {std::pair{GLenum(GL_VERTEX_SHADER), vertex},
                                     std::pair{GLenum(GL_FRAGMENT_SHADER), fragment}}) {
            const GLuint shader = glCreateShader(stage);
            const char* text = source.c_str();
            glShaderSource(shader, 1, &text, nullptr);
            glCompileShader(shader);
            GLint ok = 0;
            glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
            EXPECT_TRUE(ok) << "test shader failed to compile:\n" << source;
            glAttachShader(program_, shader);
            glDeleteShader(shader);  // freed with the program
        }
        glLinkProgram(program_);
        GLint linked = 0;
        glGetProgramiv(program_, GL_LINK_STATUS, &linked);
        EXPECT_TRUE(linked);
        glGenVertexArrays(1, &vao_);  // core profile draws need a vertex array, even empty
    }
    ~SampleProgram() {
        glDeleteVertexArrays(1, &vao_);
        glDeleteProgram(program_);
    }

    // Draws into `target` (1x1 is enough), `tex` reading texture unit `unit`, and returns its pixel.
    glm::u8vec4 sample(const Framebuffer& target, glm::vec3 where, int unit = 0) const {
        target.bind();
        glUseProgram(program_);
        glUniform1i(glGetUniformLocation(program_, "tex"), unit);
        glUniform3f(glGetUniformLocation(program_, "where"), where.x, where.y, where.z);
        glBindVertexArray(vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        return target.readColor().at(0, 0);
    }

private:
    GLuint program_ = 0;
    GLuint vao_ = 0;
};

}  // namespace

class FramebufferTest : public sandbox::testing::GLTest {
protected:
    void SetUp() override {
        GLTest::SetUp();
        while (glGetError() != GL_NO_ERROR) {}  // start clean
    }
    void TearDown() override {
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        glDisable(GL_SCISSOR_TEST);
    }
};

TEST_F(FramebufferTest, ClearsAndReadsBackRgba8) {
    Framebuffer fb(32, 16);
    fb.bind();
    clearColour({0.2f, 0.4f, 0.6f, 1.0f});
    const Image image = fb.readColor();
    ASSERT_EQ(image.width, 32);
    ASSERT_EQ(image.height, 16);
    const glm::u8vec4 expected(51, 102, 153, 255);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            ASSERT_LE(channelGap(image.at(x, y), expected), kRoundingTolerance) << x << ", " << y;
}

TEST_F(FramebufferTest, FloatTargetKeepsValuesOutsideZeroToOne) {
    Framebuffer fb(8, 8, ColorFormat::RGBA32F);
    fb.bind();
    clearColour({2.5f, -1.0f, 0.125f, 1.0f});
    const ImageF image = fb.readColorFloat();
    EXPECT_EQ(image.at(3, 5), glm::vec4(2.5f, -1.0f, 0.125f, 1.0f));
    EXPECT_EQ(fb.readColor().at(0, 0), glm::u8vec4(255, 0, 32, 255));  // clamped, rounded
}

TEST_F(FramebufferTest, CreatingAndReadingLeaveTheBindingAlone) {
    Framebuffer screen(4, 4);
    screen.bind();
    Framebuffer other(8, 8);
    other.readColor();
    GLint bound = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    EXPECT_EQ(GLuint(bound), screen.id());
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &bound);
    EXPECT_EQ(GLuint(bound), screen.id());

    // Nor the texture a caller has bound for drawing (the target's own colour texture
    // would otherwise be left bound: a feedback loop the moment the caller draws).
    const Texture2D texture(Image(2, 2));
    texture.bind(0);
    Framebuffer third(8, 8, ColorFormat::RGBA32F, DepthAttachment::Texture);
    DepthMap shadow(8, 8);
    shadow.setCompareMode(true);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    EXPECT_EQ(GLuint(bound), texture.id());
}

// The orientation test: a region in the top-left of the target, in GL window
// coordinates (origin bottom-left), must come out top-left in the PNG.
TEST_F(FramebufferTest, ScissoredTopLeftMarkerIsTopLeftInThePng) {
    const int w = 64, h = 48, markerW = 16, markerH = 8;
    Framebuffer fb(w, h);
    fb.bind();
    clearColour({0, 0, 0, 1});
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, h - markerH, markerW, markerH);  // window y grows upwards
    clearColour({1, 0, 0, 1});
    glDisable(GL_SCISSOR_TEST);

    const Image image = fb.readColor();  // bottom-up: the marker has high y
    EXPECT_EQ(image.at(0, h - 1), kRed);
    EXPECT_EQ(image.at(markerW - 1, h - markerH), kRed);
    EXPECT_EQ(image.at(0, 0), kBlack);
    EXPECT_EQ(image.at(markerW, h - 1), kBlack);

    const TempDir folder;
    const std::string file = folder / "top_left.png";
    writePng(file, image);
    const TopDownPng png(file);
    ASSERT_TRUE(png.loaded()) << png.error();
    ASSERT_EQ(png.width(), w);
    ASSERT_EQ(png.height(), h);
    for (int row = 0; row < h; ++row)
        for (int column = 0; column < w; ++column) {
            const bool inMarker = row < markerH && column < markerW;
            EXPECT_EQ(png.at(column, row), inMarker ? kRed : kBlack) << "PNG column " << column << ", row " << row;
        }
}

TEST_F(FramebufferTest, ReadsDepthFromRenderbufferAndTexture) {
    for (DepthAttachment depth : {DepthAttachment::Renderbuffer, DepthAttachment::Texture}) {
        Framebuffer fb(16, 8, ColorFormat::RGBA8, depth);
        EXPECT_EQ(fb.depthTexture() != 0, depth == DepthAttachment::Texture);
        fb.bind();
        glClearDepth(0.25);
        glClear(GL_DEPTH_BUFFER_BIT);
        const std::vector<float> values = fb.readDepth();
        ASSERT_EQ(values.size(), 16u * 8u);
        for (float v : values) ASSERT_NEAR(v, 0.25f, 1e-5f);
    }
    glClearDepth(1.0);
    Framebuffer noDepth(4, 4, ColorFormat::RGBA8, DepthAttachment::None);
    EXPECT_THROW(noDepth.readDepth(), Error);
}

TEST_F(FramebufferTest, RejectsImpossibleSizeWithAClearError) {
    try {
        Framebuffer fb(0, 16);
        FAIL() << "no error for a 0x16 framebuffer";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("0x16"), std::string::npos) << e.what();
    }
    EXPECT_EQ(framebufferStatusName(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
              "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT");
}

TEST_F(FramebufferTest, DepthMapClearsAndReadsBack) {
    for (DepthPrecision precision : {DepthPrecision::Depth24, DepthPrecision::Depth32F}) {
        DepthMap map(32, 32, precision);
        map.bind();
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        for (float v : map.read()) ASSERT_EQ(v, 1.0f);
        glClearDepth(0.5);
        glClear(GL_DEPTH_BUFFER_BIT);
        for (float v : map.read()) ASSERT_NEAR(v, 0.5f, 1e-6f);
        glClearDepth(1.0);

        // Sampling state: raw depth by default, white (1.0) border.
        glBindTexture(GL_TEXTURE_2D, map.texture());
        GLint mode = -1, wrap = -1;
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &wrap);
        EXPECT_EQ(mode, GL_NONE);
        EXPECT_EQ(wrap, GL_CLAMP_TO_BORDER);
        float border[4] = {};
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        EXPECT_EQ(border[0], 1.0f);
        map.setCompareMode(true);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
        EXPECT_EQ(mode, GL_COMPARE_REF_TO_TEXTURE);
    }
}

TEST_F(FramebufferTest, TextureUploadKeepsRowZeroAtTZero) {
    Image image = makeChecker(16, 4, {255, 255, 255, 255}, {0, 0, 0, 255});
    image.set(0, 15, kRed);  // top-left of the picture
    Texture2D texture(image);
    texture.bind(0);
    EXPECT_EQ(texture.width(), 16);
    EXPECT_EQ(texture.height(), 16);
    // The stored texels are the Image as is: first row = t = 0 = the Image's row 0.
    Image stored(16, 16);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, stored.pixels.data());
    EXPECT_EQ(stored, image);
    GLint level1Width = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &level1Width);
    EXPECT_EQ(level1Width, 8) << "mipmaps were not generated";

    // Sampled at (s, t) = near (0, 1) the GPU sees the picture's top-left.
    TextureOptions nearest;
    nearest.filter = TextureFilter::Nearest;
    Texture2D sharp(image, nearest);
    sharp.bind(0);
    Framebuffer pixel(1, 1);
    const SampleProgram program("sampler2D", "texture(tex, where.xy)");
    EXPECT_EQ(program.sample(pixel, {0.01f, 0.99f, 0}), kRed);
    EXPECT_EQ(program.sample(pixel, {0.01f, 0.01f, 0}), image.at(0, 0));
}

TEST_F(FramebufferTest, TextureFromMissingOrCorruptFileNamesTheFile) {
    const TempDir folder;
    const std::string corrupt = folder / "corrupt.png";
    std::ofstream(corrupt, std::ios::binary) << "\x89PNG but not really";
    for (const std::string& path : {folder / "missing.png", corrupt}) {
        try {
            Texture2D::fromFile(path);
            ADD_FAILURE() << "no FileError for " << path;
        } catch (const FileError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    // And a good file loads with its size.
    const std::string good = folder / "good.png";
    writePng(good, Image(5, 3, kRed));
    const Texture2D texture = Texture2D::fromFile(good);
    EXPECT_EQ(texture.width(), 5);
    EXPECT_EQ(texture.height(), 3);
}

TEST_F(FramebufferTest, TexturesMoveWithoutDoubleDelete) {
    Texture2D a(Image(2, 2));
    const GLuint id = a.id();
    Texture2D b = std::move(a);
    EXPECT_EQ(b.id(), id);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty by design
    EXPECT_TRUE(glIsTexture(id));
}

TEST_F(FramebufferTest, LabelledCubeMapIsCompleteAndSampledAsDocumented) {
    const int n = 32;
    const auto faces = makeLabelledCubeFaces(n);
    const CubeMap cube(faces);
    EXPECT_EQ(cube.faceSize(), n);
    cube.bind(0);
    for (int f = 0; f < CubeMap::kFaces; ++f) {
        GLint width = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_TEXTURE_WIDTH, &width);
        EXPECT_EQ(width, n) << "face " << f;
    }
    // A complete cube map samples its faces; an incomplete one samples black (0,0,0,1).
    // Each face (s, t) = (0.9, 0.5), away from the label: the right image on the right face.
    Framebuffer pixel(1, 1);
    const SampleProgram program("samplerCube", "texture(tex, where)");
    for (int f = 0; f < CubeMap::kFaces; ++f) {
        const glm::vec3 direction = sandbox::testing::glFaceDirection(f, 0.9f, 0.5f);
        const glm::u8vec4 expected = faces[f].at(int(0.9f * n), n / 2);
        EXPECT_LE(channelGap(program.sample(pixel, direction), expected), kRoundingTolerance)
            << "face " << f;
    }
    // The GPU's own face selection finds each marker top-left as seen from inside in a
    // right-handed world (the viewer's right = forward x up), as procedural.h promises.
    static_assert(kCubeFaceViews.size() == CubeMap::kFaces);
    const float corner = 0.75f;  // the marker's centre in view coordinates -1..1
    for (int f = 0; f < CubeMap::kFaces; ++f) {
        const sandbox::testing::CubeFaceView& view = kCubeFaceViews[f];
        const glm::vec3 topLeft = view.forward + corner * (view.up - view.right());
        const glm::vec3 topRight = view.forward + corner * (view.up + view.right());
        EXPECT_EQ(program.sample(pixel, topLeft), kCubeLabelColour) << "face " << f;
        EXPECT_EQ(program.sample(pixel, topRight), kCubeFaceColours[f]) << "face " << f;
    }
}

TEST_F(FramebufferTest, CubeMapRejectsFacesOfDifferentSizes) {
    auto faces = makeLabelledCubeFaces(16);
    faces[3] = Image(16, 8);
    try {
        CubeMap cube(faces);
        FAIL() << "no error for a 16x8 face";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("-Y"), std::string::npos) << e.what();
    }
}

TEST_F(FramebufferTest, GivenMipLevelsAreSampledWhereTheyBelong) {
    constexpr int kSize = 8;  // levels 8, 4, 2, 1
    const std::vector<Image> levels = makeMipLevelColours(kSize);
    ASSERT_EQ(levels.size(), 4u);
    const Texture2D texture = Texture2D::fromMipLevels(levels);
    texture.bind(0);
    const SampleProgram program("sampler2D", "textureLod(tex, where.xy, where.z)");
    Framebuffer pixel(1, 1);
    for (int level = 0; level < 4; ++level)
        EXPECT_EQ(program.sample(pixel, {0.3f, 0.6f, float(level)}), kMipLevelColours[size_t(level)]) << level;
    // Trilinear: half-way between levels 0 and 1 blends their colours.
    const glm::u8vec4 between = program.sample(pixel, {0.3f, 0.6f, 0.5f});
    const glm::vec4 expected = (glm::vec4(kMipLevelColours[0]) + glm::vec4(kMipLevelColours[1])) / 2.0f;
    EXPECT_LE(channelGap(between, glm::u8vec4(glm::round(expected))), 2);
}

TEST_F(FramebufferTest, MipLevelsOfTheWrongSizeAreRefused) {
    std::vector<Image> levels = makeMipLevelColours(4);
    levels[1] = Image(3, 2);
    try {
        Texture2D::fromMipLevels(levels);
        FAIL() << "a 3x2 level 1 of a 4x4 texture was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("mip level 1 is 3x2, it must be 2x2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Texture2D::fromMipLevels({Image(4, 4), Image(2, 2)}), Error);  // stops before 1x1
    EXPECT_THROW(makeMipLevelColours(6), std::invalid_argument);
}

TEST_F(FramebufferTest, SamplerOverridesTheTexturesFilter) {
    // Two texels, black and white: nearest gives one of them, linear their mean between them.
    Image image(2, 1);
    image.set(0, 0, kBlack);
    image.set(1, 0, {255, 255, 255, 255});
    TextureOptions nearestOptions;
    nearestOptions.filter = TextureFilter::Nearest;
    const Texture2D texture(image, nearestOptions);
    texture.bind(0);
    const SampleProgram program("sampler2D", "texture(tex, where.xy)");
    Framebuffer pixel(1, 1);
    const glm::vec3 middle{0.5f, 0.5f, 0.0f};  // half-way between the two texel centres
    EXPECT_TRUE(program.sample(pixel, middle).r == 0 || program.sample(pixel, middle).r == 255);
    const Sampler linear(TextureFilter::Linear, TextureWrap::ClampToEdge);
    linear.bind(0);
    EXPECT_LE(std::abs(int(program.sample(pixel, middle).r) - 128), 1);
    Sampler::unbind(0);
    const glm::u8vec4 again = program.sample(pixel, middle);
    EXPECT_TRUE(again.r == 0 || again.r == 255) << "unbinding the sampler did not restore the texture's filter";
}

TEST_F(FramebufferTest, CubeFaceArrayLayersReadWhatTheCubeMapReads) {
    // Every texel its own colour, so a wrong face, a flipped row or a swapped s/t shows.
    constexpr int kSize = 8;
    std::array<Image, CubeMap::kFaces> faces;
    for (int f = 0; f < CubeMap::kFaces; ++f) {
        faces[size_t(f)] = Image(kSize, kSize);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) faces[size_t(f)].set(x, y, {uint8_t(40 * f), uint8_t(30 * x), uint8_t(30 * y), 255});
    }
    const CubeMap cube(faces, TextureFilter::Nearest);
    const CubeFaceArray layers(faces, TextureFilter::Nearest);
    EXPECT_EQ(layers.faceSize(), kSize);
    cube.bind(0);
    layers.bind(1);
    const SampleProgram fromCube("samplerCube", "texture(tex, where)");
    const SampleProgram fromLayer("sampler2DArray", "texture(tex, where)");
    Framebuffer pixel(1, 1);
    for (int f = 0; f < CubeMap::kFaces; ++f)
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                // Texel centres, so nearest filtering picks one texel in both.
                const float s = (x + 0.5f) / kSize, t = (y + 0.5f) / kSize;
                const glm::u8vec4 cubeTexel = fromCube.sample(pixel, sandbox::testing::glFaceDirection(f, s, t));
                const glm::u8vec4 layerTexel = fromLayer.sample(pixel, {s, t, float(f)}, 1);
                ASSERT_EQ(layerTexel, cubeTexel) << "face " << f << " s " << s << " t " << t;
            }
}
