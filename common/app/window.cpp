// The window's loop: input, the panel, the background check, and what the window shows
// (yours, the reference, the difference). App::runWindow hands over to WindowLoop.
#include <GLFW/glfw3.h>  // key codes only

#include <glm/gtc/matrix_transform.hpp>

#include <cctype>
#include <cmath>
#include <deque>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/app.h"
#include "app/check_runner.h"
#include "app/comparison.h"
#include "app/lab_registry.h"
#include "app/panel.h"
#include "app/reference_images.h"
#include "app/timing.h"
#include "core/error.h"
#include "core/paths.h"
#include "framebuffer/framebuffer.h"
#include "gl/gl.h"

namespace sandbox {
namespace {

using timing::Clock;

constexpr float kOrbitDegreesPerPixel = 0.4f;  // camera and light drags alike
constexpr float kZoomPerScrollStep = 0.9f;
constexpr int kFirstViewKey = GLFW_KEY_1;
constexpr int kMaxViewKeys = 9;
constexpr int kHideKey = GLFW_KEY_H, kShowKey = GLFW_KEY_Y, kCameraKey = GLFW_KEY_C;
constexpr size_t kFrameTimeWindow = 60;           // the panel's frame time: the median of this many
// How often the panel's frame time changes: readable, and each change redraws the panel.
constexpr double kFrameTimeRefreshMs = 500.0;
// SANDBOX_TIMINGS=1 leaves out the first frames (at most half of --frames): llvmpipe compiles
// each new state's shader variant when it is first drawn. After them, frames take turns: one
// is ended by glFinish before and after the panel (frame_ms, panel_ms), the next runs free, as
// a student's does, for period_ms: llvmpipe draws at a flush, so glFinish moves work around.
constexpr int kTimingWarmupFrames = 10;
bool finishedFrame(int frame) { return frame % 2 == 0; }
constexpr const char* kGraderProgram = "grader";  // built beside the labs (./sandbox check builds it)
// A difference is made again once what it depends on stayed put this long: each one renders
// the lab twice afresh, too slow for every frame of a drag.
constexpr double kDifferenceSettleMs = 250.0;

// `v` (world space) turned about world +y by `yaw` and about `right` by `pitch`, in degrees.
glm::vec3 turned(const glm::vec3& v, float yaw, float pitch, const glm::vec3& right) {
    const glm::mat4 aboutUp = glm::rotate(glm::mat4(1.0f), glm::radians(yaw), glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat4 aboutRight = glm::rotate(glm::mat4(1.0f), glm::radians(pitch), right);
    return glm::vec3(aboutRight * aboutUp * glm::vec4(v, 0.0f));
}

}  // namespace

class WindowLoop {
public:
    WindowLoop(App& app, Lab& lab, const std::vector<View>& views);
    void run();

private:
    // What the picture over the scene depends on; unset (view npos) when there is none.
    struct OverlayKey {
        Showing showing = Showing::Yours;
        size_t view = std::string::npos;
        glm::mat4 camera{0.0f};
        std::vector<Params::Value> params;
        int reloads = 0, width = 0, height = 0;
        bool operator==(const OverlayKey& o) const {
            return showing == o.showing && view == o.view && camera == o.camera && params == o.params &&
                   reloads == o.reloads && width == o.width && height == o.height;
        }
    };

    void installCallbacks();
    void selectView(size_t index);
    void dragLight(double dx, double dy);
    void applyChanges();
    void setupKeepingCamera();
    void updateCheck();
    void updateOverlay();
    void showOverlay(const OverlayKey& key);
    Image renderAfresh(const RenderSettings& settings, bool solution);
    int besidePanel() const;
    void drawScene(int left);
    void save();
    void drawPanel(bool finished);

