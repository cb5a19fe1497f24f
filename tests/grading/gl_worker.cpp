#include "gl_worker.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>

#include "app/lab_registry.h"
#include "containment.h"
#include "context/context.h"
#include "core/error.h"
#include "core/paths.h"
#include "gl/gl.h"
#include "harness.h"
#include "process/process.h"
#include "shader/program.h"
#include "submission_text.h"
#include "worker_protocol.h"

namespace fs = std::filesystem;

namespace grading {
namespace {

// Start-up: a context on llvmpipe, on a busy machine.
constexpr double kWorkerStartSeconds = 30.0;
constexpr double kWorkerFinishSeconds = 5.0;
// Of a test's time left, what a tentative request may take (the rest is for asking again).
constexpr double kTentativeShare = 0.5;
// The worker lives for one lab's tests; each request has its test's time limit besides.
constexpr double kWorkerCpuSeconds = 1800.0;
// llvmpipe's JIT and its threads (one per core) need room of their own.
constexpr std::uint64_t kWorkerMemoryBytes = 8192 * kMiB;
constexpr std::uint64_t kWorkerProcesses = 128;
// All the worker's processes together (its cgroup): llvmpipe with a lab's largest textures.
constexpr std::uint64_t kWorkerJailMemoryBytes = 3072 * kMiB;
constexpr std::size_t kReadChunk = std::size_t(1) << 16;
constexpr std::size_t kShownStderrChars = 2000;
// The environment a GL back-end reads; nothing else of the grader's reaches the worker.
constexpr const char* kPassedEnvironment[] = {"SANDBOX_GL",       "SANDBOX_EGL_PLATFORM", "SANDBOX_OSMESA_LIBRARY",
                                              "LP_NUM_THREADS",   "GALLIUM_DRIVER",       "LIBGL_ALWAYS_SOFTWARE",
                                              "EGL_PLATFORM",     "MESA_LOADER_DRIVER_OVERRIDE"};
// Project folders a lab reads at run time besides its shaders (images, models).
constexpr const char* kLabDataFolders[] = {"assets"};
constexpr const char* kSolutionsFolder = "solutions";
constexpr const char* kStudentFileList = "student-files.txt";
// Beside the grader in the build (tests/grading/worker_main.cpp).
constexpr const char* kWorkerProgram = "grader_gl_worker";
// Mesa's shader cache for the worker, kept between runs (compiling on llvmpipe is most of a
// test's time): one per worker user, so that no other user's program can write to it.
constexpr const char* kRootShaderCache = "/var/cache/sandbox-grading";
constexpr const char* kUserShaderCache = "/.cache/sandbox-grading";

// A build with no headless back-end that starts here renders in a hidden window (context.cpp
// createContext): the worker is then given the display, X's sockets and its cookie, read-only.
constexpr const char* kX11Sockets = "/tmp/.X11-unix";
void passDisplay(Jail& j) {
    for (const char* name : {"DISPLAY", "XAUTHORITY"})
        if (const char* value = std::getenv(name); value && *value) j.env[name] = value;
    if (fs::is_directory(kX11Sockets)) j.readOnly.push_back(kX11Sockets);
    if (const char* cookie = std::getenv("XAUTHORITY"); cookie && fs::is_regular_file(cookie)) j.readOnly.push_back(cookie);
}

std::string workerShaderCache() {
    const unsigned uid = jailUid(Role::GlWorker);
    const char* home = std::getenv("HOME");
    const std::string dir = uid ? std::string(kRootShaderCache) + "/mesa-" + std::to_string(uid)
                                : std::string(home && *home ? home : "/tmp") + kUserShaderCache;
    fs::create_directories(dir);
    return dir;
}

bool& workerFlag() {
    static bool flag = false;
    return flag;
}

void writeAll(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw ProtocolError("cannot write to the GL worker's pipe");
        done += std::size_t(n);
    }
}

// The framework's shader folders: every folder of the shader root but the solutions.
std::vector<std::string> frameworkShaderFolders() {
    std::vector<std::string> folders;
    for (const auto& entry : fs::directory_iterator(sandbox::shaderRoot()))
        if (entry.is_directory() && entry.path().filename() != kSolutionsFolder) folders.push_back(entry.path().string());
    return folders;
}

// ---------------------------------------------------------------- the worker's side

struct SkippedFile : std::runtime_error {
    explicit SkippedFile(const std::string& f) : std::runtime_error(f), file(f) {}
    std::string file;
};

class Worker {
public:
    explicit Worker(const std::string& tree) : shaders_((fs::path(tree) / "shaders").string() + "/") {
        // The protocol has stdout to itself; anything a lab or the driver prints goes to stderr.
        protocol_ = dup(STDOUT_FILENO);
        dup2(STDERR_FILENO, STDOUT_FILENO);
        std::map<std::string, std::string> overrides;
        std::ifstream list(fs::path(tree) / kStudentFileList);
        for (std::string f; std::getline(list, f);)
            if (!f.empty()) overrides[f] = shaders_ + f;  // absent from the tree: "cannot open", no fallback
        sandbox::setShaderOverlays({});
        sandbox::setShaderOverrides(overrides);
        std::vector<std::string> roots = frameworkShaderFolders();
        roots.push_back(shaders_);
        sandbox::setIncludeRoots(roots);
        sandbox::setProgramObserver({[this](const std::vector<std::string>& files) { built(files); },
                                     [this](const std::vector<std::string>& files) { current(files); }});
    }

