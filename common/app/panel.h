#pragma once
// The window's panel (Dear ImGui): the lab's task and the file to edit, its parameters as
// sliders, checkboxes and colour pickers, the views, camera reset, yours/reference/difference, the frame
// time, and the shader errors in red (those even when the panel is hidden). It draws from a
// small model and reports what the user asked for; the App acts on it. Headless runs never
// make one, and the App reads the screen before the panel is drawn, so no saved or graded
// picture contains it.
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/comparison.h"
#include "app/params.h"

struct ImDrawData;
struct ImDrawList;

namespace sandbox {

class Context;
class Framebuffer;

// What the panel shows.
struct PanelModel {
    std::string lab, summary;             // "01_diffuse", the lab's one line
    std::vector<std::string> filesToEdit;  // root-relative, e.g. "shaders/01_diffuse/diffuse.glsl"
    std::vector<std::string> views;        // "name: description"
    size_t currentView = 0;
    Showing showing = Showing::Yours;      // yours, the reference or the difference
    bool referenceAvailable = true;        // the solutions, or a handout's reference images
    std::string comparison;                // what the reference or difference shows
    std::vector<std::string> draggable;    // the parameters the right mouse button can turn
    std::string dragged;                   // the one it turns
    double frameMs = 0.0;                  // median of the last frames
    std::vector<std::string> errors;       // shader errors now, "file:line: message" lines
    std::string notice;                    // the last screenshot's path, a rejected value...
    std::string check;                     // the lab's public check: its result, or why none
};

// What the user asked for in this frame.
struct PanelRequests {
    std::vector<std::string> changedParams;  // already set in the Params given to draw()
    int view = -1;                           // >= 0: show this view
    bool resetCamera = false;
    int show = -1;                           // >= 0: show this Showing
    std::string drag;                        // non-empty: the right mouse button turns this
    bool reload = false;
    bool screenshot = false;
};

class Panel {
public:
    // Keys, shown in the panel and handled by the App.
    static constexpr const char* kHideKeyName = "H";
    static constexpr const char* kShowKeyName = "Y";
    static constexpr const char* kCameraKeyName = "C";
    // Where the panel sits (window pixels, top left), so that tests know its widgets.
    static constexpr float kX = 0.0f, kY = 0.0f, kWidth = 300.0f;

    // Installs ImGui on the context's GLFW window, chaining to the callbacks the context set.
    explicit Panel(Context& context, bool visible);
    ~Panel();
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;

    // One frame: builds the panel (when visible) and the error overlay, changing `params` as
    // the user asks, and draws them into the bound default framebuffer. The panel is drawn
    // again only when what it shows changes, and copied from that picture in between.
    PanelRequests draw(const PanelModel& model, Params& params);

    bool visible() const { return visible_; }
    // The columns at the window's left (framebuffer pixels) that the panel's opaque window
    // covered from top to bottom in the last frame, while it is still shown; else 0.
    int coveredColumns() const { return visible_ ? coveredColumns_ : 0; }
    void toggle() { visible_ = !visible_; }
    // ImGui uses the mouse (the camera must not move) or is taking text (keys are not ours).
    bool wantsMouse() const;
    bool wantsText() const;

private:
    void drawPanel(const PanelModel& model, Params& params, PanelRequests& requests);
    void drawErrors(const PanelModel& model);
    void drawParam(const std::string& name, Params& params, PanelRequests& requests);
    void render(const ImDrawData& all);
    void renderPanelFromCache(const ImDrawData& all);

    bool visible_;
    // Text fields' contents while edited (Enter sets the value), by parameter name.
    std::map<std::string, std::string> textBuffers_;
    std::ostringstream widgetRects_;  // this frame's parameter widgets (SANDBOX_PANEL_WIDGETS)
    int visibleFrames_ = 0;
    // The panel's window as last drawn, copied onto the screen each frame (panel.cpp render).
    ImDrawList* panelList_ = nullptr;  // this frame's, while the panel is shown
    struct Rect {
        float x0, y0, x1, y1;  // ImGui's display pixels, y down
    } panelRect_{};
    std::unique_ptr<Framebuffer> cache_;
    std::string cachedSignature_;  // what cache_ holds (signature() in panel.cpp)
    int coveredColumns_ = 0;
};

}  // namespace sandbox
