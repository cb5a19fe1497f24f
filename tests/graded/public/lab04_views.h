#pragma once
// Lab 04's GLSL views as its public and hidden graded tests both render them: their sizes, and
// the student's view with a compile error of the Gouraud vertex shader explained.
#include <string>

#include "04_shading_frequency/scene.h"
#include "app/app.h"
#include "core/error.h"
#include "harness.h"
#include "image/image.h"

namespace lab04 {

constexpr const char* kLab = "04_shading_frequency";

constexpr int kViewSize = 128;  // the one-sphere views
const sandbox::RenderSettings kSphereView{kViewSize, kViewSize};
const sandbox::RenderSettings kHighlightView{shading_frequency::kHighlightLayout.columns * kViewSize,
                                             kViewSize};  // square panels

// A student view; a shader that does not compile reads as the compiler's message, and where
// it is the Gouraud vertex shader, with what may not be there.
inline sandbox::Image studentView(const std::string& view, const sandbox::RenderSettings& settings) {
    try {
        return grading::renderView(kLab, view, grading::Shaders::Student, settings);
    } catch (const sandbox::ShaderError& e) {
        const std::string message = e.what();
        if (message.find("gouraud") == std::string::npos) throw;
        throw sandbox::ShaderError(
            message +
            "\ngouraud_shading.glsl is compiled into the VERTEX shader gouraud.vert: there is no "
            "dFdx/dFdy there, and no face normal. Gouraud shading lights each vertex with its "
            "own vertex normal n (对每个顶点进行着色).");
    }
}

}  // namespace lab04