    int run() {
        try {
            glContext();
        } catch (const std::exception& e) {
            send({{{"kind", "error"}, {"class", "context"}, {"message", e.what()}}});
            return 1;
        }
        send({{{"kind", "ready"}}});
        MessageReader reader;
        char buffer[kReadChunk];
        for (;;) {
            std::optional<Message> request = reader.next();
            if (request) {
                send(answer(*request));
                continue;
            }
            const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return 0;
            reader.feed(buffer, std::size_t(n));
        }
    }

private:
    std::vector<std::string> studentFilesOf(const std::vector<std::string>& files) const {
        std::vector<std::string> student;
        for (const std::string& f : files)
            if (f.rfind(shaders_, 0) == 0) student.push_back(f.substr(shaders_.size()));
        return student;
    }
    void built(const std::vector<std::string>& files) {
        send({{{"kind", "built"}, {"files", joinLines(studentFilesOf(files))}}});
    }
    // A program that would run a file that timed out is not run: a view that only builds it
    // (a lab builds all its programs) still renders. The previous program's draws end here,
    // so a hang there is still attributed to it.
    void current(const std::vector<std::string>& files) {
        const std::vector<std::string> student = studentFilesOf(files);
        for (const std::string& f : student)
            if (skip_.count(f)) throw SkippedFile(f);
        glFinish();
        send({{{"kind", "using"}, {"files", joinLines(student)}}});
    }

