#pragma once
// The reference images a handout ships instead of the reference solutions: rendered by the
// instructor's build with the solutions (./sandbox handout), compared with by the public
// checks and shown by the window's reference and difference views.
#include <optional>
#include <string>

#include "app/app.h"

namespace sandbox {

// <root>/tests/graded/reference-images
std::string referenceImageFolder();
// One view's image: "<lab>/<view>_<W>x<H>_f<frames>[_<hash of the --set values>].png".
std::string referenceImageName(const std::string& lab, const std::string& view, const RenderSettings& settings);

// A shipped image of a view with the default parameters and camera, and how it was rendered.
struct ShippedReference {
    std::string path;
    RenderSettings settings;  // its size and frames; no --set values
};
// The largest such image of `view`, if the folder has one.
std::optional<ShippedReference> shippedReference(const std::string& lab, const std::string& view);

}  // namespace sandbox
