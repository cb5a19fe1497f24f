#include "scene/view_cameras.h"

#include <stdexcept>

#include "app/app.h"

namespace sandbox::scene {

void ViewCameras::reset(std::map<std::string, OrbitCamera> defaults) {
    cameras_ = std::move(defaults);
    current_.clear();
}

const OrbitCamera& ViewCameras::select(App& app, const std::string& view) {
    if (view != current_) {
        const auto next = cameras_.find(view);
        if (next == cameras_.end()) throw std::logic_error("ViewCameras: no camera for view '" + view + "'");
        if (!current_.empty()) cameras_[current_] = app.camera();
        current_ = view;
        app.camera() = next->second;
    }
    return app.camera();
}

}  // namespace sandbox::scene