    Message answer(const Message& request) {
        try {
            const std::vector<std::string> skip = splitLines(request.at("skip"));
            skip_ = std::set<std::string>(skip.begin(), skip.end());
            const std::string& kind = request.at("kind");
            if (kind == "evaluate") return evaluate(request);
            if (kind == "render") return render(request);
            return error("protocol", "unknown request '" + kind + "'");
        } catch (const SkippedFile& e) {
            Message m = error("skipped", e.file);
            m.fields["file"] = e.file;
            return m;
        } catch (const sandbox::ShaderError& e) {
            return error("shader", e.what());
        } catch (const std::exception& e) {
            return error("other", e.what());
        }
    }
    Message evaluate(const Message& request) {
        const std::vector<glm::vec4> inputs = unpackFloats(request.at("cases"));
        std::vector<GpuCase> cases(inputs.size() / 4);
        for (std::size_t i = 0; i < cases.size(); ++i)
            for (int k = 0; k < 4; ++k) cases[i].in[k] = inputs[i * 4 + k];
        std::vector<GpuTexture> textures;
        for (const TextureField& t : takeTextures(request)) {
            GpuTexture texture{t.sampler, sandbox::Image(t.width, t.height * t.layers()),
                               t.linear ? TexelFilter::Linear : TexelFilter::Nearest, t.shape};
            std::copy(t.rgba.begin(), t.rgba.end(), texture.image.pixels.begin());
            textures.push_back(std::move(texture));
        }
        const auto values = evaluateGlslHere(splitLines(request.at("includes")), request.at("body"), cases, textures);
        return {{{"kind", "values"}, {"values", packFloats(values)}}};
    }
    Message render(const Message& request) {
        sandbox::RenderSettings settings;
        settings.width = parseCount(request.at("width"), "width");
        settings.height = parseCount(request.at("height"), "height");
        settings.frames = parseCount(request.at("frames"), "frames");
        settings.sets = splitLines(request.at("sets"));
        std::unique_ptr<sandbox::Lab> lab = sandbox::makeLab(request.at("lab"));
        const std::vector<sandbox::Image> images =
            sandbox::renderLabViews(*lab, glContext(), splitLines(request.at("views")), settings);
        std::string pixels;  // the images one after the other, all of the settings' size
        for (const sandbox::Image& image : images) pixels.append(image.pixels.begin(), image.pixels.end());
        return {{{"kind", "images"},
                 {"width", std::to_string(images.empty() ? 0 : images.front().width)},
                 {"height", std::to_string(images.empty() ? 0 : images.front().height)},
                 {"pixels", pixels}}};
    }
    Message error(const std::string& kind, const std::string& message) const {
        // The student's files by the names of their repository, not of the worker's tree.
        // A log of megabytes (a macro that makes thousands of errors) is cut before it is sent.
        return {{{"kind", "error"},
                 {"class", kind},
                 {"message", cutSubmissionText(renamePaths(message, {{shaders_, "shaders/"}}))}}};
    }
    void send(const Message& m) { writeAll(protocol_, encode(m)); }

    std::string shaders_;
    int protocol_ = -1;
    std::set<std::string> skip_;
};

// ---------------------------------------------------------------- the grader's side

// The student files as the worker sees them (see gl_worker.h); a file that is a link, or is
// reached through one, or is not a file, becomes a shader error naming it.
void writeStudentTree(const std::string& tree) {
    const Config& c = config();
    const std::string root = sandbox::sourceRoot(), solutions = root + "/shaders/solutions/";
    const bool haveSolutions = fs::is_directory(solutions);
    const std::string studentRoot = c.submission.empty() ? root : c.submission;
    std::ofstream list(fs::path(tree) / kStudentFileList);
    for (const std::string& f : sandbox::studentFiles()) {
        list << f << "\n";
        const int lab = labOfStudentFile(f);
        if (lab > c.lab) continue;
        const bool reference = haveSolutions && (lab < c.lab || c.solution);
        const fs::path from = reference ? fs::path(solutions + f) : fs::path(studentRoot) / "shaders" / f;
        const fs::path to = fs::path(tree) / "shaders" / f;
        fs::create_directories(to.parent_path());
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(from, ec))) continue;
        const std::string refused = reference ? "" : linkRefusal(studentRoot, from.string(), "shaders/" + f);
        if (refused.empty() && fs::is_regular_file(from)) {
            fs::copy_file(from, to, fs::copy_options::overwrite_existing);
        } else {
            const std::string why = refused.empty() ? "shaders/" + f + " is not a file: submit the file itself" : refused;
            std::ofstream(to) << "#error " << why << "\n";
        }
    }
}

// The names a GLSL body calls: "result = vec4(faceNormal(in0.xyz, in1.xyz), 0.0);" -> vec4, faceNormal.
std::vector<std::string> calledNames(const std::string& body) {
    static const std::regex call(R"(([A-Za-z_]\w*)\s*\()");
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(body.begin(), body.end(), call); it != std::sregex_iterator(); ++it)
        names.push_back((*it)[1]);
    return names;
}

// Whether a GLSL file defines function `name`: a line that starts with a type, then the name
// ("vec3 faceNormal(vec3 dPdx, vec3 dPdy) {"), not a call ("return normalize(n);").
bool defines(const std::string& file, const std::string& name) {
    const std::regex definition("^\\s*(\\w+\\s+)+" + name + "\\s*\\(");
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, definition) && m.str(0).find("return") == std::string::npos) return true;
    }
    return false;
}

