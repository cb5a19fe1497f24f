#pragma once
// What every lab program shares: the command line, the GL back-end, the window loop or the
// headless frames, and writing the views. A lab is a subclass of Lab, registered with
// SANDBOX_LAB (app/lab_registry.h); labs/lab_main.cpp hands it to runLab().
//
// The lab draws "to the screen" with app.bindScreen(): the window's framebuffer (the part of
// it beside the panel, while the panel is shown), or headless a framework-owned FBO of the
// same size, so the lab's code is the same in both modes.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/options.h"
#include "app/params.h"
#include "camera/camera.h"
#include "context/context.h"
#include "image/image.h"
#include "shader/program.h"

namespace sandbox {

class Framebuffer;

struct View {
    std::string name;
    std::string description;
};

class App;

class Lab {
public:
    virtual ~Lab() = default;
    virtual std::string name() const = 0;     // "00_hello"
    virtual std::string summary() const = 0;  // one line, for --help and ./sandbox list
    virtual std::vector<View> views() const = 0;
    // Declares the lab's --set parameters with their defaults.
    virtual void declareParams(Params&) {}
    // With the context current: load shaders, build meshes and textures. Called once per
    // App; the grader may call it again with a new App, so replace what an earlier call made.
    virtual void setup(App& app) = 0;
    // One frame of `view`, drawn after app.bindScreen() (already bound when called).
    virtual void render(App& app, const View& view) = 0;
};

class App {
public:
    // Draws into the window when the context has one and options.headless is off; otherwise
    // into a screen FBO of options.width x options.height.
    App(const Options& options, Context& context, Params params);
    ~App();

    // Loads a program (paths relative to the shader root) that reloads when its files change.
    Program& loadProgram(const std::string& vertexPath, const std::string& fragmentPath);

    // The window (the part of it beside its panel), or the headless screen FBO; sets the
    // viewport to the screen, which scene::forEachPanel divides.
    void bindScreen() const;
    int width() const { return width_; }
    int height() const { return height_; }
    float aspect() const { return float(width_) / float(height_); }

    OrbitCamera& camera() { return camera_; }
    const Params& params() const { return params_; }
    const Options& options() const { return options_; }
    int frame() const { return frame_; }
    Context& context() { return context_; }

    // What the screen shows now, bottom row first.
    Image readScreen() const;

    // Run by runLab(): every selected view headless, or the window loop.
    void runHeadless(Lab& lab, const std::vector<View>& views);
    void runWindow(Lab& lab, const std::vector<View>& views);

    // Binds the screen and draws one frame of `view`.
    void renderFrame(Lab& lab, const View& view);

    // Runs lab.setup(*this) again, as the window does after a parameter or the shader root
    // changed. The programs the earlier setup loaded are dropped once the new one returned;
    // when it throws they stay (the lab may hold either) and the exception goes on.
    void setupAgain(Lab& lab);
    size_t programCount() const { return programs_.size(); }
    // The error of each program whose last reload failed ("file:line: message" lines).
    std::vector<std::string> shaderErrors() const;

private:
    friend class WindowLoop;  // app/window.cpp: runWindow's state and steps
    void reloadPrograms(bool force);
    std::string outputPath(const View& view) const;

    Options options_;
    Context& context_;
    Params params_;
    int width_, height_;
    int screenX_ = 0;  // the window's screen: its left column in framebuffer 0 (right of the panel)
    std::unique_ptr<Framebuffer> screen_;  // headless only
    std::deque<Program> programs_;         // deque: references stay valid as it grows
    // Earlier setups' programs, kept while a later setup failed (setupAgain).
    std::vector<std::deque<Program>> failedSetups_;
    OrbitCamera camera_;
    int frame_ = 0;
    int reloads_ = 0;  // programs rebuilt from changed files
};

// Renders views of a lab headlessly with the current context and returns them (bottom row
// first), in the order asked: for tests, the grader and the figures. `sets` are --set
// assignments. Throws like runLab would (UsageError for an unknown view or parameter,
// ShaderError for shaders).
struct RenderSettings {
    int width = Options::kDefaultSize, height = Options::kDefaultSize;
    std::vector<std::string> sets;
    int frames = 1;
    // The window's state, for its difference view: these parameters instead of the lab's
    // defaults and `sets`, and this camera instead of each view's (after one frame with it).
    std::optional<Params> params;
    std::optional<OrbitCamera> camera;
};
std::vector<Image> renderLabViews(Lab& lab, Context& context, const std::vector<std::string>& views,
                                  const RenderSettings& settings = {});

// Parses the command line, creates the context and runs the lab. Returns the exit code;
// every error is one line on stderr naming the argument or file.
// The lab is destroyed before its GL context.
int runLab(std::unique_ptr<Lab> lab, int argc, char** argv);

}  // namespace sandbox
