#pragma once
// The data of a function test's plot in report.html: the student's results and the oracle's
// against one quantity of the case (lambertDiffuse against n·l), a few hundred points at most,
// the wrong ones among them; and its one-line text form for the child -> parent report.
#include <cstddef>
#include <string>
#include <vector>

namespace grading {

enum class AxisScale { Linear, Log };  // Log: log10, for quantities that span decades (r, r²)

// One plotted value: a case (and an output channel) at x, the oracle's value and yours in the
// plot's terms. `yours` may be NaN or ±Inf (a student's result); x and expected are finite.
struct PlotPoint {
    float x = 0, expected = 0, yours = 0;
    bool wrong = false;  // the case failed the check (any channel, not only this one)
};

struct FunctionPlot {
    std::string function;        // "lambertDiffuse"
    std::string xLabel, yLabel;  // in the lecture's terms: "n·l", "Ld / (kd I / r²)"
    std::string note;            // for the caption: "max(0, n·l) when right"
    AxisScale xScale = AxisScale::Linear, yScale = AxisScale::Linear;
    int cases = 0, wrongCases = 0;  // of the whole check
    int candidates = 0;             // the points there were before choosePoints
    std::vector<PlotPoint> points;  // those shown
};

// A plot's size on the way to the report.
inline constexpr std::size_t kMaxPlotPoints = 200;
inline constexpr std::size_t kMaxPlotsPerTest = 8;
inline constexpr std::size_t kMaxPlotLabelBytes = 200;

// At most `most` of `all` in three groups: yours not finite (wrong), wrong, right. Each group
// gets an equal share, and what a group does not need goes to the others, so every wrong point
// is shown while there are no more than a share of them, and the right ones still show where
// yours agrees. Within a group the points are taken evenly spread.
std::vector<PlotPoint> choosePoints(const std::vector<PlotPoint>& all, std::size_t most = kMaxPlotPoints);

// A single line (JSON, no tab or newline) and back. decodePlots never throws: a malformed text
// gives no plots (the report is written whatever a child wrote), and it keeps at most
// kMaxPlotsPerTest plots of at most kMaxPlotPoints points, labels cut to kMaxPlotLabelBytes.
std::string encodePlots(const std::vector<FunctionPlot>& plots);
std::vector<FunctionPlot> decodePlots(const std::string& text);

}  // namespace grading