std::string listed(const std::vector<std::string>& files) {
    std::string text;
    for (const std::string& f : files) text += (text.empty() ? "" : ", ") + ("shaders/" + f);
    return text;
}

class WorkerClient {
    using Clock = std::chrono::steady_clock;

public:
    // At the end of the tests the worker finishes by itself (Mesa writes its shader cache).
    ~WorkerClient() {
        if (child_) child_->finish(kWorkerFinishSeconds);
    }

    // A speculative request (Speculation::Tentative) has a share of the time left and, when it
    // runs out, blames no file: the worker is ended, and its caller asks again, piece by piece.
    Message request(Message m, Speculation speculation = Speculation::None) {
        start();
        // A view runs every function of its files; a GLSL body only the functions it calls.
        const bool evaluate = m.at("kind") == "evaluate";
        const std::vector<std::string> calls = evaluate ? calledNames(m.at("body")) : std::vector<std::string>{};
        for (const std::string& name : calls)
            if (const auto it = timedOutFunctions_.find(name); it != timedOutFunctions_.end()) {
                noteAfterTimeOut();
                throw StudentCodeFailed("your " + name + " timed out earlier (in " + it->second +
                                        "), so this test did not run it again");
            }
        std::vector<std::string> skip;
        for (const auto& [file, timeout] : timedOut_)
            if (!evaluate || timeout.inView) skip.push_back(file);
        m.fields["skip"] = joinLines(skip);
        const bool tentative = speculation == Speculation::Tentative;
        const double seconds = secondsForStudentCode() * (tentative ? kTentativeShare : 1.0);
        const Clock::time_point deadline = after(seconds);
        writeAll(child_->in(), encode(m));
        std::vector<std::string> current, built;
        for (;;) {
            std::optional<Message> reply = receive(deadline);
            if (!reply && tentative) {
                stop();
                throw StudentCodeFailed("the GL worker did not answer a tentative request in " + str(float(seconds)) + " s");
            }
            if (!reply) timedOut(seconds, current.empty() ? built : current, calls);
            const std::string& kind = reply->at("kind");
            if (kind == "using") current = splitLines(reply->at("files"));
            else if (kind == "built") for (const std::string& f : splitLines(reply->at("files"))) built.push_back(f);
            else if (kind == "error") failed(*reply);
            else return *reply;
        }
    }

    // Starts the worker (if it is not running) and waits until it is ready.
    void start() {
        spawn();
        if (ready_) return;
        const Clock::time_point deadline = after(kWorkerStartSeconds);
        std::optional<Message> ready = receive(deadline);
        if (!ready || ready->at("kind") != "ready") {
            const std::string why = ready && ready->has("message") ? ready->at("message") : "it did not answer";
            stop();
            throw std::runtime_error("the grader's GL worker could not start: " + why);
        }
        ready_ = true;
    }

