#pragma once
// What graded tests use: the lab under test, the student's or the reference shaders, GLSL
// functions evaluated on the GPU, lab views rendered in-process, and image comparison with
// the Expected | Yours | Difference artefacts of the report.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/app.h"
#include "app/reference_images.h"
#include "image/compare.h"
#include "image/image.h"
#include "function_plot.h"
#include "results.h"
#include "worker_protocol.h"

namespace grading {

struct Config {
    int lab = 0;               // the lab under test
    std::string submission;    // a folder mirroring the repository, or "" for the working tree
    bool solution = false;     // grade the reference solutions themselves
    std::string outDir;        // where images go
    std::string recordReferences;  // when set, every reference view rendered is also written here
};
void setConfig(const Config& config);
const Config& config();

// This process's scratch folder (harness shaders, student builds, the GL worker's folder),
// removed when it exits. A new folder (mkdtemp: never one that exists already, which student
// code of an earlier run could have planted), inside $SANDBOX_GRADER_SCRATCH when the grader's
// parent set it (the parent removes that, with what a child ended by its alarm left).
std::string scratchFolder();
std::string makeScratchFolder();  // a new one, as above; the caller removes it
inline constexpr const char* kRunScratchVariable = "SANDBOX_GRADER_SCRATCH";

// The headless GL context of this process ($SANDBOX_GL, default egl), made on first use.
sandbox::Context& glContext();

enum class Shaders {
    Student,    // the lab under test's student files from the submission (or working tree, or
                // solutions with --solution); earlier labs' from the solutions. They run in the
                // GL worker (gl_worker.h), never in this process.
    Reference,  // every student file from shaders/solutions/, in this process; in a handout
                // (no solutions) a view comes from the shipped reference images instead
};
void useShaders(Shaders which);

// Where a handout's reference images are and their names: app/reference_images.h.
using sandbox::referenceImageFolder;
using sandbox::referenceImageName;
bool haveReferenceSolutions();

// ---- GLSL functions on the GPU ----
// One case: up to four vec4 inputs, seen by the GLSL body as in0..in3.
struct GpuCase {
    std::array<glm::vec4, 4> in{};
};
// A test texture the body samples (the harness declares it), no mipmaps, so texture() filters
// with `filter` and texelFetch reads the texels. By its shape:
//   Plane      `uniform sampler2D <sampler>`: an RGBA8 image of any size (row 0 is v = 0,
//              texture/texture.h), GL_REPEAT in both directions.
//   Cube       `uniform samplerCube <sampler>`: sandbox::CubeMap of six square faces
//              (texture.h's face convention), seamless filtering as lab 06 enables it.
//   FaceArray  `uniform sampler2DArray <sampler>`: the same faces as sandbox::CubeFaceArray
//              (layer i is face i, texel for texel as the cube map stores it).
// For Cube and FaceArray `image` holds the six faces in GL order one above the other (face i
// in rows i N .. (i + 1) N - 1, N = its width): cubeTexture() stacks them.
// At most worker_protocol.h's kMaxTextures, each at most kMaxTextureSide texels a side.
enum class TexelFilter { Nearest, Linear };
struct GpuTexture {
    std::string sampler;  // a GLSL identifier other than uIn0..uIn3, e.g. "uImage"
    sandbox::Image image;
    TexelFilter filter = TexelFilter::Nearest;
    TextureShape shape = TextureShape::Plane;
};
// A Cube or FaceArray texture of six square faces of one size (GL order +X, -X, +Y, -Y, +Z, -Z).
GpuTexture cubeTexture(const std::string& sampler, const std::array<sandbox::Image, kCubeFaces>& faces,
                       TextureShape shape, TexelFilter filter = TexelFilter::Nearest);

// Compiles a harness fragment shader that #includes `includes` (root-relative, e.g.
// "01_diffuse/diffuse.glsl") with the current useShaders() choice and runs `body` once per
// case; body assigns the vec4 `result`, e.g.
//   "result = vec4(lambertDiffuse(in0.xyz, in0.w, in1.w, in1.xyz, in2.xyz), 0.0);"
// and may sample `textures` by their names. Results come back as RGBA32F. Throws
// sandbox::ShaderError when the student's file does not compile (the message names the
// student's file and line), std::invalid_argument for a texture the harness cannot bind.
std::vector<glm::vec4> evaluateGlsl(const std::vector<std::string>& includes, const std::string& body,
                                    const std::vector<GpuCase>& cases, const std::vector<GpuTexture>& textures = {});

// The same, in this process with the current useShaders() paths (the GL worker's own).
std::vector<glm::vec4> evaluateGlslHere(const std::vector<std::string>& includes, const std::string& body,
                                        const std::vector<GpuCase>& cases,
                                        const std::vector<GpuTexture>& textures = {});

// "01_diffuse/diffuse.glsl" -> 1
int labOfStudentFile(const std::string& relative);

// Why the student file `path`, below the folder `root` (a submission), is not the student's
// own: it is a symbolic link, or a folder on its way from `root` is one (to the reference
// solutions, say). "" when neither; `shownAs` names the file in the sentence.
std::string linkRefusal(const std::string& root, const std::string& path, const std::string& shownAs);

// What is left of the current graded test's time (this process's alarm, the grader's
// --test-timeout) less a margin, for student code run on its behalf, so that the test reports
// a hang itself and the lab's other tests still run; without an alarm, kStudentRunSeconds.
double secondsForStudentCode();
inline constexpr double kStudentRunSeconds = 30.0;

// ---- whole views ----
// One view of a lab rendered with the given shaders (cached per process).
sandbox::Image renderView(const std::string& lab, const std::string& view, Shaders which,
                          const sandbox::RenderSettings& settings = {});
// The views of `views` not cached yet, rendered with ONE set-up of the lab (on llvmpipe a
// lab's set-up, its programs and textures, is most of a render's time) and cached for
// renderView. The student's views are asked for tentatively (gl_worker.h: half the test's time
// left, and a hang blames no file): when they fail together (a compile error, a hang), nothing
// is cached and they are rendered one by one from then on, each test's own view reporting what
// happened to it.
void renderViews(const std::string& lab, const std::vector<std::string>& views, Shaders which,
                 const sandbox::RenderSettings& settings = {});

// Compares the student's image with the reference; writes the three images for the report
// and fails with a message naming how many pixels differ and the worst one.
::testing::AssertionResult imagesMatch(const std::string& label, const sandbox::Image& expected,
                                       const sandbox::Image& yours, const sandbox::CompareOptions& options = {});

// The images a test has written so far (for the listener).
struct ImageArtefact {
    std::string label, expected, yours, diff;  // relative to config().outDir
    double differing = 0;                       // the share of pixels that differ
};
std::vector<ImageArtefact>& currentImages();

// How the wall clock ended the current test's student code (results.h): noteTimedOut() where
// it timed out, noteAfterTimeOut() where it did not run because it had earlier.
WallClock currentTestWallClock();
void noteTimedOut();
void noteAfterTimeOut();
void clearWallClock();

// The function plots the current test has recorded (function_check.h's matchesOracle), for
// the listener; recording a function's plot again replaces the earlier one (a test may check
// once, then again with the likely mistake named).
std::vector<FunctionPlot>& currentPlots();
void recordPlot(const FunctionPlot& plot);

// ---- messages ----
// `text` with, at each position, the first of `names` that starts there replaced (paths of
// the grader's scratch folders by the names the student knows).
std::string renamePaths(const std::string& text, const std::vector<std::pair<std::string, std::string>>& names);
// "Lab04.FaceNormal", the graded test running now; "another test" outside one.
std::string currentTestName();
std::string str(float v);
std::string str(const glm::vec3& v);
std::string str(const glm::vec4& v);
bool finite(const glm::vec4& v);

}  // namespace grading
