#include "harness.h"

#include <sys/stat.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "app/lab_registry.h"
#include "context/context.h"
#include "core/error.h"
#include "core/paths.h"
#include "framebuffer/framebuffer.h"
#include "gl/gl.h"
#include "gl_worker.h"
#include "scene/sphere_scene.h"
#include "scene/uniform_names.h"
#include "shader/program.h"
#include "shader/source.h"
#include "texture/texture.h"
#include "worker_protocol.h"

namespace fs = std::filesystem;

namespace grading {
namespace {

constexpr int kCasesPerRow = 64;  // of the input textures (the cases' own pixels are scattered, below)
constexpr int kInputs = 4;
constexpr int kMessageDigits = 6;

Config& mutableConfig() {
    static Config c;
    return c;
}

Shaders& side() {
    static Shaders which = Shaders::Student;
    return which;
}

// Left of a test's time for the test to report a hang itself, before its alarm ends the process.
constexpr double kReportMarginSeconds = 0.5;
constexpr double kMinRunSeconds = 0.1;
// Time limits are rounded down to this, so that messages read "timed out after 2.5 s".
constexpr double kLimitResolutionSeconds = 0.1;
// Jail users may pass through a scratch folder to the folders of their own in it, not list it.
constexpr mode_t kScratchMode = 0711;

// ---- a function test that looks like a lab's render
// A shader must not be able to tell the test from a view (and be right only here): the cases
// are drawn as a view draws, through a perspective camera, over a target of a view's size,
// each case's fragment at a pixel and a depth of its own, chosen afresh on every run, with
// the lab's uniforms set as a view sets them.
constexpr int kTargetSide = 512;        // a lab window's side, in pixels
constexpr float kMinViewDepth = 1.0f;   // world units in front of the camera, as the labs' scenes lie
constexpr float kMaxViewDepth = 40.0f;
constexpr float kMaxDepthSlope = 0.02f;  // relative depth change across a case's triangle, as a tilted surface
// A case's triangle in pixels around its pixel's centre: it covers that centre and no other.
constexpr float kTriangleCorners[3][2] = {{-0.4f, -0.4f}, {0.6f, -0.4f}, {-0.4f, 0.6f}};

// Where each case's fragment is drawn: its pixel, and a clip-space position per corner of its
// triangle (view-space depth in w).
struct CaseTriangles {
    std::vector<glm::ivec2> pixels;
    std::vector<glm::vec4> corners;
};
CaseTriangles caseTriangles(std::size_t cases, int side) {
    std::random_device entropy;
    std::mt19937 random(entropy());
    // Distinct pixels: x -> (a x + b) mod side^2 is a bijection for odd a (side^2 a power of two).
    const std::uint32_t pixels = std::uint32_t(side) * std::uint32_t(side);
    const std::uint32_t a = (random() | 1u) & (pixels - 1), b = random() & (pixels - 1);
    std::uniform_real_distribution<float> logDepth(std::log(kMinViewDepth), std::log(kMaxViewDepth));
    std::uniform_real_distribution<float> slope(-kMaxDepthSlope, kMaxDepthSlope);
    const glm::mat4 projection = sandbox::scene::kLens.matrix(1.0f);  // the labs' lens, a square view
    CaseTriangles t;
    t.corners.reserve(cases * 3);
    for (std::uint32_t i = 0; i < std::uint32_t(cases); ++i) {
        const std::uint32_t pixel = (a * i + b) & (pixels - 1);
        t.pixels.push_back({int(pixel % std::uint32_t(side)), int(pixel / std::uint32_t(side))});
        const float cx = float(t.pixels.back().x) + 0.5f, cy = float(t.pixels.back().y) + 0.5f;
        const float depth = std::exp(logDepth(random)), dx = slope(random), dy = slope(random);
        for (const auto& corner : kTriangleCorners) {
            const float d = depth * (1.0f + dx * corner[0] + dy * corner[1]);
            // The view-space point at depth d that projects onto the corner (x, y in NDC).
            const glm::vec2 ndc{2.0f * (cx + corner[0]) / float(side) - 1.0f, 2.0f * (cy + corner[1]) / float(side) - 1.0f};
            const glm::vec4 clip = projection * glm::vec4(0.0f, 0.0f, -d, 1.0f);
            t.corners.push_back({ndc.x * clip.w, ndc.y * clip.w, clip.z, clip.w});
        }
    }
    return t;
}

// The value a view of the default scene gives the lit shaders' uniforms (scene/sphere_scene.h,
// world space; scene/uniform_names.h), so that no light, material or camera left at 0 tells a
// test from a view. Other uniforms (a framework file's switches, its matrices) keep GL's 0, as
// the tests that include those files expect.
void setLikeAView(GLuint program) {
    namespace scene = sandbox::scene;
    namespace u = scene::uniform;
    const std::map<std::string, glm::vec3> vectors = {
        {u::kLightPosition, scene::kDefaultLightPosition}, {u::kMaterialKa, scene::kDefaultKa},
        {u::kMaterialKd, scene::kDefaultKd},               {u::kMaterialKs, scene::kDefaultKs},
        {u::kAmbientIntensity, scene::kDefaultAmbientIntensity}, {u::kEye, scene::sphereCamera().eye()}};
    const std::map<std::string, float> scalars = {{u::kLightIntensity, scene::kDefaultLightIntensity},
                                                  {u::kMaterialP, scene::kDefaultP}};
    for (const auto& [name, v] : vectors)
        if (const GLint at = glGetUniformLocation(program, name.c_str()); at >= 0) glUniform3f(at, v.x, v.y, v.z);
    for (const auto& [name, x] : scalars)
        if (const GLint at = glGetUniformLocation(program, name.c_str()); at >= 0) glUniform1f(at, x);
}

// A float texture of one input per case, row by row.
GLuint uploadInputs(const std::vector<GpuCase>& cases, int which, int width, int height) {
    std::vector<float> data(size_t(width) * height * 4, 0.0f);
    for (size_t i = 0; i < cases.size(); ++i)
        for (int c = 0; c < 4; ++c) data[i * 4 + c] = cases[i].in[which][c];
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, data.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

// The six faces of a Cube or FaceArray test texture, unstacked (harness.h).
std::array<sandbox::Image, kCubeFaces> facesOf(const GpuTexture& t) {
    std::array<sandbox::Image, kCubeFaces> faces;
    const int side = t.image.width;
    const std::size_t faceBytes = t.image.pixels.size() / kCubeFaces;
    for (int i = 0; i < kCubeFaces; ++i) {
        faces[size_t(i)] = sandbox::Image(side, side);
        const auto from = t.image.pixels.begin() + std::ptrdiff_t(faceBytes * size_t(i));
        std::copy(from, from + std::ptrdiff_t(faceBytes), faces[size_t(i)].pixels.begin());
    }
    return faces;
}

// A Plane test texture, bound on the active unit.
GLuint uploadPlane(const GpuTexture& t) {
    const GLint filter = t.filter == TexelFilter::Linear ? GL_LINEAR : GL_NEAREST;
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.image.width, t.image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 t.image.pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // level 0 alone is complete
    return texture;
}

// A test texture on the GPU, of whichever shape (the others empty); deleted with it.
struct UploadedTexture {
    sandbox::TextureName plane;
    sandbox::CubeMap cube;  // the framework's own classes, so faces are laid out as the lab's
    sandbox::CubeFaceArray faces;
};

// A test texture (harness.h's GpuTexture), bound on the active unit.
UploadedTexture uploadTestTexture(const GpuTexture& t) {
    UploadedTexture uploaded;
    const sandbox::TextureFilter filter =
        t.filter == TexelFilter::Linear ? sandbox::TextureFilter::Linear : sandbox::TextureFilter::Nearest;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of any width
    if (t.shape == TextureShape::Cube) {
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // as lab 06 draws; the worker's context may have any state
        uploaded.cube = sandbox::CubeMap(facesOf(t), filter);
    } else if (t.shape == TextureShape::FaceArray) {
        uploaded.faces = sandbox::CubeFaceArray(facesOf(t), filter);
    } else {
        uploaded.plane = sandbox::TextureName(uploadPlane(t));
    }
    return uploaded;
}

const char* glslSamplerType(TextureShape shape) {
    if (shape == TextureShape::Cube) return "samplerCube";
    if (shape == TextureShape::FaceArray) return "sampler2DArray";
    return "sampler2D";
}

// The harness shader's own names, which a test texture's would clash with or be hidden by.
const std::string kHarnessNames[] = {"uIn0", "uIn1", "uIn2", "uIn3", "in0", "in1", "in2", "in3", "p", "result", "main", "gradingCase"};

// What the harness can bind: a few non-empty images, each named by a GLSL identifier of its own.
void checkTextures(const std::vector<GpuTexture>& textures) {
    if (textures.size() > kMaxTextures)
        throw std::invalid_argument("evaluateGlsl: more than " + std::to_string(kMaxTextures) + " textures");
    std::size_t bytes = 0;
    for (size_t i = 0; i < textures.size(); ++i) {
        const GpuTexture& t = textures[i];
        const bool harnessName = std::find(std::begin(kHarnessNames), std::end(kHarnessNames), t.sampler) !=
                                 std::end(kHarnessNames);
        if (!isGlslIdentifier(t.sampler) || harnessName)
            throw std::invalid_argument("evaluateGlsl: '" + t.sampler + "' cannot name a test texture");
        const int layers = t.shape == TextureShape::Plane ? 1 : kCubeFaces;
        if (t.image.empty() || t.image.width > kMaxTextureSide || t.image.height / layers > kMaxTextureSide)
            throw std::invalid_argument("evaluateGlsl: texture " + t.sampler + " is empty or too large");
        if (layers > 1 && t.image.height != kCubeFaces * t.image.width)
            throw std::invalid_argument("evaluateGlsl: texture " + t.sampler + " is not six square faces stacked");
        bytes += t.image.pixels.size();
        for (size_t j = 0; j < i; ++j)
            if (textures[j].sampler == t.sampler) throw std::invalid_argument("evaluateGlsl: two textures named " + t.sampler);
    }
    if (bytes > kMaxFieldBytes) throw std::invalid_argument("evaluateGlsl: more texels than a request carries");
}

// This process's scratch folder for harness shaders, removed when the process exits.
class ScratchFolder {
public:
    ScratchFolder() : path_(makeScratchFolder()) {}
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    std::string str() const { return path_.string(); }

private:
    fs::path path_;
};

}  // namespace

std::string makeScratchFolder() {
    const char* run = std::getenv(kRunScratchVariable);
    const std::string parent = run && *run ? std::string(run) : fs::temp_directory_path().string();
    std::string name = parent + "/sandbox-grading-XXXXXX";
    if (!mkdtemp(name.data()))
        throw std::runtime_error("cannot make a scratch folder in " + parent + ": " + std::strerror(errno));
    chmod(name.c_str(), kScratchMode);
    return name;
}

std::string scratchFolder() {
    static const ScratchFolder folder;
    return folder.str();
}

namespace {

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string imagePath(const std::string& label, const char* kind) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name() + "." + label + "." + kind + ".png";
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
    return "images/" + name;
}

// The harness is ours: a compile error names only the student's files and lines.
sandbox::Program compileHarness(const std::string& base) {
    try {
        return sandbox::Program::fromFiles(base + ".vert", base + ".frag");
    } catch (const sandbox::ShaderError& e) {
        // Lines about the harness itself go; a line that names a student file through the
        // harness (a missing #include) keeps its point, with the harness named as ours.
        constexpr const char* kHarnessName = "the grader's test shader";
        std::istringstream lines(e.what());
        std::string message = "your shader cannot be built:";
        for (std::string line; std::getline(lines, line);) {
            const size_t at = line.find(base);
            if (at == std::string::npos) {
                message += "\n" + line;
            } else if (line.find(".glsl") != std::string::npos) {
                const size_t end = line.find(':', at);
                message += "\n" + line.replace(at, end == std::string::npos ? std::string::npos : end - at, kHarnessName);
            }
        }
        throw sandbox::ShaderError(message);
    }
}

}  // namespace

void setConfig(const Config& config) { mutableConfig() = config; }
const Config& config() { return mutableConfig(); }

sandbox::Context& glContext() {
    static std::unique_ptr<sandbox::Context> context = [] {
        sandbox::ContextOptions options;
        const char* env = std::getenv("SANDBOX_GL");
        options.backend = sandbox::parseBackend(env && *env ? env : "auto");
        options.visible = false;
        options.width = options.height = 1;
        return sandbox::createContext(options);
    }();
    return *context;
}

int labOfStudentFile(const std::string& relative) { return std::atoi(relative.substr(0, relative.find('_')).c_str()); }

std::string linkRefusal(const std::string& root, const std::string& path, const std::string& shownAs) {
    const fs::path relative = fs::path(path).lexically_normal().lexically_relative(fs::path(root).lexically_normal());
    fs::path at = root;
    for (const fs::path& part : relative) {
        at /= part;
        std::error_code ec;
        if (!fs::is_symlink(at, ec)) continue;
        if (at == fs::path(path)) return shownAs + " is a link: submit the file itself";
        return shownAs + " is reached through " + at.lexically_relative(root).generic_string() +
               ", a link: submit the files themselves";
    }
    return "";
}

double secondsForStudentCode() {
    itimerval timer{};
    if (getitimer(ITIMER_REAL, &timer) != 0) return kStudentRunSeconds;
    const double left = double(timer.it_value.tv_sec) + 1e-6 * double(timer.it_value.tv_usec);
    if (left <= 0.0) return kStudentRunSeconds;
    const double limit = std::floor((left - kReportMarginSeconds) / kLimitResolutionSeconds) * kLimitResolutionSeconds;
    return std::max(kMinRunSeconds, limit);
}

bool haveReferenceSolutions() { return sandbox::isDirectory(sandbox::sourceRoot() + "/shaders/solutions"); }

void useShaders(Shaders which) {
    side() = which;
    if (which == Shaders::Student || inGlWorker()) return;  // the student's run in the worker
    const std::string solutions = sandbox::sourceRoot() + "/shaders/solutions/";
    std::map<std::string, std::string> overrides;
    for (const std::string& f : sandbox::studentFiles()) overrides[f] = solutions + f;
    sandbox::setShaderOverlays({});
    sandbox::setShaderOverrides(overrides);
}

GpuTexture cubeTexture(const std::string& sampler, const std::array<sandbox::Image, kCubeFaces>& faces,
                       TextureShape shape, TexelFilter filter) {
    const int side = faces[0].width;
    for (const sandbox::Image& face : faces)
        if (face.width != side || face.height != side)
            throw std::invalid_argument("cubeTexture: the faces of " + sampler + " are not square and of one size");
    GpuTexture t{sampler, sandbox::Image(side, kCubeFaces * side), filter, shape};
    for (int i = 0; i < kCubeFaces; ++i)
        std::copy(faces[size_t(i)].pixels.begin(), faces[size_t(i)].pixels.end(),
                  t.image.pixels.begin() + std::ptrdiff_t(faces[0].pixels.size() * size_t(i)));
    return t;
}

std::vector<glm::vec4> evaluateGlsl(const std::vector<std::string>& includes, const std::string& body,
                                    const std::vector<GpuCase>& cases, const std::vector<GpuTexture>& textures) {
    checkTextures(textures);
    if (side() == Shaders::Student && !inGlWorker()) return evaluateInWorker(includes, body, cases, textures);
    if (!haveReferenceSolutions())
        throw std::runtime_error("this test runs the reference solutions, which are not in the handout");
    return evaluateGlslHere(includes, body, cases, textures);
}

std::vector<glm::vec4> evaluateGlslHere(const std::vector<std::string>& includes, const std::string& body,
                                        const std::vector<GpuCase>& cases, const std::vector<GpuTexture>& textures) {
    checkTextures(textures);
    glContext();
    const int width = kCasesPerRow;
    const int height = int((cases.size() + kCasesPerRow - 1) / kCasesPerRow);
    std::ostringstream frag;
    frag << "#version 330 core\n";
    for (const std::string& inc : includes) frag << "#include \"" << inc << "\"\n";
    frag << "uniform sampler2D uIn0, uIn1, uIn2, uIn3;\n";
    for (const GpuTexture& t : textures) frag << "uniform " << glslSamplerType(t.shape) << " " << t.sampler << ";\n";
    // The case comes from the vertex shader (its triangle), its inputs from the input textures.
    frag << "flat in int gradingCase;\nout vec4 result;\nvoid main() {\n"
            "    ivec2 p = ivec2(gradingCase % " << kCasesPerRow << ", gradingCase / " << kCasesPerRow << ");\n"
            "    vec4 in0 = texelFetch(uIn0, p, 0), in1 = texelFetch(uIn1, p, 0);\n"
            "    vec4 in2 = texelFetch(uIn2, p, 0), in3 = texelFetch(uIn3, p, 0);\n"
         << "    " << body << "\n}\n";
    // Each case's triangle, three corners in clip space (caseTriangles).
    const std::string vert =
        "#version 330 core\nlayout(location = 0) in vec4 aClip;\nflat out int gradingCase;\nvoid main() {\n"
        "    gradingCase = gl_VertexID / 3;\n"
        "    gl_Position = aClip;\n}\n";
    static int harnessCount = 0;
    const std::string base = scratchFolder() + "/harness" + std::to_string(harnessCount++);
    writeText(base + ".vert", vert);
    writeText(base + ".frag", frag.str());
    sandbox::Program program = compileHarness(base);

    GLuint inputs[kInputs];
    for (int i = 0; i < kInputs; ++i) inputs[i] = uploadInputs(cases, i, width, height);
    int side = kTargetSide;
    while (std::size_t(side) * std::size_t(side) < cases.size()) side *= 2;
    sandbox::Framebuffer target(side, side, sandbox::ColorFormat::RGBA32F, sandbox::DepthAttachment::None);
    target.bind();
    program.use();
    for (int i = 0; i < kInputs; ++i) {
        glActiveTexture(GL_TEXTURE0 + i);
        glBindTexture(GL_TEXTURE_2D, inputs[i]);
        program.setTexture("uIn" + std::to_string(i), i);
    }
    std::vector<UploadedTexture> testTextures;
    for (size_t i = 0; i < textures.size(); ++i) {
        const int unit = kInputs + int(i);
        glActiveTexture(GL_TEXTURE0 + unit);
        testTextures.push_back(uploadTestTexture(textures[i]));
        glBindSampler(GLuint(unit), 0);  // the texture's own filter and wrap, not a lab's sampler object
        program.setTexture(textures[i].sampler, unit);
    }
    setLikeAView(program.id());
    const CaseTriangles triangles = caseTriangles(cases.size(), side);
    const std::vector<glm::vec4>& corners = triangles.corners;
    GLuint vao = 0, buffer = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(glm::vec4)), corners.data(), GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(corners.size()));
    const sandbox::ImageF image = target.readColorFloat();
    glDeleteBuffers(1, &buffer);
    glDeleteVertexArrays(1, &vao);
    glDeleteTextures(kInputs, inputs);
    testTextures.clear();
    glActiveTexture(GL_TEXTURE0);

    // Each case's result at its pixel, the centre its triangle covers.
    std::vector<glm::vec4> results(cases.size());
    for (size_t i = 0; i < cases.size(); ++i) results[i] = image.at(triangles.pixels[i].x, triangles.pixels[i].y);
    return results;
}