    // Starts the worker without waiting for it: it makes its context while this process does too.
    void spawn() {
        if (child_) return;
        const std::string home = scratchFolder() + "/gl-worker", tree = home + "/tree", root = home + "/root";
        tree_ = tree;
        // The worker's own folder holds all it sees of the project: copies of this program, of
        // the framework's shaders and the labs' data (the repository, its build folder or
        // their parents may be closed to the worker's user: a checkout in /root,
        // protectSecrets), and the student tree.
        if (!prepared_) {
            fs::remove_all(home);
            fs::create_directories(tree + "/shaders");
            fs::create_directories(root + "/shaders");
            writeStudentTree(tree);
            const fs::path program = fs::canonical("/proc/self/exe").parent_path() / kWorkerProgram;
            std::error_code linked;  // a link where it can be (the same file system), else a copy
            fs::create_hard_link(program, home + "/" + kWorkerProgram, linked);
            if (linked) fs::copy_file(program, home + "/" + kWorkerProgram);
            for (const std::string& folder : frameworkShaderFolders())
                fs::copy(folder, root + "/shaders/" + fs::path(folder).filename().string(), fs::copy_options::recursive);
            for (const char* folder : kLabDataFolders)
                if (fs::is_directory(sandbox::sourceRoot() + "/" + folder))
                    fs::copy(sandbox::sourceRoot() + "/" + folder, root + "/" + folder, fs::copy_options::recursive);
            prepared_ = true;
        }
        const std::string exe = home + "/" + kWorkerProgram;
        Jail j;
        j.role = Role::GlWorker;
        const std::string cache = workerShaderCache();
        j.writable = {home, cache};
        j.env["MESA_SHADER_CACHE_DIR"] = cache;
        j.workDir = home;
        j.limits.cpuSeconds = kWorkerCpuSeconds;
        j.limits.memoryBytes = kWorkerMemoryBytes;
        j.limits.jailMemoryBytes = kWorkerJailMemoryBytes;
        j.limits.processes = kWorkerProcesses;
        for (const char* name : kPassedEnvironment)
            if (const char* value = std::getenv(name)) j.env[name] = value;
        if (sandbox::headlessNeedsDisplay()) passDisplay(j);
        j.env["SANDBOX_ROOT"] = root;
        jailed_ = jail({exe, tree}, j);
        child_ = std::make_unique<sandbox::ChildProcess>(jailed_.argv, jailed_.options);
        reader_ = {};
        ready_ = false;
    }

private:
    static Clock::time_point after(double seconds) {
        return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }

    // The next message, or nullopt at the deadline; the worker's end is StudentCodeFailed.
    std::optional<Message> receive(Clock::time_point deadline) {
        char buffer[kReadChunk];
        for (;;) {
            if (std::optional<Message> m = reader_.next()) return m;
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
            if (left <= 0) return std::nullopt;
            pollfd p{child_->out(), POLLIN, 0};
            if (poll(&p, 1, int(left)) <= 0) continue;
            const ssize_t n = read(child_->out(), buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) died();
            reader_.feed(buffer, std::size_t(n));
        }
    }
    [[noreturn]] void died() {
        const sandbox::ProcessResult r = child_->end();
        child_.reset();
        ready_ = false;
        std::string err = r.err.size() > kShownStderrChars ? r.err.substr(r.err.size() - kShownStderrChars) : r.err;
        throw StudentCodeFailed("the GL worker running your shaders ended (" + describeJailedEnd(r, jailed_, 0) + ")" +
                                (err.empty() ? "" : ":\n" + err));
    }
    // The hang is in the lab's own student files among them (earlier labs' are the reference).
    // `calls`: the names a GLSL body called (none for a view); those that the culprit files
    // define are not run again, nor the files in views.
    [[noreturn]] void timedOut(double seconds, const std::vector<std::string>& files,
                               const std::vector<std::string>& calls) {
        stop();
        std::vector<std::string> culprits;  // each once: a view's programs share their files
        for (const std::string& f : files)
            if (labOfStudentFile(f) == config().lab && std::find(culprits.begin(), culprits.end(), f) == culprits.end())
                culprits.push_back(f);
        if (culprits.empty())
            for (const std::string& f : sandbox::studentFiles())
                if (labOfStudentFile(f) == config().lab) culprits.push_back(f);
        std::vector<std::string> functions;
        for (const std::string& name : calls)
            for (const std::string& f : culprits)
                if (defines(tree_ + "/shaders/" + f, name)) functions.push_back(name);
        const bool inView = functions.empty();
        for (const std::string& f : culprits) timedOut_.emplace(f, TimeOut{currentTestName(), inView});
        for (const std::string& name : functions) timedOutFunctions_.emplace(name, currentTestName());
        noteTimedOut();
        throw StudentCodeFailed("your shader timed out after " + str(float(seconds)) + " s in " + listed(culprits) +
                                " (a loop that never ends?); this lab's later tests that use it fail at once");
    }
    [[noreturn]] void failed(const Message& reply) {
        const std::string& kind = reply.at("class");
        if (kind == "shader") throw sandbox::ShaderError(reply.at("message"));
        if (kind == "skipped") {
            const std::string& file = reply.at("file");
            const auto it = timedOut_.find(file);
            noteAfterTimeOut();
            throw StudentCodeFailed("your " + listed({file}) + " timed out earlier (in " +
                                    (it == timedOut_.end() ? std::string("another test") : it->second.test) +
                                    "), so this test did not run it again");
        }
        throw std::runtime_error(reply.at("message"));
    }
    void stop() {
        if (child_) child_->end();
        child_.reset();
        ready_ = false;
    }

