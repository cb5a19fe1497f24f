#include "renderer_note.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "image/compare.h"

namespace grading {
namespace {

constexpr const char* kMesa = "Mesa ";
// The labels of `00_hello --info`'s lines (common/app/app.cpp), which RENDERER.txt holds.
constexpr const char* kRendererLabel = "GL_RENDERER";
constexpr const char* kVersionLabel = "GL_VERSION";
// Shares below this are shown as "under" it: "0.0%" would read as no difference at all.
constexpr double kSmallestShownPercent = 0.1;
constexpr double kPercent = 100.0;

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r"), last = s.find_last_not_of(" \t\r");
    return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

// The text after `label` on the line that starts with it, "" when there is none.
std::string labelled(const std::string& text, const std::string& label) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(label, 0) == 0 && line.size() > label.size() && (line[label.size()] == ' ' || line[label.size()] == '\t'))
            return trimmed(line.substr(label.size()));
    return "";
}

bool isImageTest(const TestResult& t) { return !t.images.empty(); }

double largestShare(const TestResult& t) {
    double largest = 0;
    for (const ImageTriple& i : t.images) largest = std::max(largest, i.differing);
    return largest;
}

}  // namespace

std::string rendererName(const std::string& glRenderer, const std::string& glVersion) {
    const std::string renderer = trimmed(glRenderer), version = trimmed(glVersion);
    const auto mesa = version.find(kMesa);
    const std::string release = mesa == std::string::npos ? version : version.substr(mesa);
    if (renderer.empty() || release.empty()) return renderer + release;
    return renderer + ", " + release;
}

std::string rendererOfReferenceText(const std::string& text) {
    return rendererName(labelled(text, kRendererLabel), labelled(text, kVersionLabel));
}

std::string rendererLine(const std::string& drew, const std::string& reference, bool referenceRenderedNow) {
    const std::string line = "renderer: " + (drew.empty() ? std::string("unknown (no GL context was made)") : drew);
    if (referenceRenderedNow) return line + " (the reference is rendered now, by the same)";
    if (reference.empty()) return line + " (the reference images' renderer is not recorded)";
    if (reference == drew) return line + ", as for the reference images";
    return line + "; the reference images: " + reference;
}

std::string percentText(double share) {
    const double percent = kPercent * share;
    std::ostringstream s;
    if (percent > 0 && percent < kSmallestShownPercent) s << "under " << kSmallestShownPercent << "%";
    else s << std::fixed << std::setprecision(1) << percent << "%";
    return s.str();
}

void noteDriverDifference(LabResult& lab, const std::string& drew, const std::string& reference) {
    if (drew.empty() || reference.empty() || drew == reference) return;
    bool functionTested = false;
    for (const TestResult& t : lab.tests) {
        if (isImageTest(t)) continue;
        if (!t.passed) return;  // a function is wrong: that explains a view better than the driver
        functionTested = true;
    }
    if (!functionTested) return;
    for (TestResult& t : lab.tests) {
        if (t.passed || !isImageTest(t) || largestShare(t) <= 0) continue;
        t.message += "\nEvery function test of " + lab.labName + " passes, and this view was drawn by " + drew +
                     ", the reference images by " + reference + ": the difference may come from the driver. " +
                     percentText(largestShare(t)) + " of pixels differ; the tolerance is " +
                     percentText(sandbox::kToleratedBadPixelShare) + ".";
    }
}

}  // namespace grading