namespace {

std::map<std::string, sandbox::Image>& viewCache() {
    static std::map<std::string, sandbox::Image> cache;
    return cache;
}
std::string viewKey(const std::string& lab, const std::string& view, Shaders which,
                    const sandbox::RenderSettings& settings) {
    std::ostringstream key;
    key << lab << "/" << view << "/" << int(which) << "/" << settings.width << "x" << settings.height << "/"
        << settings.frames;
    for (const auto& s : settings.sets) key << "/" << s;
    return key.str();
}

// `views` of `lab`, with one set-up: the student's in the worker, the reference here (or, in a
// handout, the shipped images).
std::vector<sandbox::Image> render(const std::string& lab, const std::vector<std::string>& views, Shaders which,
                                   const sandbox::RenderSettings& settings,
                                   Speculation speculation = Speculation::None) {
    if (which == Shaders::Student) return renderInWorker(lab, views, settings, speculation);
    std::vector<sandbox::Image> images;
    if (!haveReferenceSolutions()) {
        for (const std::string& view : views) {
            const std::string shipped = referenceImageFolder() + "/" + referenceImageName(lab, view, settings);
            if (!sandbox::fileExists(shipped))
                throw std::runtime_error("the reference image " + sandbox::displayPath(shipped) +
                                         " is not in the handout (the instructor's ./sandbox handout makes it)");
            images.push_back(sandbox::readPng(shipped));
        }
        return images;
    }
    useShaders(which);
    std::unique_ptr<sandbox::Lab> instance = sandbox::makeLab(lab);
    images = sandbox::renderLabViews(*instance, glContext(), views, settings);
    if (!config().recordReferences.empty())
        for (size_t i = 0; i < views.size(); ++i) {
            const fs::path to = fs::path(config().recordReferences) / referenceImageName(lab, views[i], settings);
            fs::create_directories(to.parent_path());
            sandbox::writePng(to.string(), images[i]);
        }
    return images;
}

}  // namespace

