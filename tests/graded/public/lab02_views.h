#pragma once
// Lab 02's views and the sizes its graded tests render them at, shared by its public and
// hidden graded tests.
#include <string>

#include "app/app.h"

namespace lab02 {

constexpr const char* kLab = "02_specular";

constexpr int kViewSize = 128;  // the one-sphere view
inline sandbox::RenderSettings viewSettings(const std::string& view) {
    // Panels of 48 to 96 pixels: enough for a highlight of p = 500 to show.
    if (view == "ks_p_grid") return {192, 144};
    if (view == "phong_vs_blinn") return {192, 96};
    if (view == "cosine_power") return {320, 64};
    return {kViewSize, kViewSize};
}

}  // namespace lab02
