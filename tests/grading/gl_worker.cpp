#include "gl_worker.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "app/lab_registry.h"
#include "containment.h"
#include "core/error.h"
#include "core/paths.h"
#include "gl/gl.h"
#include "harness.h"
#include "process/process.h"
#include "shader/program.h"
#include "worker_protocol.h"

namespace fs = std::filesystem;

namespace grading {
namespace {

// Start-up: a context on llvmpipe, on a busy machine.
constexpr double kWorkerStartSeconds = 30.0;
// The worker lives for one lab's tests; each request has its test's time limit besides.
constexpr double kWorkerCpuSeconds = 1800.0;
// llvmpipe's JIT and its threads (one per core) need room of their own.
constexpr std::uint64_t kWorkerMemoryBytes = 8192 * kMiB;
constexpr std::uint64_t kWorkerProcesses = 128;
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

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); !from.empty() && at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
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
        const std::vector<std::string> student = studentFilesOf(files);
        for (const std::string& f : student)
            if (skip_.count(f)) throw SkippedFile(f);
        send({{{"kind", "built"}, {"files", joinLines(student)}}});
    }
    // The previous program's draws end here, so a hang there is still attributed to it.
    void current(const std::vector<std::string>& files) {
        glFinish();
        send({{{"kind", "using"}, {"files", joinLines(studentFilesOf(files))}}});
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
        const auto values = evaluateGlslHere(splitLines(request.at("includes")), request.at("body"), cases);
        return {{{"kind", "values"}, {"values", packFloats(values)}}};
    }
    Message render(const Message& request) {
        sandbox::RenderSettings settings;
        settings.width = parseCount(request.at("width"), "width");
        settings.height = parseCount(request.at("height"), "height");
        settings.frames = parseCount(request.at("frames"), "frames");
        settings.sets = splitLines(request.at("sets"));
        std::unique_ptr<sandbox::Lab> lab = sandbox::makeLab(request.at("lab"));
        const sandbox::Image image = sandbox::renderLabViews(*lab, glContext(), {request.at("view")}, settings).front();
        return {{{"kind", "image"},
                 {"width", std::to_string(image.width)},
                 {"height", std::to_string(image.height)},
                 {"pixels", std::string(image.pixels.begin(), image.pixels.end())}}};
    }
    Message error(const std::string& kind, const std::string& message) const {
        // The student's files by the names of their repository, not of the worker's tree.
        return {{{"kind", "error"}, {"class", kind}, {"message", replaceAll(message, shaders_, "shaders/")}}};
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

std::string currentTestName() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : "before the tests";
}

std::string listed(const std::vector<std::string>& files) {
    std::string text;
    for (const std::string& f : files) text += (text.empty() ? "" : ", ") + ("shaders/" + f);
    return text;
}

class WorkerClient {
    using Clock = std::chrono::steady_clock;

public:
    Message request(Message m) {
        start();
        std::vector<std::string> skip;
        for (const auto& [file, test] : timedOut_) skip.push_back(file);
        m.fields["skip"] = joinLines(skip);
        const double seconds = secondsForStudentCode();
        const Clock::time_point deadline = after(seconds);
        writeAll(child_->in(), encode(m));
        std::vector<std::string> current, built;
        for (;;) {
            std::optional<Message> reply = receive(deadline);
            if (!reply) timedOut(seconds, current.empty() ? built : current);
            const std::string& kind = reply->at("kind");
            if (kind == "using") current = splitLines(reply->at("files"));
            else if (kind == "built") for (const std::string& f : splitLines(reply->at("files"))) built.push_back(f);
            else if (kind == "error") failed(*reply);
            else return *reply;
        }
    }

