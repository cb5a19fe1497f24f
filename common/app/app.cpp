#include "app/app.h"

#include <algorithm>
#include <deque>
#include <iostream>
#include <utility>

#include "app/timing.h"
#include "core/error.h"
#include "core/paths.h"
#include "framebuffer/framebuffer.h"
#include "gl/gl.h"

namespace sandbox {
namespace {

using timing::Clock;
using timing::median;
using timing::msSince;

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
    else Framebuffer::bindDefault(width_, height_, screenX_);
}

Image App::readScreen() const {
    bindScreen();
    return screen_ ? screen_->readColor() : Framebuffer::readDefault(width_, height_, screenX_);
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
    for (Program& p : programs_)
        if (force ? p.reload() : p.reloadIfChanged()) ++reloads_;
}

void App::runHeadless(Lab& lab, const std::vector<View>& views) {
    const int frames = std::max(options_.frames, 1);
    std::vector<double> frameMs;
    for (const View& view : views) {
        for (int f = 0; f < frames; ++f) {
            const auto start = Clock::now();
            renderFrame(lab, view);
            if (timing::wanted()) {
                glFinish();
                frameMs.push_back(msSince(start));
            }
        }
        const std::string path = outputPath(view);
        writePng(path, readScreen());
        std::cout << path << "\n";
    }
    if (timing::wanted()) std::cerr << "timing frame_ms " << median(frameMs) << "\n";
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

std::vector<Image> renderLabViews(Lab& lab, Context& context, const std::vector<std::string>& views,
                                  const RenderSettings& settings) {
    Options o;
    o.headless = true;
    o.width = settings.width;
    o.height = settings.height;
    std::vector<View> selected;
    for (const std::string& name : views) selected.push_back(findView(lab, name));
    App app(o, context, settings.params ? *settings.params : labParams(lab, settings.sets));
    lab.setup(app);
    std::vector<Image> images;
    for (const View& view : selected) {
        if (settings.camera) {
            app.renderFrame(lab, view);  // puts the view's camera in place, then it is replaced
            app.camera() = *settings.camera;
        }
        for (int f = 0; f < std::max(settings.frames, 1); ++f) app.renderFrame(lab, view);
        images.push_back(app.readScreen());
    }
    return images;
}

int runLab(std::unique_ptr<Lab> owned, int argc, char** argv) {
    Lab& lab = *owned;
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
        // The lab's GL objects are deleted while its context is current: the lab goes before
        // the context (a window's GL library may be unloaded with it).
        const std::unique_ptr<Lab> labBeforeContext = std::move(owned);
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
        if (timing::wanted())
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