    App& app_;
    Lab& lab_;
    const std::vector<View>& views_;
    size_t current_ = 0;
    // Asked for by a key, the mouse or the panel; applied before the next frame.
    bool screenshot_ = false, paramsChanged_ = false, resetCamera_ = false;
    std::optional<Showing> askedShowing_;
    Showing showing_ = Showing::Yours;
    const bool solutionsHere_;  // the instructor's tree; a handout ships reference images instead
    const bool referenceHere_;
    std::string dragged_;       // the parameter the right mouse button turns ("": none)
    std::unique_ptr<Panel> panel_;
    int windowWidth_, windowHeight_;  // framebuffer pixels
    PanelModel model_;
    Params applied_;            // the parameters of the last setup that worked
    std::unique_ptr<CheckRunner> checker_;
    ImageOverlay overlay_;
    OverlayKey shownKey_, seenKey_;
    Clock::time_point seenSince_ = Clock::now();
    std::deque<double> frameMs_;  // loop periods, for the panel
    // SANDBOX_TIMINGS=1: render + panel and the panel alone (finished), the loop period.
    const bool timings_ = timing::wanted();
    std::vector<double> timedMs_, panelMs_, periodMs_;
    Clock::time_point frameTimeShown_ = Clock::now();
};

void App::runWindow(Lab& lab, const std::vector<View>& views) { WindowLoop(*this, lab, views).run(); }

WindowLoop::WindowLoop(App& app, Lab& lab, const std::vector<View>& views)
    : app_(app),
      lab_(lab),
      views_(views),
      solutionsHere_(isDirectory(sourceRoot() + "/shaders/solutions")),
      referenceHere_(solutionsHere_ || isDirectory(referenceImageFolder() + "/" + lab.name())),
      windowWidth_(app.width_),
      windowHeight_(app.height_),
      applied_(app.params_) {
    if (app_.context_.nativeWindow()) panel_ = std::make_unique<Panel>(app_.context_, app_.options_.panel);
    if (app_.options_.solution) showing_ = Showing::Reference;
    model_.lab = lab.name();
    model_.summary = lab.summary();
    model_.filesToEdit = studentFilesOfLab(lab.name());
    model_.referenceAvailable = referenceHere_;
    for (const View& v : views) model_.views.push_back(v.name + ": " + v.description);
    for (const std::string& name : app_.params_.names())
        if (app_.params_.drag(name) != Params::Drag::None) {
            model_.draggable.push_back(name);
            dragged_ = name;  // the lab's own, declared after the shared ones
        }
    installCallbacks();

    // The lab's public check, run again when a student file is saved: of the working tree's
    // files only (with --shaders the student's files are elsewhere), for labs with checks.
    const std::string number = lab.name().substr(0, 2);
    const bool checked = std::isdigit(static_cast<unsigned char>(lab.name()[0])) && number != "00";
    if (checked && !app_.options_.check)
        model_.check = "check: ./sandbox check " + number + " (--no-check: not run here)";
    else if (checked && app_.options_.shadersDir.empty())
        checker_ = std::make_unique<CheckRunner>(
            lab.name(), model_.filesToEdit,
            (std::filesystem::canonical("/proc/self/exe").parent_path() / kGraderProgram).string());
    else if (checked)
        model_.check = "check: ./sandbox check " + number + " (not of the files of --shaders)";
}

void WindowLoop::installCallbacks() {
    WindowCallbacks callbacks;
    callbacks.onKey = [this](int key) {
        if (panel_ && panel_->wantsText()) return;  // typed into a text field
        if (key == GLFW_KEY_ESCAPE) app_.context_.requestClose();
        else if (key == GLFW_KEY_R) app_.reloadPrograms(true);
        else if (key == GLFW_KEY_S) screenshot_ = true;
        else if (key == kHideKey && panel_) panel_->toggle();
        else if (key == kShowKey) askedShowing_ = nextShowing(askedShowing_.value_or(showing_));
        else if (key == kCameraKey) resetCamera_ = true;
        else if (key >= kFirstViewKey && key < kFirstViewKey + kMaxViewKeys) selectView(size_t(key - kFirstViewKey));
    };
    callbacks.onDrag = [this](double dx, double dy, bool left) {
        if (panel_ && panel_->wantsMouse()) return;
        if (left) app_.camera_.orbit(float(-dx) * kOrbitDegreesPerPixel, float(dy) * kOrbitDegreesPerPixel);
        else dragLight(dx, dy);
    };
    callbacks.onScroll = [this](double dy) {
        if (panel_ && panel_->wantsMouse()) return;
        app_.camera_.zoom(std::pow(kZoomPerScrollStep, float(dy)));
    };
    callbacks.onResize = [this](int w, int h) {
        windowWidth_ = std::max(w, 1);
        windowHeight_ = std::max(h, 1);
    };
    app_.context_.setCallbacks(callbacks);
}

void WindowLoop::selectView(size_t index) {
    if (index >= views_.size()) return;
    current_ = index;
    std::cout << "view " << views_[current_].name << ": " << views_[current_].description << "\n";
}

// Turns the light as the camera orbits: right and left about world +y, up and down about the
// camera's right axis; a point about the camera's target, a direction as it is.
void WindowLoop::dragLight(double dx, double dy) {
    if (dragged_.empty()) return;
    Params& params = app_.params_;
    const glm::mat4 view = app_.camera_.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);  // the camera's +x, in world space
    const float yaw = float(dx) * kOrbitDegreesPerPixel, pitch = float(dy) * kOrbitDegreesPerPixel;
    glm::vec3 v = params.getVec3(dragged_);
    if (params.drag(dragged_) == Params::Drag::Point) {
        const glm::vec3 target = app_.camera_.target();
        v = target + turned(v - target, yaw, pitch, right);
    } else {
        v = turned(v, yaw, pitch, right);
    }
    params.setValue(dragged_, v);
    paramsChanged_ = true;
}

// Re-runs the lab's setup for a change of parameters, of shaders (yours or the reference
// solutions) or of camera. A change the lab rejects (it throws) is undone.
void WindowLoop::applyChanges() {
    if (askedShowing_) {
        const Showing asked = *askedShowing_;
        askedShowing_.reset();
        if (asked != Showing::Yours && !referenceHere_)
            model_.notice = "no reference here: this handout has no reference images of " + lab_.name();
        else
            showing_ = asked;
    }
    Options& options = app_.options_;
    const bool wantSolution = showing_ == Showing::Reference && solutionsHere_;
    const bool switchShaders = wantSolution != options.solution;
    if (!paramsChanged_ && !resetCamera_ && !switchShaders) return;
    if (!switchShaders && !app_.shaderErrors().empty()) {
        // setup() would fail on the broken file: the change waits until it compiles.
        model_.notice = "applies when the shaders compile";
        return;
    }
    auto useShaders = [&](bool solution) {
        options.solution = solution;
        configureShaderPaths(options);
    };
    if (switchShaders) useShaders(wantSolution);
    try {
        setupKeepingCamera();
        applied_ = app_.params_;
        model_.notice = switchShaders ? (wantSolution ? "reference shaders" : "your shaders") : "";
    } catch (const std::exception& e) {
        model_.notice = std::string("not applied: ") + e.what();
        std::cerr << model_.notice << "\n";
        app_.params_ = applied_;
        if (switchShaders) useShaders(!wantSolution);
        if (switchShaders) showing_ = options.solution ? Showing::Reference : Showing::Yours;
        setupKeepingCamera();  // what worked before; throws on if that fails too
    }
    paramsChanged_ = resetCamera_ = false;
}

void WindowLoop::setupKeepingCamera() {
    const OrbitCamera kept = app_.camera_;
    app_.setupAgain(lab_);
    app_.bindScreen();
    lab_.render(app_, views_[current_]);  // the lab puts the view's camera in place
    if (!resetCamera_) app_.camera_ = kept;
}

void WindowLoop::updateCheck() {
    if (!checker_) return;
    checker_->update();
    model_.check = checker_->status();
    if (const std::string line = checker_->takeFinished(); !line.empty()) std::cout << line << std::endl;
}

// The picture over the scene: none for yours and the live reference solutions; a handout's
// reference image; a difference, made again when what it shows changed and settled.
void WindowLoop::updateOverlay() {
    if (showing_ == Showing::Yours || (showing_ == Showing::Reference && solutionsHere_)) {
        overlay_.clear();
        shownKey_ = OverlayKey{};
        model_.comparison = showing_ == Showing::Yours ? "" : "the reference solutions' shaders";
        return;
    }
    OverlayKey key;
    key.showing = showing_;
    key.view = current_;
    key.reloads = app_.reloads_;
    if (showing_ == Showing::Difference && solutionsHere_) {  // as the window shows it now
        key.camera = app_.camera_.view();
        for (const std::string& name : app_.params_.names()) key.params.push_back(app_.params_.value(name));
        key.width = windowWidth_ - besidePanel();  // the scene's area, as drawn beside the panel
        key.height = windowHeight_;
    }
    if (key == shownKey_) return;
    if (!(key == seenKey_)) {
        seenKey_ = key;
        seenSince_ = Clock::now();
    }
    const bool anew = shownKey_.view != key.view || shownKey_.showing != key.showing;
    if (!anew && timing::msSince(seenSince_) < kDifferenceSettleMs) return;
    shownKey_ = key;
    showOverlay(key);
}

void WindowLoop::showOverlay(const OverlayKey& key) {
    const View& view = views_[current_];
    try {
        Difference d;
        if (solutionsHere_) {
            RenderSettings settings;
            settings.width = key.width;
            settings.height = key.height;
            settings.params = app_.params_;
            settings.camera = app_.camera_;
            d = differenceOf(renderAfresh(settings, true), renderAfresh(settings, false));
            model_.comparison = "difference from the reference solutions: " + d.describe();
        } else {
            const std::optional<ShippedReference> shipped = shippedReference(lab_.name(), view.name);
            if (!shipped) {
                overlay_.clear();
                model_.comparison = "no reference image of " + view.name + " in this handout: another view has one";
                return;
            }
            const std::string how = std::to_string(shipped->settings.width) + "x" +
                                    std::to_string(shipped->settings.height) + ", default camera and parameters";
            const Image reference = readPng(shipped->path);
            if (key.showing == Showing::Reference) {
                overlay_.show(reference);
                model_.comparison = "the reference image (" + how + ")";
                return;
            }
            d = differenceOf(reference, renderAfresh(shipped->settings, false));
            model_.comparison = "difference from the reference image (" + how + "): " + d.describe();
        }
        overlay_.show(d.heatMap);
        model_.comparison += "; black: the same, red to white: differs";
        std::cout << lab_.name() << " " << view.name << " difference: " << d.describe() << std::endl;
    } catch (const ShaderError&) {
        overlay_.clear();
        model_.comparison = "difference: your shaders do not compile (the error is below)";
    } catch (const std::exception& e) {
        overlay_.clear();
        model_.comparison = std::string("difference: ") + e.what();
    }
}

// The current view rendered by a new instance of the lab, with your shaders or the reference
// solutions, leaving the window's lab and the shader search path as they were.
Image WindowLoop::renderAfresh(const RenderSettings& settings, bool solution) {
    Options options = app_.options_;
    options.solution = solution;
    struct RestorePaths {
        const Options& options;
        ~RestorePaths() { configureShaderPaths(options); }
    } restore{app_.options_};
    configureShaderPaths(options);
    const std::unique_ptr<Lab> fresh = makeLab(lab_.name());
    return renderLabViews(*fresh, app_.context_, {views_[current_].name}, settings).front();
}

// The columns at the window's left that the shown panel takes (0 with none, or no room beside it).
int WindowLoop::besidePanel() const {
    const int left = panel_ ? panel_->coveredColumns() : 0;
    return left < windowWidth_ ? left : 0;
}

// One frame of the lab on the window right of its `left` columns. Drawn there, not copied:
// llvmpipe takes longer to copy a picture onto the window than to draw most views.
void WindowLoop::drawScene(int left) {
    app_.screenX_ = left;
    app_.width_ = windowWidth_ - left;
    app_.height_ = windowHeight_;
    app_.renderFrame(lab_, views_[current_]);
}

void WindowLoop::save() {
    const View& view = views_[current_];
    std::string path = app_.outputPath(view);
    if (showing_ != Showing::Yours && app_.options_.out.empty())
        path = app_.options_.outDir + "/" + view.name + "_" + showingName(showing_) + ".png";
    writePng(path, overlay_.empty() ? app_.readScreen() : Framebuffer::readDefault(windowWidth_, windowHeight_));
    std::cout << "saved " << path << "\n";
    model_.notice = "saved " + path;
}

void WindowLoop::drawPanel(bool finished) {
    if (!panel_) return;
    if (finished) glFinish();
    const auto start = Clock::now();
    Framebuffer::bindDefault(windowWidth_, windowHeight_);
    model_.currentView = current_;
    model_.showing = showing_;
    model_.dragged = dragged_;
    if (timing::msSince(frameTimeShown_) >= kFrameTimeRefreshMs) {
        model_.frameMs = timing::median({frameMs_.begin(), frameMs_.end()});
        frameTimeShown_ = Clock::now();
    }
    model_.errors = app_.shaderErrors();
    const PanelRequests asked = panel_->draw(model_, app_.params_);
    if (!asked.changedParams.empty()) paramsChanged_ = true;
    if (asked.view >= 0) selectView(size_t(asked.view));
    if (asked.show >= 0) askedShowing_ = Showing(asked.show);
    if (!asked.drag.empty()) dragged_ = asked.drag;
    resetCamera_ |= asked.resetCamera;
    screenshot_ |= asked.screenshot;
    if (asked.reload) app_.reloadPrograms(true);
    if (finished) {
        glFinish();
        panelMs_.push_back(timing::msSince(start));
    }
}

void WindowLoop::run() {
    Context& context = app_.context_;
    std::cout << "view " << views_[current_].name << ": " << views_[current_].description << "\n";
    const int frames = app_.options_.frames;
    const int warmup = frames > 0 ? std::min(kTimingWarmupFrames, frames / 2) : kTimingWarmupFrames;
    auto lastStart = Clock::now();
    while (!context.shouldClose()) {
        const auto start = Clock::now();
        const bool finished = timings_ && app_.frame_ >= warmup && finishedFrame(app_.frame_);
        frameMs_.push_back(std::chrono::duration<double, std::milli>(start - lastStart).count());
        lastStart = start;
        if (frameMs_.size() > kFrameTimeWindow) frameMs_.pop_front();
        if (timings_ && app_.frame_ > warmup && !finishedFrame(app_.frame_ - 1)) periodMs_.push_back(frameMs_.back());
        context.pollEvents();
        app_.reloadPrograms(false);
        applyChanges();
        updateCheck();
        updateOverlay();
        const auto startRender = Clock::now();
        // --frames N closes the window after N frames and saves the last one, as headless does.
        // A saved picture is the whole window's, read before the panel is drawn: no saved
        // picture contains the panel. The window shows the scene beside the panel.
        const bool lastFrame = app_.options_.frames > 0 && app_.frame_ + 1 >= app_.options_.frames;
        const bool saving = screenshot_ || lastFrame;
        const int beside = besidePanel();
        if (!overlay_.empty()) {
            overlay_.draw(windowWidth_, windowHeight_, beside);
            ++app_.frame_;
        } else {
            drawScene(saving ? 0 : beside);
        }
        if (saving) {
            save();
            screenshot_ = false;
            if (!lastFrame && overlay_.empty() && beside > 0) drawScene(beside);
        }
        drawPanel(finished);
        if (finished) {
            glFinish();
            timedMs_.push_back(timing::msSince(startRender));
        }
        context.swapBuffers();
        if (lastFrame) break;
    }
    // period_ms: from a free frame's start to the next, swap and events included (what fps is).
    if (timings_)
        std::cerr << "timing frame_ms " << timing::median(timedMs_) << "\ntiming panel_ms "
                  << timing::median(panelMs_) << "\ntiming period_ms " << timing::median(periodMs_) << "\n";
}

}  // namespace sandbox