    std::unique_ptr<sandbox::ChildProcess> child_;
    Jailed jailed_;  // how the worker was started: its limits and cgroup
    bool prepared_ = false;  // the worker's folder is ready
    bool ready_ = false;     // the worker said so
    MessageReader reader_;
    struct TimeOut {
        std::string test;  // where it timed out
        bool inView;       // in a view (or a body whose function is unknown): the whole file is suspect
    };
    std::map<std::string, TimeOut> timedOut_;                // student file ->
    std::map<std::string, std::string> timedOutFunctions_;  // function -> the test it timed out in
    std::string tree_;
};

WorkerClient& client() {
    static WorkerClient c;
    return c;
}

class StartWorker : public ::testing::Environment {
public:
    void SetUp() override {
        try {
            client().spawn();
            glContext();  // this process's own, for the reference, while the worker makes its
            client().start();
        } catch (const std::exception&) {
            // The first test that needs it tries again and reports why.
        }
    }
};

}  // namespace

bool inGlWorker() { return workerFlag(); }

int runGlWorker(const std::string& tree) {
    workerFlag() = true;
    return Worker(tree).run();
}

std::vector<glm::vec4> evaluateInWorker(const std::vector<std::string>& includes, const std::string& body,
                                        const std::vector<GpuCase>& cases, const std::vector<GpuTexture>& textures) {
    std::vector<glm::vec4> inputs;
    for (const GpuCase& c : cases) inputs.insert(inputs.end(), c.in.begin(), c.in.end());
    Message request{
        {{"kind", "evaluate"}, {"includes", joinLines(includes)}, {"body", body}, {"cases", packFloats(inputs)}}};
    std::vector<TextureField> fields;
    for (const GpuTexture& t : textures)
        fields.push_back({t.sampler, t.image.width,
                          t.shape == TextureShape::Plane ? t.image.height : t.image.height / kCubeFaces,
                          t.filter == TexelFilter::Linear, t.shape,
                          std::string(t.image.pixels.begin(), t.image.pixels.end())});
    putTextures(request, fields);
    const Message reply = client().request(request);
    std::vector<glm::vec4> values = unpackFloats(reply.at("values"));
    if (values.size() != cases.size()) throw ProtocolError("the GL worker answered with the wrong number of values");
    return values;
}

std::vector<sandbox::Image> renderInWorker(const std::string& lab, const std::vector<std::string>& views,
                                           const sandbox::RenderSettings& settings, Speculation speculation) {
    const Message reply = client().request({{{"kind", "render"},
                                             {"lab", lab},
                                             {"views", joinLines(views)},
                                             {"width", std::to_string(settings.width)},
                                             {"height", std::to_string(settings.height)},
                                             {"frames", std::to_string(settings.frames)},
                                             {"sets", joinLines(settings.sets)}}},
                                           speculation);
    const int width = parseCount(reply.at("width"), "width"), height = parseCount(reply.at("height"), "height");
    const std::string& pixels = reply.at("pixels");
    const std::size_t bytes = std::size_t(width) * std::size_t(height) * sandbox::Image::kChannels;
    if (pixels.size() != views.size() * bytes) throw ProtocolError("the GL worker sent images of the wrong size");
    std::vector<sandbox::Image> images;
    for (std::size_t i = 0; i < views.size(); ++i) {
        sandbox::Image image(width, height);
        std::copy(pixels.begin() + std::ptrdiff_t(i * bytes), pixels.begin() + std::ptrdiff_t((i + 1) * bytes),
                  image.pixels.begin());
        images.push_back(std::move(image));
    }
    return images;
}

bool startWorkerBeforeTests() {
    ::testing::AddGlobalTestEnvironment(new StartWorker);
    return true;
}

}  // namespace grading
