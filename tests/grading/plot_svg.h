#pragma once
// A function test's plot (function_plot.h) drawn as inline SVG for report.html: the oracle's
// values as rings, yours as dots (right) and crosses (wrong), against the plot's x, with axes
// and a legend in the lecture's terms. No script, no external file; every label escaped.
#include <string>

#include "function_plot.h"

namespace grading {

// The picture's frame, in SVG units (the report shows it at this size).
inline constexpr double kPlotSvgWidth = 640, kPlotSvgHeight = 340;
// The data area: x from kPlotAreaLeft to + kPlotAreaWidth, y from kPlotAreaTop (the top of the
// range) down to + kPlotAreaHeight (its bottom).
inline constexpr double kPlotAreaLeft = 76, kPlotAreaTop = 56, kPlotAreaWidth = 540, kPlotAreaHeight = 230;
// Above the data area, the band where a NaN or infinite value of yours is drawn (at its x).
inline constexpr double kNonFiniteBandTop = 32, kNonFiniteBandHeight = 16;

// The axes' ranges. On a Log axis every value is log10 of itself, and a value <= 0 is beyond
// the axis at its low end. x: the points' extent. y: the extent of the expected values and of
// yours, where yours reaches no further than kYoursReach times the expected extent's span past
// either end: a far-off value of yours is drawn at the edge as beyond the axis instead of
// squeezing the expected curve flat. An extent is degenerate when its span is at most
// kDegenerateSpan of max(|lo|, |hi|, 1) (one value but for rounding): its span counts as
// max(|lo|, 1) for the reach, and it is widened to lo ± max(|lo|, 1) / 2 (hi likewise). Each
// range is then padded by kRangePadding of its span at both ends.
inline constexpr double kYoursReach = 2.0;
inline constexpr double kDegenerateSpan = 1e-3;
inline constexpr double kRangePadding = 0.05;

std::string plotSvg(const FunctionPlot& plot);
// One line for the plot's caption: what is plotted, how many inputs are wrong, how many points
// are shown.
std::string plotCaption(const FunctionPlot& plot);

}  // namespace grading