sandbox::Image renderView(const std::string& lab, const std::string& view, Shaders which,
                          const sandbox::RenderSettings& settings) {
    const std::string key = viewKey(lab, view, which, settings);
    if (auto it = viewCache().find(key); it != viewCache().end()) return it->second;
    const sandbox::Image image = render(lab, {view}, which, settings).front();
    viewCache()[key] = image;
    return image;
}

void renderViews(const std::string& lab, const std::vector<std::string>& views, Shaders which,
                 const sandbox::RenderSettings& settings) {
    // The student's views that failed together are rendered one by one from then on.
    static std::set<std::string> failed;
    std::vector<std::string> missing;
    for (const std::string& view : views)
        if (!viewCache().count(viewKey(lab, view, which, settings))) missing.push_back(view);
    const std::string together = viewKey(lab, joinLines(views), which, settings);
    if (missing.empty() || failed.count(together)) return;
    std::vector<sandbox::Image> images;
    try {
        images = render(lab, missing, which, settings, Speculation::Tentative);
    } catch (const sandbox::ShaderError&) {
        if (which != Shaders::Student) throw;
        failed.insert(together);  // renderView says which view, in the test that renders it
        return;
    } catch (const StudentCodeFailed&) {
        failed.insert(together);
        return;
    }
    for (size_t i = 0; i < missing.size(); ++i) viewCache()[viewKey(lab, missing[i], which, settings)] = images[i];
}