    void start() {
        if (child_) return;
        const std::string home = scratchFolder() + "/gl-worker", tree = home + "/tree";
        if (!fs::exists(tree)) {
            fs::create_directories(tree + "/shaders");
            writeStudentTree(tree);
        }
        std::string exe = fs::canonical("/proc/self/exe").string();
        Jail j;
        j.role = Role::GlWorker;
        // A copy of its own: the build folder is unreadable to its user once a dropped-user run
        // protected it (protectSecrets, which leaves it so), and bubblewrap, as that user, must
        // reach the program's path too.
        fs::copy_file(exe, home + "/grader", fs::copy_options::overwrite_existing);
        exe = home + "/grader";
        j.readOnly = frameworkShaderFolders();
        j.readOnly.push_back(exe);
        for (const char* folder : kLabDataFolders)
            if (fs::is_directory(sandbox::sourceRoot() + "/" + folder)) j.readOnly.push_back(sandbox::sourceRoot() + "/" + folder);
        j.writable = {home};
        j.workDir = home;
        j.limits.cpuSeconds = kWorkerCpuSeconds;
        j.limits.memoryBytes = kWorkerMemoryBytes;
        j.limits.processes = kWorkerProcesses;
        for (const char* name : kPassedEnvironment)
            if (const char* value = std::getenv(name)) j.env[name] = value;
        j.env["SANDBOX_ROOT"] = sandbox::sourceRoot();
        const Jailed jailed = jail({exe, "--gl-worker", tree}, j);
        child_ = std::make_unique<sandbox::ChildProcess>(jailed.argv, jailed.options);
        reader_ = {};
        const Clock::time_point deadline = after(kWorkerStartSeconds);
        std::optional<Message> ready = receive(deadline);
        if (!ready || ready->at("kind") != "ready") {
            const std::string why = ready && ready->has("message") ? ready->at("message") : "it did not answer";
            stop();
            throw std::runtime_error("the grader's GL worker could not start: " + why);
        }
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
        std::string err = r.err.size() > kShownStderrChars ? r.err.substr(r.err.size() - kShownStderrChars) : r.err;
        throw StudentCodeFailed("the GL worker running your shaders ended (" + r.describe(0) + ")" +
                                (err.empty() ? "" : ":\n" + err));
    }
    [[noreturn]] void timedOut(double seconds, std::vector<std::string> culprits) {
        stop();
        if (culprits.empty())
            for (const std::string& f : sandbox::studentFiles())
                if (labOfStudentFile(f) == config().lab) culprits.push_back(f);
        for (const std::string& f : culprits) timedOut_.emplace(f, currentTestName());
        throw StudentCodeFailed("your shader timed out after " + str(float(seconds)) + " s in " + listed(culprits) +
                                " (a loop that never ends?); this lab's later tests that use it fail at once");
    }
    [[noreturn]] void failed(const Message& reply) {
        const std::string& kind = reply.at("class");
        if (kind == "shader") throw sandbox::ShaderError(reply.at("message"));
        if (kind == "skipped") {
            const std::string& file = reply.at("file");
            const auto it = timedOut_.find(file);
            throw StudentCodeFailed("your " + listed({file}) + " timed out earlier (in " +
                                    (it == timedOut_.end() ? std::string("another test") : it->second) +
                                    "), so this test did not run it again");
        }
        throw std::runtime_error(reply.at("message"));
    }
    void stop() {
        if (child_) child_->end();
        child_.reset();
    }

    std::unique_ptr<sandbox::ChildProcess> child_;
    MessageReader reader_;
    std::map<std::string, std::string> timedOut_;  // student file -> the test it timed out in
};

WorkerClient& client() {
    static WorkerClient c;
    return c;
}

class StartWorker : public ::testing::Environment {
public:
    void SetUp() override {
        try {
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
                                        const std::vector<GpuCase>& cases) {
    std::vector<glm::vec4> inputs;
    for (const GpuCase& c : cases) inputs.insert(inputs.end(), c.in.begin(), c.in.end());
    const Message reply = client().request(
        {{{"kind", "evaluate"}, {"includes", joinLines(includes)}, {"body", body}, {"cases", packFloats(inputs)}}});
    std::vector<glm::vec4> values = unpackFloats(reply.at("values"));
    if (values.size() != cases.size()) throw ProtocolError("the GL worker answered with the wrong number of values");
    return values;
}

sandbox::Image renderInWorker(const std::string& lab, const std::string& view, const sandbox::RenderSettings& settings) {
    const Message reply = client().request({{{"kind", "render"},
                                             {"lab", lab},
                                             {"view", view},
                                             {"width", std::to_string(settings.width)},
                                             {"height", std::to_string(settings.height)},
                                             {"frames", std::to_string(settings.frames)},
                                             {"sets", joinLines(settings.sets)}}});
    sandbox::Image image(parseCount(reply.at("width"), "width"), parseCount(reply.at("height"), "height"));
    const std::string& pixels = reply.at("pixels");
    if (pixels.size() != image.pixels.size()) throw ProtocolError("the GL worker sent an image of the wrong size");
    std::copy(pixels.begin(), pixels.end(), image.pixels.begin());
    return image;
}

bool startWorkerBeforeTests() {
    ::testing::AddGlobalTestEnvironment(new StartWorker);
    return true;
}

}  // namespace grading
