#include "plot_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "report_text.h"

namespace grading {
namespace {

// Colours a colour-blind reader tells apart (Okabe and Ito's blue and vermillion).
constexpr const char* kExpectedColour = "#0072b2";
constexpr const char* kYoursColour = "#d55e00";
constexpr const char* kAxisColour = "#444";
constexpr const char* kGridColour = "#e4e4e4";
constexpr const char* kBandColour = "#f3e0d6";
constexpr double kRingRadius = 3.5, kDotRadius = 1.8, kCrossHalf = 3.5, kArrowHalf = 4, kArrowLength = 7;
constexpr double kFontSize = 12, kTickFontSize = 10, kTickLength = 4;
constexpr double kLegendBaseline = 20, kLegendGap = 16;
constexpr double kXLabelBaseline = kPlotAreaTop + kPlotAreaHeight + 40, kTickLabelGap = 14;
constexpr double kYLabelX = 16;
constexpr int kTargetTicks = 5, kMaxLogTicks = 8;
constexpr int kTickDigits = 4;
constexpr int kLinearLogLabelLimit = 3;  // 10^k written out as a number for |k| up to this

struct Range {
    double lo = 0, hi = 0;
    double span() const { return hi - lo; }
};

// A value on the axis's own scale; NaN where it has no place there (<= 0 on a log axis).
double onScale(double v, AxisScale scale) {
    if (scale == AxisScale::Linear) return v;
    return v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
}

// The least and most of `values` (finite ones); false when there is none.
bool extentOf(const std::vector<double>& values, Range& r) {
    bool any = false;
    for (const double v : values) {
        if (!std::isfinite(v)) continue;
        r = any ? Range{std::min(r.lo, v), std::max(r.hi, v)} : Range{v, v};
        any = true;
    }
    return any;
}

// Whether an extent is one value but for rounding (yours · l of a unit l, say).
bool degenerate(const Range& r) {
    return r.span() <= kDegenerateSpan * std::max({std::abs(r.lo), std::abs(r.hi), 1.0});
}

Range widenedAndPadded(Range r) {
    if (degenerate(r)) {
        const double half = std::max(std::abs(r.lo), 1.0) / 2;
        r = {r.lo - half, r.hi + half};
    }
    const double pad = kRangePadding * r.span();
    return {r.lo - pad, r.hi + pad};
}

struct Frame {
    Range x, y;
    double px(double sx) const { return kPlotAreaLeft + (sx - x.lo) / x.span() * kPlotAreaWidth; }
    double py(double sy) const { return kPlotAreaTop + (y.hi - sy) / y.span() * kPlotAreaHeight; }
};

Frame frameOf(const FunctionPlot& plot) {
    std::vector<double> xs, expected, yours;
    for (const PlotPoint& p : plot.points) {
        xs.push_back(onScale(p.x, plot.xScale));
        expected.push_back(onScale(p.expected, plot.yScale));
        yours.push_back(onScale(p.yours, plot.yScale));
    }
    Frame f;
    if (!extentOf(xs, f.x)) f.x = {0, 0};
    Range e;
    const bool haveExpected = extentOf(expected, e);
    Range y = e;
    Range all;
    if (extentOf(yours, all)) {
        if (!haveExpected) y = all;
        else {
            const double reach = kYoursReach * (degenerate(e) ? std::max(std::abs(e.lo), 1.0) : e.span());
            y = {std::min(e.lo, std::max(all.lo, e.lo - reach)), std::max(e.hi, std::min(all.hi, e.hi + reach))};
        }
    } else if (!haveExpected) {
        y = {0, 0};
    }
    f.x = widenedAndPadded(f.x);
    f.y = widenedAndPadded(y);
    return f;
}

std::string num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

std::string tickText(double v) {
    if (std::abs(v) < 1e-12) v = 0;  // not "-0" or "1e-17" for a tick at zero
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", kTickDigits, v);
    return text;
}

// The value at a log axis's tick k: 10^k.
std::string powerText(int k) {
    if (std::abs(k) <= kLinearLogLabelLimit) return tickText(std::pow(10.0, k));
    return "1e" + std::to_string(k);
}

struct Tick {
    double at;  // on the axis's scale
    std::string text;
};

// About kTargetTicks ticks at 1, 2 or 5 times a power of ten; on a log axis at powers of ten
// (every second or fifth one when there are many), or as on a linear axis within one decade.
std::vector<Tick> ticksOf(const Range& r, AxisScale scale) {
    std::vector<Tick> ticks;
    if (scale == AxisScale::Log && r.span() >= 1) {
        int step = 1;
        while ((std::floor(r.hi) - std::ceil(r.lo)) / step + 1 > kMaxLogTicks) step = step == 1 ? 2 : step * 5 / 2;
        const int first = int(std::ceil(r.lo / step)) * step;
        for (int k = first; k <= r.hi; k += step) ticks.push_back({double(k), powerText(k)});
        return ticks;
    }
    const double rough = r.span() / kTargetTicks;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    double step = power;
    for (const double m : {2.0, 5.0, 10.0})
        if (step < rough) step = m * power;
    for (double t = std::ceil(r.lo / step) * step; t <= r.hi; t += step)
        ticks.push_back({t, tickText(scale == AxisScale::Log ? std::pow(10.0, t) : t)});
    return ticks;
}

void axes(std::ostringstream& out, const Frame& f, const FunctionPlot& plot) {
    const double bottom = kPlotAreaTop + kPlotAreaHeight, right = kPlotAreaLeft + kPlotAreaWidth;
    out << "<g font-size=\"" << kTickFontSize << "\" fill=\"" << kAxisColour << "\">\n";
    for (const Tick& t : ticksOf(f.x, plot.xScale)) {
        const std::string x = num(f.px(t.at));
        out << "<line x1=\"" << x << "\" y1=\"" << num(kPlotAreaTop) << "\" x2=\"" << x << "\" y2=\"" << num(bottom)
            << "\" stroke=\"" << kGridColour << "\"/><line x1=\"" << x << "\" y1=\"" << num(bottom) << "\" x2=\"" << x
            << "\" y2=\"" << num(bottom + kTickLength) << "\" stroke=\"" << kAxisColour << "\"/><text x=\"" << x
            << "\" y=\"" << num(bottom + kTickLabelGap) << "\" text-anchor=\"middle\">" << xmlEscape(t.text) << "</text>\n";
    }
    for (const Tick& t : ticksOf(f.y, plot.yScale)) {
        const std::string y = num(f.py(t.at));
        out << "<line x1=\"" << num(kPlotAreaLeft) << "\" y1=\"" << y << "\" x2=\"" << num(right) << "\" y2=\"" << y
            << "\" stroke=\"" << kGridColour << "\"/><line x1=\"" << num(kPlotAreaLeft - kTickLength) << "\" y1=\"" << y
            << "\" x2=\"" << num(kPlotAreaLeft) << "\" y2=\"" << y << "\" stroke=\"" << kAxisColour << "\"/><text x=\""
            << num(kPlotAreaLeft - kTickLength - 2) << "\" y=\"" << y << "\" dy=\"0.35em\" text-anchor=\"end\">"
            << xmlEscape(t.text) << "</text>\n";
    }
    out << "</g>\n<rect x=\"" << num(kPlotAreaLeft) << "\" y=\"" << num(kPlotAreaTop) << "\" width=\""
        << num(kPlotAreaWidth) << "\" height=\"" << num(kPlotAreaHeight) << "\" fill=\"none\" stroke=\"" << kAxisColour
        << "\"/>\n";
    const auto scaleNote = [](AxisScale s) { return s == AxisScale::Log ? std::string(" (log scale)") : std::string(); };
    out << "<text x=\"" << num(kPlotAreaLeft + kPlotAreaWidth / 2) << "\" y=\"" << num(kXLabelBaseline)
        << "\" text-anchor=\"middle\">" << xmlEscape(plot.xLabel + scaleNote(plot.xScale)) << "</text>\n";
    const std::string middle = num(kPlotAreaTop + kPlotAreaHeight / 2);
    out << "<text x=\"" << num(kYLabelX) << "\" y=\"" << middle << "\" text-anchor=\"middle\" transform=\"rotate(-90 "
        << num(kYLabelX) << " " << middle << ")\">" << xmlEscape(plot.yLabel + scaleNote(plot.yScale)) << "</text>\n";
}

std::string ring(double x, double y, const char* cls) {
    return "<circle class=\"" + std::string(cls) + "\" cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"" +
           num(kRingRadius) + "\"/>\n";
}
std::string dot(double x, double y) {
    return "<circle class=\"yours\" cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"" + num(kDotRadius) + "\"/>\n";
}
// Paths start at the marker's centre (crosses) or tip (arrows): "M x y" says where it is.
std::string cross(double x, double y, const char* cls) {
    const std::string d = num(kCrossHalf), twice = num(2 * kCrossHalf);
    return "<path class=\"" + std::string(cls) + "\" d=\"M" + num(x) + " " + num(y) + "m-" + d + " -" + d + "l" +
           twice + " " + twice + "m-" + twice + " 0l" + twice + " -" + twice + "\"/>\n";
}
// A triangle with its tip at (x, y), pointing up (beyond the top) or down.
std::string arrow(double x, double y, bool up, const char* cls) {
    const std::string back = num(up ? kArrowLength : -kArrowLength);
    return "<path class=\"" + std::string(cls) + "\" d=\"M" + num(x) + " " + num(y) + "l-" + num(kArrowHalf) + " " +
           back + "h" + num(2 * kArrowHalf) + "z\"/>\n";
}

// Where a value goes on the y axis: inside, beyond the top or the bottom, or (not finite) in the band.
enum class Place { Inside, Above, Below, NotFinite };
Place placeOf(double value, AxisScale scale, const Range& y) {
    if (!std::isfinite(value)) return Place::NotFinite;
    const double s = onScale(value, scale);
    if (std::isnan(s) || s < y.lo) return Place::Below;
    return s > y.hi ? Place::Above : Place::Inside;
}

void legend(std::ostringstream& out) {
    struct Entry {
        std::string marker, text;
    };
    std::vector<Entry> entries = {
        {"<circle cx=\"0\" cy=\"-4\" r=\"" + num(kRingRadius) + "\" fill=\"none\" stroke=\"" + kExpectedColour + "\"/>",
         "expected (the formula)"},
        {"<circle cx=\"0\" cy=\"-4\" r=\"" + num(kDotRadius + 0.7) + "\" fill=\"" + kYoursColour + "\"/>", "yours, right"},
        {"<path d=\"M-3.5 -7.5l7 7m-7 0l7 -7\" stroke=\"" + std::string(kYoursColour) + "\" stroke-width=\"1.6\"/>",
         "yours, wrong"},
        {"<path d=\"M0 -9l-4 7h8z\" fill=\"" + std::string(kYoursColour) + "\"/>", "yours beyond the axis"},
    };
    constexpr double kMarkerWidth = 12, kCharWidth = 6.6;  // about, at kFontSize
    double x = kPlotAreaLeft;
    out << "<g font-size=\"" << kFontSize << "\">\n";
    for (const Entry& e : entries) {
        out << "<g transform=\"translate(" << num(x + kRingRadius) << " " << num(kLegendBaseline) << ")\">" << e.marker
            << "<text x=\"" << num(kMarkerWidth) << "\" y=\"0\">" << xmlEscape(e.text) << "</text></g>\n";
        x += kMarkerWidth + kCharWidth * double(e.text.size()) + kLegendGap;
    }
    out << "</g>\n";
}

}  // namespace

std::string plotSvg(const FunctionPlot& plot) {
    const Frame f = frameOf(plot);
    bool anyNotFinite = false;
    for (const PlotPoint& p : plot.points) anyNotFinite = anyNotFinite || !std::isfinite(p.yours);
    std::ostringstream out;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" << num(kPlotSvgWidth) << "\" height=\""
        << num(kPlotSvgHeight) << "\" viewBox=\"0 0 " << num(kPlotSvgWidth) << " " << num(kPlotSvgHeight)
        << "\" font-family=\"sans-serif\" role=\"img\">\n<title>" << xmlEscape(plotCaption(plot)) << "</title>\n";
    legend(out);
    if (anyNotFinite)
        out << "<rect x=\"" << num(kPlotAreaLeft) << "\" y=\"" << num(kNonFiniteBandTop) << "\" width=\""
            << num(kPlotAreaWidth) << "\" height=\"" << num(kNonFiniteBandHeight) << "\" fill=\"" << kBandColour
            << "\"/><text x=\"" << num(kPlotAreaLeft - kTickLength - 2) << "\" y=\""
            << num(kNonFiniteBandTop + kNonFiniteBandHeight / 2) << "\" dy=\"0.35em\" text-anchor=\"end\" font-size=\""
            << kTickFontSize << "\" fill=\"" << kYoursColour << "\">NaN, ∞</text>\n";
    axes(out, f, plot);
    const double top = kPlotAreaTop, bottom = kPlotAreaTop + kPlotAreaHeight;
    const auto xOf = [&](const PlotPoint& p) {
        const double s = onScale(p.x, plot.xScale);
        return f.px(std::isnan(s) ? f.x.lo : std::clamp(s, f.x.lo, f.x.hi));
    };
    // Expected first, so that yours is drawn over it.
    out << "<g fill=\"none\" stroke=\"" << kExpectedColour << "\">\n";
    for (const PlotPoint& p : plot.points) {
        const Place place = placeOf(p.expected, plot.yScale, f.y);
        if (place == Place::Inside) out << ring(xOf(p), f.py(onScale(p.expected, plot.yScale)), "expected");
        else out << arrow(xOf(p), place == Place::Above ? top : bottom, place == Place::Above, "expected beyond");
    }
    out << "</g>\n<g fill=\"" << kYoursColour << "\" stroke=\"" << kYoursColour << "\" stroke-width=\"1.6\">\n";
    for (const PlotPoint& p : plot.points) {
        const double x = xOf(p);
        switch (placeOf(p.yours, plot.yScale, f.y)) {
            case Place::NotFinite:
                out << cross(x, kNonFiniteBandTop + kNonFiniteBandHeight / 2, "yours wrong notfinite");
                break;
            case Place::Above: out << arrow(x, top, true, "yours beyond"); break;
            case Place::Below: out << arrow(x, bottom, false, "yours beyond"); break;
            case Place::Inside: {
                const double y = f.py(onScale(p.yours, plot.yScale));
                out << (p.wrong ? cross(x, y, "yours wrong") : dot(x, y));
            }
        }
    }
    out << "</g>\n</svg>\n";
    return out.str();
}

std::string plotCaption(const FunctionPlot& plot) {
    std::string text = plot.function + ": " + plot.yLabel + " against " + plot.xLabel + ", yours and expected";
    if (!plot.note.empty()) text += " (" + plot.note + ")";
    text += "; " + std::to_string(plot.wrongCases) + " of " + std::to_string(plot.cases) + " inputs wrong";
    if (plot.points.size() < size_t(plot.candidates))
        text += "; " + std::to_string(plot.points.size()) + " of its " + std::to_string(plot.candidates) +
                " points shown";
    return text + ".";
}

}  // namespace grading
