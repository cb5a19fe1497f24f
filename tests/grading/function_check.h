#pragma once
// Grading a GLSL function against its C++ oracle, case by case, with a message that shows
// the student one failing case in the lecture's terms, and a plot of yours against expected
// over the cases for the report.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "function_plot.h"
#include "harness.h"

namespace grading {

// The lecture's formulas are exact; the GPU's float maths differs from GLM's in the last
// bits, and pow() amplifies that, so: relative 1e-4 with an absolute floor.
constexpr float kRelativeTolerance = 1e-4f;
constexpr float kAbsoluteTolerance = 1e-5f;

inline bool closeEnough(float expected, float got, float relative = kRelativeTolerance) {
    return std::abs(expected - got) <= std::max(kAbsoluteTolerance, relative * std::abs(expected));
}
inline bool closeEnough(const glm::vec4& e, const glm::vec4& g, float relative = kRelativeTolerance) {
    for (int i = 0; i < 4; ++i)
        if (!closeEnough(e[i], g[i], relative)) return false;
    return true;
}

// What a function test's plot in report.html shows (function_plot.h): yours and the oracle's
// against one quantity of the case, in the lecture's terms. A check that names none has no plot.
inline constexpr int kWholeResult = -1;  // the channel of a y that reads the whole result (a dot product)
struct PlotAxes {
    std::string x, y;  // short, they label the axes: "n·l", "Ld / (kd I / r²)"
    std::string note;  // what the caption adds: what a symbol is, what y is when right
    // x of a case in an output channel (most ignore the channel: n·l is the same for R, G, B).
    std::function<float(const GpuCase&, int channel)> xOf;
    // y of a result (the oracle's or yours) in an output channel. Where x or the oracle's y is
    // not finite the case has no point in these terms (kd = 0 in that channel, say).
    std::function<float(const GpuCase&, const glm::vec4& result, int channel)> yOf;
    // A point per case and channel; {kWholeResult}: one per case, wrong where the case is.
    std::vector<int> channels = {0};
    AxisScale xScale = AxisScale::Linear, yScale = AxisScale::Linear;
    std::function<bool(const GpuCase&)> shows;  // which cases are plotted; all when unset
    bool named() const { return xOf && yOf; }
};

inline const std::vector<int> kRgbChannels = {0, 1, 2};
// A y of PlotAxes: a result's channel over the case's own factor in that channel, e.g.
// Ld / (kd I / r²); not finite where the factor is 0 (no point there).
inline auto channelOver(std::function<glm::vec3(const GpuCase&)> factor) {
    return [factor](const GpuCase& c, const glm::vec4& result, int channel) { return result[channel] / factor(c)[channel]; };
}
// A y of PlotAxes: the result's channel as it is.
inline float resultChannel(const GpuCase&, const glm::vec4& result, int channel) { return result[channel]; }
// An x of PlotAxes that is the same in every channel.
inline auto sameInEveryChannel(std::function<float(const GpuCase&)> x) {
    return [x](const GpuCase& c, int) { return x(c); };
}

struct FunctionCheck {
    std::string function;                               // "lambertDiffuse"
    std::function<glm::vec4(const GpuCase&)> expected;  // the oracle
    std::function<std::string(const GpuCase&)> describe;  // the inputs, in the lecture's terms
    std::string hint;                                   // what a wrong answer usually means
    float relativeTolerance = kRelativeTolerance;
    PlotAxes plot;                                      // none unless named (withPlot)
};

inline FunctionCheck withPlot(FunctionCheck check, PlotAxes plot) {
    check.plot = std::move(plot);
    return check;
}

inline bool caseAgrees(const FunctionCheck& check, const GpuCase& c, const glm::vec4& got) {
    return finite(got) && closeEnough(check.expected(c), got, check.relativeTolerance);
}

// Whether every case agrees with the oracle: a question a test asks on the way (is a callee
// right?), which records nothing.
inline bool agreesWithOracle(const FunctionCheck& check, const std::vector<GpuCase>& cases,
                             const std::vector<glm::vec4>& got) {
    for (size_t i = 0; i < cases.size(); ++i)
        if (!caseAgrees(check, cases[i], got[i])) return false;
    return true;
}

// The check's plot of `cases`, `agrees` saying which of them the check passed.
inline FunctionPlot plotOf(const FunctionCheck& check, const std::vector<GpuCase>& cases,
                           const std::vector<glm::vec4>& got, const std::vector<bool>& agrees) {
    const PlotAxes& axes = check.plot;
    FunctionPlot plot{check.function, axes.x, axes.y, axes.note, axes.xScale, axes.yScale, int(cases.size()), 0, 0, {}};
    std::vector<PlotPoint> all;
    for (size_t i = 0; i < cases.size(); ++i) {
        plot.wrongCases += !agrees[i];
        if (axes.shows && !axes.shows(cases[i])) continue;
        const glm::vec4 want = check.expected(cases[i]);
        for (const int channel : axes.channels) {
            const float x = axes.xOf(cases[i], channel), expected = axes.yOf(cases[i], want, channel);
            if (!std::isfinite(x) || !std::isfinite(expected)) continue;
            const bool channelWrong = channel == kWholeResult || !std::isfinite(got[i][channel]) ||
                                      !closeEnough(want[channel], got[i][channel], check.relativeTolerance);
            all.push_back({x, expected, axes.yOf(cases[i], got[i], channel), !agrees[i] && channelWrong});
        }
    }
    plot.candidates = int(all.size());
    plot.points = choosePoints(all);
    return plot;
}

// Every case against the oracle: passes when all agree; otherwise says how many are wrong,
// and shows the first (a NaN or Inf first, since those are the worst). Records the check's
// plot, when it names one, for the report.
inline ::testing::AssertionResult matchesOracle(const FunctionCheck& check, const std::vector<GpuCase>& cases,
                                                const std::vector<glm::vec4>& got) {
    int wrong = 0, nonFinite = 0;
    int shown = -1;
    std::vector<bool> agrees(cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        agrees[i] = caseAgrees(check, cases[i], got[i]);
        if (!finite(got[i])) {
            ++wrong;
            if (nonFinite++ == 0) shown = int(i);
        } else if (!agrees[i]) {
            if (wrong++ == 0 && nonFinite == 0) shown = int(i);
        }
    }
    if (check.plot.named()) recordPlot(plotOf(check, cases, got, agrees));
    if (wrong == 0) return ::testing::AssertionSuccess();
    const GpuCase& c = cases[size_t(shown)];
    auto failure = ::testing::AssertionFailure();
    failure << check.function << " is wrong for " << wrong << " of " << cases.size() << " inputs";
    if (nonFinite) failure << " (" << nonFinite << " of them NaN or Inf)";
    failure << ". For example " << check.describe(c) << ": expected " << str(glm::vec3(check.expected(c)))
            << ", yours " << str(glm::vec3(got[size_t(shown)])) << ".";
    if (!check.hint.empty()) failure << "\n" << check.hint;
    return failure;
}

}  // namespace grading
