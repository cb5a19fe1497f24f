#include "app/app.h"

#include <GLFW/glfw3.h>  // key codes only

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>

#include "app/check_runner.h"
#include "app/panel.h"
#include "core/error.h"
#include "core/paths.h"
#include "framebuffer/framebuffer.h"
#include "gl/gl.h"

namespace sandbox {
namespace {

constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kZoomPerScrollStep = 0.9f;
constexpr int kFirstViewKey = GLFW_KEY_1;
constexpr int kMaxViewKeys = 9;

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// SANDBOX_TIMINGS=1 prints the phases of a run on stderr, for ./sandbox bench.
bool timingsWanted() {
    const char* env = std::getenv("SANDBOX_TIMINGS");
    return env && std::string(env) == "1";
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string joinViewNames(const std::vector<View>& views) {
    std::string names;
    for (const View& v : views) names += (names.empty() ? "" : ", ") + v.name;
    return names;
}

View findView(const Lab& lab, const std::string& name) {
    const std::vector<View> all = lab.views();
    for (const View& v : all)
        if (v.name == name) return v;
    throw UsageError("--view " + name + ": unknown view (this lab has: " + joinViewNames(all) + ")");
}

std::vector<View> selectViews(const Lab& lab, const Options& o) {
    if (!o.view.empty()) return {findView(lab, o.view)};
    const std::vector<View> all = lab.views();
    return o.out.empty() ? all : std::vector<View>{all.front()};
}

Params labParams(Lab& lab, const std::vector<std::string>& sets) {
    Params params;
    lab.declareParams(params);
    for (const std::string& s : sets) params.set(s);
    return params;
}

void configureShaderPaths(const Options& o) {
    std::vector<std::string> overlays;
    if (o.solution && !isDirectory(sourceRoot() + "/shaders/solutions"))
        throw UsageError("--solution: the reference solutions are not in this handout (shaders/solutions/ is "
                         "missing); compare your work with the reference images: ./sandbox check N");
    if (o.solution) overlays.push_back(sourceRoot() + "/shaders/solutions");
    if (!o.shadersDir.empty()) {
        if (!isDirectory(o.shadersDir)) throw UsageError("--shaders " + o.shadersDir + ": no such folder");
        overlays.push_back(o.shadersDir);
    }
    setShaderOverlays(overlays);
}

}  // namespace

App::App(const Options& options, Context& context, Params params)
    : options_(options), context_(context), params_(std::move(params)) {
    if (!context_.headless() && !options_.headless) {
        context_.framebufferSize(width_, height_);
        return;
    }
    width_ = options_.width;
    height_ = options_.height;
    screen_ = std::make_unique<Framebuffer>(width_, height_);
}

App::~App() = default;

Program& App::loadProgram(const std::string& vertexPath, const std::string& fragmentPath) {
    programs_.push_back(Program::fromFiles(vertexPath, fragmentPath));
    return programs_.back();
}

void App::bindScreen() const {
    if (screen_) screen_->bind();
    else Framebuffer::bindDefault(width_, height_);
}

Image App::readScreen() const {
    bindScreen();
    return screen_ ? screen_->readColor() : Framebuffer::readDefault(width_, height_);
}

std::string App::outputPath(const View& view) const {
    return options_.out.empty() ? options_.outDir + "/" + view.name + ".png" : options_.out;
}

void App::renderFrame(Lab& lab, const View& view) {
    bindScreen();
    lab.render(*this, view);
    ++frame_;
}

void App::reloadPrograms(bool force) {
    for (Program& p : programs_) force ? p.reload() : p.reloadIfChanged();
}

void App::runHeadless(Lab& lab, const std::vector<View>& views) {
    const int frames = std::max(options_.frames, 1);
    std::vector<double> frameMs;
    for (const View& view : views) {
        for (int f = 0; f < frames; ++f) {
            const auto start = Clock::now();
            renderFrame(lab, view);
            if (timingsWanted()) {
                glFinish();
                frameMs.push_back(msSince(start));
            }
        }
        const std::string path = outputPath(view);
        writePng(path, readScreen());
        std::cout << path << "\n";
    }
    if (timingsWanted()) std::cerr << "timing frame_ms " << median(frameMs) << "\n";
}

void App::setupAgain(Lab& lab) {
    std::deque<Program> earlier = std::move(programs_);
    programs_.clear();
    try {
        lab.setup(*this);
    } catch (...) {
        // The lab may hold programs of either setup: both stay until a setup succeeds.
        failedSetups_.push_back(std::move(earlier));
        throw;
    }
    failedSetups_.clear();
}

std::vector<std::string> App::shaderErrors() const {
    std::vector<std::string> errors;
    for (const Program& p : programs_)
        if (!p.lastError().empty()) errors.push_back(p.lastError());
    return errors;
}

namespace {

constexpr int kHideKey = GLFW_KEY_H, kSolutionKey = GLFW_KEY_Y, kCameraKey = GLFW_KEY_C;
constexpr size_t kFrameTimeWindow = 60;  // the panel's frame time: the median of this many
// How often the panel's frame time changes: readable, and each change redraws the panel.
constexpr double kFrameTimeRefreshMs = 500.0;
// SANDBOX_TIMINGS=1 leaves out the first frames (at most half of --frames): llvmpipe compiles
// each new state's shader variant when it is first drawn. After them, frames take turns: one
// is ended by glFinish before and after the panel (frame_ms, panel_ms), the next runs free, as
// a student's does, for period_ms: llvmpipe draws at a flush, so glFinish moves work around.
constexpr int kTimingWarmupFrames = 10;
bool finishedFrame(int frame) { return frame % 2 == 0; }
constexpr const char* kGraderProgram = "grader";  // built beside the labs (./sandbox check builds it)

}  // namespace

void App::runWindow(Lab& lab, const std::vector<View>& views) {
    size_t current = 0;
    bool screenshot = false;
    // Asked for by a key or the panel; applied before the next frame.
    bool paramsChanged = false, toggleSolution = false, resetCamera = false;
    std::unique_ptr<Panel> panel;
    if (context_.nativeWindow()) panel = std::make_unique<Panel>(context_, options_.panel);
    auto selectView = [&](size_t index) {
        if (index >= views.size()) return;
        current = index;
        std::cout << "view " << views[current].name << ": " << views[current].description << "\n";
    };
    WindowCallbacks callbacks;
    callbacks.onKey = [&](int key) {
        if (panel && panel->wantsText()) return;  // typed into a text field
        if (key == GLFW_KEY_ESCAPE) context_.requestClose();
        else if (key == GLFW_KEY_R) reloadPrograms(true);
        else if (key == GLFW_KEY_S) screenshot = true;
        else if (key == kHideKey && panel) panel->toggle();
        else if (key == kSolutionKey) toggleSolution = true;
        else if (key == kCameraKey) resetCamera = true;
        else if (key >= kFirstViewKey && key < kFirstViewKey + kMaxViewKeys) selectView(size_t(key - kFirstViewKey));
    };
    callbacks.onDrag = [&](double dx, double dy, bool) {
        if (panel && panel->wantsMouse()) return;
        camera_.orbit(float(-dx) * kOrbitDegreesPerPixel, float(dy) * kOrbitDegreesPerPixel);
    };
    callbacks.onScroll = [&](double dy) {
        if (panel && panel->wantsMouse()) return;
        camera_.zoom(std::pow(kZoomPerScrollStep, float(dy)));
    };
    callbacks.onResize = [&](int w, int h) {
        width_ = std::max(w, 1);
        height_ = std::max(h, 1);
    };
    context_.setCallbacks(callbacks);

    PanelModel model;
    model.lab = lab.name();
    model.summary = lab.summary();
    model.filesToEdit = studentFilesOfLab(lab.name());
    model.solutionAvailable = isDirectory(sourceRoot() + "/shaders/solutions");
    for (const View& v : views) model.views.push_back(v.name + ": " + v.description);

    // Re-runs the lab's setup for a change of parameters, shader root or camera, keeping the
    // orbit unless the camera is reset. A change the lab rejects (it throws) is undone.
    Params applied = params_;
    auto applyChanges = [&] {
        if (!paramsChanged && !toggleSolution && !resetCamera) return;
        if (!toggleSolution && !shaderErrors().empty()) {
            // setup() would fail on the broken file: the change waits until it compiles.
            model.notice = "applies when the shaders compile";
            return;
        }
        if (toggleSolution && !model.solutionAvailable) {
            model.notice = "no reference solutions in a handout: ./sandbox check N compares yours with the reference images";
            toggleSolution = false;
            return;
        }
        const OrbitCamera kept = camera_;
        auto setupAndPickCamera = [&] {
            setupAgain(lab);
            bindScreen();
            lab.render(*this, views[current]);  // the lab puts the view's camera in place
            if (!resetCamera) camera_ = kept;
        };
        if (toggleSolution) {
            options_.solution = !options_.solution;
            configureShaderPaths(options_);
        }
        try {
            setupAndPickCamera();
            applied = params_;
            model.notice = toggleSolution ? (options_.solution ? "reference shaders" : "your shaders") : "";
        } catch (const std::exception& e) {
            model.notice = std::string("not applied: ") + e.what();
            std::cerr << model.notice << "\n";
            params_ = applied;
            if (toggleSolution) {
                options_.solution = !options_.solution;
                configureShaderPaths(options_);
            }
            setupAndPickCamera();  // what worked before; throws on if that fails too
        }
        paramsChanged = toggleSolution = resetCamera = false;
    };

    // The lab's public check, run again when a student file is saved: of the working tree's
    // files only (with --shaders the student's files are elsewhere), for labs with checks.
    std::unique_ptr<CheckRunner> checker;
    const bool checked = std::isdigit(static_cast<unsigned char>(lab.name()[0])) && lab.name().rfind("00_", 0) != 0;
    if (checked && !options_.check)
        model.check = "check: ./sandbox check " + lab.name().substr(0, 2) + " (--no-check: not run here)";
    else if (checked && options_.shadersDir.empty())
        checker = std::make_unique<CheckRunner>(
            lab.name(), model.filesToEdit,
            (std::filesystem::canonical("/proc/self/exe").parent_path() / kGraderProgram).string());
    else if (checked)
        model.check = "check: ./sandbox check " + lab.name().substr(0, 2) + " (not of the files of --shaders)";

    std::deque<double> frameMs;  // loop periods, for the panel
    std::vector<double> timedMs, panelMs, periodMs;  // SANDBOX_TIMINGS=1
    const bool timings = timingsWanted();
    const int warmup = options_.frames > 0 ? std::min(kTimingWarmupFrames, options_.frames / 2) : kTimingWarmupFrames;
    std::cout << "view " << views[current].name << ": " << views[current].description << "\n";
    auto lastStart = Clock::now(), frameTimeShown = lastStart;
    while (!context_.shouldClose()) {
        const auto start = Clock::now();
        const bool finished = timings && frame_ >= warmup && finishedFrame(frame_);
        frameMs.push_back(std::chrono::duration<double, std::milli>(start - lastStart).count());
        lastStart = start;
        if (frameMs.size() > kFrameTimeWindow) frameMs.pop_front();
        if (timings && frame_ > warmup && !finishedFrame(frame_ - 1)) periodMs.push_back(frameMs.back());
        context_.pollEvents();
        reloadPrograms(false);
        applyChanges();
        if (checker) {
            checker->update();
            model.check = checker->status();
            if (const std::string line = checker->takeFinished(); !line.empty()) std::cout << line << std::endl;
        }
        const auto startRender = Clock::now();
        renderFrame(lab, views[current]);
        // --frames N closes the window after N frames and saves the last one, as headless does.
        // The screen is read before the panel is drawn: no saved picture contains it.
        const bool lastFrame = options_.frames > 0 && frame_ >= options_.frames;
        if (screenshot || lastFrame) {
            const std::string path = outputPath(views[current]);
            writePng(path, readScreen());
            std::cout << "saved " << path << "\n";
            model.notice = "saved " + path;
            screenshot = false;
        }
        if (panel) {
            if (finished) glFinish();
            const auto startPanel = Clock::now();
            Framebuffer::bindDefault(width_, height_);
            model.currentView = current;
            model.solution = options_.solution;
            if (msSince(frameTimeShown) >= kFrameTimeRefreshMs) {
                model.frameMs = median({frameMs.begin(), frameMs.end()});
                frameTimeShown = Clock::now();
            }
            model.errors = shaderErrors();
            const PanelRequests asked = panel->draw(model, params_);
            if (!asked.changedParams.empty()) paramsChanged = true;
            if (asked.view >= 0) selectView(size_t(asked.view));
            resetCamera |= asked.resetCamera;
            toggleSolution |= asked.toggleSolution;
            screenshot |= asked.screenshot;
            if (asked.reload) reloadPrograms(true);
            if (finished) {
                glFinish();
                panelMs.push_back(msSince(startPanel));
            }
        }
        if (finished) {
            glFinish();
            timedMs.push_back(msSince(startRender));
        }
        context_.swapBuffers();
        if (lastFrame) break;
    }
    // period_ms: from a free frame's start to the next, swap and events included (what fps is).
    if (timings)
        std::cerr << "timing frame_ms " << median(timedMs) << "\ntiming panel_ms " << median(panelMs)
                  << "\ntiming period_ms " << median(periodMs) << "\n";
}

std::vector<Image> renderLabViews(Lab& lab, Context& context, const std::vector<std::string>& views,
                                  const RenderSettings& settings) {
    Options o;
    o.headless = true;
    o.width = settings.width;
    o.height = settings.height;
    std::vector<View> selected;
    for (const std::string& name : views) selected.push_back(findView(lab, name));
    App app(o, context, labParams(lab, settings.sets));
    lab.setup(app);
    std::vector<Image> images;
    for (const View& view : selected) {
        for (int f = 0; f < std::max(settings.frames, 1); ++f) app.renderFrame(lab, view);
        images.push_back(app.readScreen());
    }
    return images;
}

int runLab(Lab& lab, int argc, char** argv) {
    const std::string program = lab.name();
    try {
        const auto startRun = Clock::now();
        Options o = parseOptions(argc, argv);
        if (o.help) {
            Params params;
            lab.declareParams(params);
            std::cout << program << ": " << lab.summary() << "\n" << usage(argv[0]) << "Views:\n";
            for (const View& v : lab.views()) std::cout << "  " << v.name << "  " << v.description << "\n";
            std::cout << "Parameters (--set):\n" << (params.empty() ? "  none\n" : params.describe());
            return 0;
        }
        Params params = labParams(lab, o.sets);
        if (o.listViews) {
            for (const View& v : lab.views()) std::cout << v.name << "  " << v.description << "\n";
            return 0;
        }
        const std::vector<View> views = selectViews(lab, o);
        if (o.out.empty() && o.outDir.empty()) o.outDir = "out/" + program;
        configureShaderPaths(o);

        const bool window = !o.headless && o.backend != Backend::Egl && o.backend != Backend::OSMesa &&
                            (o.backend == Backend::Glfw || displayAvailable());
        ContextOptions co;
        co.backend = o.backend;
        co.width = o.width;
        co.height = o.height;
        co.title = "GL Shading Sandbox - " + program;
        co.visible = window;
        auto startContext = Clock::now();
        std::unique_ptr<Context> context = createContext(co);
        const double contextMs = msSince(startContext);
        const GLInfo info = queryGLInfo();
        if (o.info) {
            std::cout << "GL_VERSION   " << info.version << "\nGL_RENDERER  " << info.renderer
                      << "\nGL_VENDOR    " << info.vendor << "\nGLSL         " << info.glsl
                      << "\nback-end     " << context->description() << "\n";
            return 0;
        }
        if (o.width > info.maxRenderbufferSize || o.height > info.maxRenderbufferSize)
            throw UsageError("--size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                             ": larger than this GL's maximum renderbuffer size " +
                             std::to_string(info.maxRenderbufferSize));

        App app(o, *context, std::move(params));
        const auto startSetup = Clock::now();
        lab.setup(app);
        glFinish();
        const double setupMs = msSince(startSetup);
        if (window) app.runWindow(lab, views);
        else app.runHeadless(lab, views);
        if (timingsWanted())
            std::cerr << "timing context_ms " << contextMs << "\ntiming setup_ms " << setupMs
                      << "\ntiming total_ms " << msSince(startRun) << "\n";
        return 0;
    } catch (const ShaderError& e) {
        std::cerr << e.what() << "\n";  // already "path:line: message", as editors expect
        return int(e.code());
    } catch (const Error& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return int(e.code());
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return int(ExitCode::Failure);
    }
}

}  // namespace sandbox
