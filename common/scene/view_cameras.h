#pragma once
// One orbit camera per view. The App has one camera (the one the window's mouse moves);
// this keeps a camera for each view and swaps it into the App when the view changes, so
// each view starts from its own default and keeps its own orbit when you come back to it.
// Headless, nothing moves: every view is drawn from its default camera.
#include <map>
#include <string>

#include "camera/camera.h"

namespace sandbox {
class App;
}

namespace sandbox::scene {

class ViewCameras {
public:
    // Forgets every camera and the current view (a lab's setup() calls it).
    void reset(std::map<std::string, OrbitCamera> defaults);

    // Makes app.camera() the camera of `view` (keeping the orbit of the view shown before)
    // and returns it. Throws std::logic_error for a view reset() was not given.
    const OrbitCamera& select(App& app, const std::string& view);

private:
    std::map<std::string, OrbitCamera> cameras_;
    std::string current_;
};

}  // namespace sandbox::scene