std::vector<ImageArtefact>& currentImages() {
    static std::vector<ImageArtefact> images;
    return images;
}

namespace {
WallClock& wallClockOfTest() {
    static WallClock end = WallClock::None;
    return end;
}
}  // namespace

WallClock currentTestWallClock() { return wallClockOfTest(); }
void noteTimedOut() { wallClockOfTest() = WallClock::TimedOut; }
void noteAfterTimeOut() {
    if (wallClockOfTest() == WallClock::None) wallClockOfTest() = WallClock::AfterTimeOut;
}
void clearWallClock() { wallClockOfTest() = WallClock::None; }

std::vector<FunctionPlot>& currentPlots() {
    static std::vector<FunctionPlot> plots;
    return plots;
}

void recordPlot(const FunctionPlot& plot) {
    auto& plots = currentPlots();
    const auto same = std::find_if(plots.begin(), plots.end(), [&](const FunctionPlot& p) { return p.function == plot.function; });
    if (same != plots.end()) *same = plot;
    else if (plots.size() < kMaxPlotsPerTest) plots.push_back(plot);
}

::testing::AssertionResult imagesMatch(const std::string& label, const sandbox::Image& expected,
                                       const sandbox::Image& yours, const sandbox::CompareOptions& options) {
    const sandbox::CompareResult r = sandbox::compareImages(expected, yours, options);
    ImageArtefact a{label, imagePath(label, "expected"), imagePath(label, "yours"), imagePath(label, "diff")};
    const std::string out = config().outDir.empty() ? scratchFolder() : config().outDir;
    sandbox::writePng(out + "/" + a.expected, expected);
    sandbox::writePng(out + "/" + a.yours, yours);
    sandbox::writePng(out + "/" + a.diff, r.diff);
    a.differing = r.badPixels / double(std::max(1, r.width * r.height));
    currentImages().push_back(a);
    if (r.passed()) return ::testing::AssertionSuccess();
    if (r.sizeMismatch) return ::testing::AssertionFailure() << label << ": " << r.message;
    // AssertionResult formats each insertion on its own, so a manipulator would not stick.
    std::ostringstream percent;
    percent << std::fixed << std::setprecision(1) << 100.0 * r.badPixels / double(std::max(1, r.width * r.height));
    return ::testing::AssertionFailure()
           << label << ": " << r.badPixels << " pixels (" << percent.str()
           << "%) differ from the reference by more than " << options.channelTolerance
           << "/255 (worst difference " << r.maxChannelDiff << "/255); see the Difference image in report.html";
}

std::string renamePaths(const std::string& text, const std::vector<std::pair<std::string, std::string>>& names) {
    std::string result;
    for (std::size_t i = 0; i < text.size();) {
        const auto match = std::find_if(names.begin(), names.end(), [&](const auto& name) {
            return !name.first.empty() && text.compare(i, name.first.size(), name.first) == 0;
        });
        if (match == names.end()) {
            result += text[i++];
        } else {
            result += match->second;
            i += match->first.size();
        }
    }
    return result;
}

std::string currentTestName() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : "another test";
}

std::string str(float v) {
    std::ostringstream s;
    s << std::setprecision(kMessageDigits) << v;
    return s.str();
}
std::string str(const glm::vec3& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
std::string str(const glm::vec4& v) {
    return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}
bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace grading
