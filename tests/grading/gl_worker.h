#pragma once
// The GL worker: a student's shaders are compiled and run in a process of their own, jailed
// (containment.h), never in the grader's. The graded test asks it to evaluate a GLSL body on
// cases or to render a lab view, and gets back only numbers and pixels; the test, in the
// grader's process, decides. The worker sees the framework's shaders and a tree of the
// student files (the lab under test's from the submission, earlier labs' from the reference
// solutions, later labs' not at all), and an #include in them reaches nothing else.
//
// A request has the time left of the current test (its alarm) less a margin. When it runs
// out, the worker is killed and the student files its current program included are marked
// as timed out; a later request that builds a program with one of them fails at once
// ("timed out earlier"), so a hanging shader costs its lab the time limit once.
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/app.h"
#include "image/image.h"

namespace grading {

struct GpuCase;
struct GpuTexture;

// The worker's side: the program grader_gl_worker TREE (worker_main.cpp), which has none of
// the graded tests. Answers requests on stdin until it closes.
int runGlWorker(const std::string& tree);
bool inGlWorker();

// A request the student's code did not answer: a time-out, "timed out earlier", a crash of
// the worker. The message is the student's feedback.
struct StudentCodeFailed : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The grader's side. Throws sandbox::ShaderError for a student shader that does not build,
// StudentCodeFailed as above.
std::vector<glm::vec4> evaluateInWorker(const std::vector<std::string>& includes, const std::string& body,
                                        const std::vector<GpuCase>& cases, const std::vector<GpuTexture>& textures);
// Tentative: a request made ahead of need (several views at once), which may take only half
// of the test's time left and, when that runs out, blames no student file for the time-out:
// the caller asks again for what it needs, and that request blames the file that hangs.
enum class Speculation { None, Tentative };
// The views of `lab` with one set-up of it, in order.
std::vector<sandbox::Image> renderInWorker(const std::string& lab, const std::vector<std::string>& views,
                                           const sandbox::RenderSettings& settings,
                                           Speculation speculation = Speculation::None);
// Starts the worker before the tests (a GoogleTest environment), so that its start-up is no
// test's time. Returns true, for a static initialiser.
bool startWorkerBeforeTests();

}  // namespace grading
