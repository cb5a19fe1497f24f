// The renderer a check names, and the note a failed view gets when the driver may be the cause:
// only when the renderers differ and every function test of the lab passes.
#include <gtest/gtest.h>

#include <cstdio>

#include "image/compare.h"
#include "renderer_note.h"

using namespace grading;

namespace {

const std::string kMesa22 = "llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6";
const std::string kMesa25 = "llvmpipe (LLVM 19.1.7, 256 bits), Mesa 25.0.7";
// A view of 50 x 25 pixels of which 30 differ: 2.4%.
constexpr int kViewPixels = 50 * 25, kBadPixels = 30;
const std::string kImageFailure = "metal: 30 pixels (2.4%) differ from the reference";

// "2.4%" computed here, apart from percentText.
std::string percentOf(double share) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f%%", 100.0 * share);
    return text;
}

TestResult test(const std::string& name, bool passed, double differing = -1) {
    TestResult t;
    t.test = {"Lab06", name, 6, 10};
    t.passed = passed;
    if (!passed) t.message = differing >= 0 ? kImageFailure : "reflectDirection is wrong";
    if (differing >= 0) t.images.push_back({name, "e.png", "y.png", "d.png", differing});
    return t;
}

// Lab 06 with a function test and a failing view; `functionPasses` says whether the first passes.
LabResult lab06(bool functionPasses) {
    LabResult lab{6, "06_environment_mapping", {}};
    lab.tests.push_back(test("ReflectDirection", functionPasses));
    lab.tests.push_back(test("MirrorCube", true, 0.0));
    lab.tests.push_back(test("Metal", false, double(kBadPixels) / kViewPixels));
    return lab;
}

}  // namespace

TEST(RendererName, TheRendererAndMesasVersion) {
    EXPECT_EQ(rendererName("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6"), kMesa22);
    EXPECT_EQ(rendererName("NVIDIA GeForce GTX 1080/PCIe/SSE2", "4.6.0 NVIDIA 535.54.03"),
              "NVIDIA GeForce GTX 1080/PCIe/SSE2, 4.6.0 NVIDIA 535.54.03");
    EXPECT_EQ(rendererName("", ""), "");
}

TEST(RendererName, ReadFromTheFileBesideTheReferenceImages) {
    // As scripts/handout.py writes it: a sentence, `00_hello --info`'s lines, a sentence.
    const std::string text =
        "The reference images here were rendered with the reference solutions by:\n"
        "GL_VERSION   4.5 (Core Profile) Mesa 22.3.6\nGL_RENDERER  llvmpipe (LLVM 15.0.6, 256 bits)\n"
        "GL_VENDOR    Mesa\nGLSL         4.50\nback-end     EGL (surfaceless)\n"
        "A student's renderer may differ in the last bits; the checks tolerate that.\n";
    EXPECT_EQ(rendererOfReferenceText(text), kMesa22);
    EXPECT_EQ(rendererOfReferenceText("rendered by the instructor's machine\n"), "");
}

TEST(RendererLine, NamesBothRenderersOrSaysTheyAreOne) {
    const std::string differ = rendererLine(kMesa25, kMesa22, false);
    EXPECT_NE(differ.find(kMesa25), std::string::npos) << differ;
    EXPECT_NE(differ.find(kMesa22), std::string::npos) << differ;
    EXPECT_EQ(differ.find('\n'), std::string::npos) << "one line";
    EXPECT_NE(rendererLine(kMesa22, kMesa22, false).find("as for the reference images"), std::string::npos);
    EXPECT_NE(rendererLine(kMesa22, kMesa22, true).find("rendered now"), std::string::npos);
    EXPECT_NE(rendererLine(kMesa22, "", false).find("not recorded"), std::string::npos);
}

TEST(PercentText, OneDecimalAndNeverZeroForAFewPixels) {
    EXPECT_EQ(percentText(double(kBadPixels) / kViewPixels), percentOf(double(kBadPixels) / kViewPixels));
    EXPECT_EQ(percentText(0.0), "0.0%");
    EXPECT_EQ(percentText(1.0 / kViewPixels / 10), "under 0.1%");
}

TEST(DriverNote, OnTheFailedViewWhenTheRenderersDifferAndTheFunctionsPass) {
    LabResult lab = lab06(true);
    noteDriverDifference(lab, kMesa25, kMesa22);
    const std::string& note = lab.tests[2].message;
    EXPECT_EQ(note.rfind(kImageFailure, 0), 0u) << "the comparison's message comes first: " << note;
    EXPECT_NE(note.find("may come from the driver"), std::string::npos) << note;
    EXPECT_NE(note.find(kMesa25), std::string::npos) << note;
    EXPECT_NE(note.find(kMesa22), std::string::npos) << note;
    EXPECT_NE(note.find(percentOf(double(kBadPixels) / kViewPixels) + " of pixels differ"), std::string::npos) << note;
    EXPECT_NE(note.find("the tolerance is " + percentOf(sandbox::kToleratedBadPixelShare)), std::string::npos) << note;
    EXPECT_EQ(lab.tests[0].message, "") << "a passing test gets no note";
    EXPECT_EQ(lab.tests[1].message, "") << "a passing view gets no note";
}

TEST(DriverNote, NoneWhenTheRenderersAreOneOrUnknown) {
    for (const auto& [drew, reference] : {std::pair<std::string, std::string>{kMesa22, kMesa22}, {kMesa25, ""}, {"", kMesa22}}) {
        LabResult lab = lab06(true);
        noteDriverDifference(lab, drew, reference);
        EXPECT_EQ(lab.tests[2].message, kImageFailure) << drew << " | " << reference;
    }
}

TEST(DriverNote, NoneWhenAFunctionTestFails) {
    LabResult lab = lab06(false);
    noteDriverDifference(lab, kMesa25, kMesa22);
    EXPECT_EQ(lab.tests[2].message, kImageFailure);
    EXPECT_EQ(lab.tests[0].message, "reflectDirection is wrong");
}

TEST(DriverNote, NoneWhenTheLabHasNoFunctionTest) {
    LabResult lab{6, "06_environment_mapping", {test("Metal", false, 0.5)}};
    noteDriverDifference(lab, kMesa25, kMesa22);
    EXPECT_EQ(lab.tests[0].message, kImageFailure);
}

TEST(DriverNote, TheChildReportsItsRenderer) {
    const std::string name = "odd\trenderer\\ with\nlines";
    const ChildReport report = parseChildReport(rendererReportLine(name) + startLine({"Lab06", "Metal"}));
    EXPECT_EQ(report.renderer, name);
    ASSERT_EQ(report.started.size(), 1u);
    EXPECT_EQ(parseChildReport(startLine({"Lab06", "Metal"})).renderer, "");
}
