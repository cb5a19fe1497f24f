#pragma once
// Which GL drew a check, beside the one that drew the reference images, and what a failed view
// says when the driver may be the cause. A handout's reference images were rendered by the
// instructor's driver (RENDERER.txt, scripts/handout.py); a student's Mesa, or another
// rasteriser, rounds and samples differently, and a view can differ where every function is
// right. In the instructor's tree the reference is rendered at grading time, by the same GL.
#include <string>

#include "results.h"

namespace grading {

// The file in the reference images' folder that names the GL that rendered them.
inline constexpr const char* kRendererFileName = "RENDERER.txt";

// "llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6" from GL_RENDERER and GL_VERSION ("4.5 (Core
// Profile) Mesa 22.3.6"); the whole GL_VERSION when it names no Mesa; "" when both are empty.
std::string rendererName(const std::string& glRenderer, const std::string& glVersion);

// The renderer a RENDERER.txt names (its "GL_RENDERER ..." and "GL_VERSION ..." lines, as
// `00_hello --info` prints them), as rendererName gives it; "" when it names none.
std::string rendererOfReferenceText(const std::string& text);

// The one line a check prints: the renderer that drew it (`drew`) and the reference's, which
// is `drew` itself when the reference was rendered now, and "" when it is not known.
std::string rendererLine(const std::string& drew, const std::string& reference, bool referenceRenderedNow);

// "2.4%", "under 0.1%": a share of pixels (0..1) as a check's message shows it.
std::string percentText(double share);

// When `drew` and `reference` are both known and differ, and every test of `lab` that has
// no image (its function tests) passed, each failed image test's message gets a line that
// the difference may come from the driver, with both renderers and its largest share of
// differing pixels against the tolerance. Otherwise `lab` is left as it is.
void noteDriverDifference(LabResult& lab, const std::string& drew, const std::string& reference);

}  // namespace grading
