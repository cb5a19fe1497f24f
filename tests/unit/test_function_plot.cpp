// A function test's plot in report.html: the points it keeps, their way through the child's
// report, and the SVG, whose markers must sit where the axis mapping puts them and which a
// student's NaN, infinite or huge values must not break.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "function_plot.h"
#include "plot_svg.h"
#include "results.h"

using namespace grading;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kPixel = 0.06;  // the SVG's coordinates have one decimal

FunctionPlot plotOf(const std::vector<PlotPoint>& points) {
    FunctionPlot plot{"lambertDiffuse", "n·l", "Ld / (kd I / r²)", "max(0, n·l) when right", AxisScale::Linear, AxisScale::Linear,
                      int(points.size()), 0, int(points.size()), points};
    for (const PlotPoint& p : points) plot.wrongCases += p.wrong;
    return plot;
}

struct Marker {
    double x, y;
};
// The markers of a class, by their centre (circles) or the point their path starts at.
std::vector<Marker> markers(const std::string& svg, const std::string& cls) {
    std::vector<Marker> found;
    const std::regex circle("<circle class=\"" + cls + "\" cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
    const std::regex path("<path class=\"" + cls + "\" d=\"M([-0-9.]+) ([-0-9.]+)");
    for (const std::regex& r : {circle, path})
        for (auto it = std::sregex_iterator(svg.begin(), svg.end(), r); it != std::sregex_iterator(); ++it)
            found.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
    return found;
}

// Where a value goes, by plot_svg.h's mapping of the range [lo, hi] onto the data area.
double pixelX(double x, double lo, double hi) { return kPlotAreaLeft + (x - lo) / (hi - lo) * kPlotAreaWidth; }
double pixelY(double y, double lo, double hi) { return kPlotAreaTop + (hi - y) / (hi - lo) * kPlotAreaHeight; }
// An extent padded as plot_svg.h says.
void pad(double& lo, double& hi) {
    const double p = kRangePadding * (hi - lo);
    lo -= p, hi += p;
}

void expectAt(const std::vector<Marker>& got, const std::vector<Marker>& want, const std::string& what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_NEAR(got[i].x, want[i].x, kPixel) << what << " " << i;
        EXPECT_NEAR(got[i].y, want[i].y, kPixel) << what << " " << i;
    }
}

// Every number in an attribute of the SVG: finite, and within the picture but for a margin.
void expectEveryCoordinateInside(const std::string& svg) {
    constexpr double kMargin = 20;
    const std::regex attribute("(cx|cy|x|y|x1|x2|y1|y2|d)=\"([^\"]*)\"");
    const std::regex number("[-+]?[0-9]*\\.?[0-9]+(e[-+]?[0-9]+)?|nan|inf", std::regex::icase);
    for (auto a = std::sregex_iterator(svg.begin(), svg.end(), attribute); a != std::sregex_iterator(); ++a) {
        const std::string value = (*a)[2];
        EXPECT_EQ(std::regex_search(value, std::regex("nan|inf", std::regex::icase)), false) << value;
        bool relative = false;  // a path's numbers after the first pair are steps, not places
        int index = 0;
        for (auto n = std::sregex_iterator(value.begin(), value.end(), number); n != std::sregex_iterator(); ++n, ++index) {
            const double v = std::stod((*n)[0]);
            EXPECT_TRUE(std::isfinite(v)) << value;
            relative = (*a)[1] == "d" && index >= 2;
            if (!relative) {
                EXPECT_TRUE(v >= -kMargin && v <= kPlotSvgWidth + kMargin) << (*a)[1] << "=" << value;
            }
        }
    }
}

}  // namespace

TEST(FunctionPlot, MarkersSitWhereTheAxesPutThem) {
    // x and expected over [0, 1], yours right at both ends and wrong (0.25) in the middle.
    const FunctionPlot plot = plotOf({{0, 0, 0, false}, {0.5f, 0.5f, 0.25f, true}, {1, 1, 1, false}});
    const std::string svg = plotSvg(plot);
    double lo = 0, hi = 1;  // x's extent and y's (yours lies within the expected one)
    pad(lo, hi);
    const auto at = [&](double x, double y) { return Marker{pixelX(x, lo, hi), pixelY(y, lo, hi)}; };
    expectAt(markers(svg, "expected"), {at(0, 0), at(0.5, 0.5), at(1, 1)}, "expected");
    expectAt(markers(svg, "yours"), {at(0, 0), at(1, 1)}, "yours, right");
    expectAt(markers(svg, "yours wrong"), {at(0.5, 0.25)}, "yours, wrong");
    EXPECT_NE(svg.find("n·l"), std::string::npos);
    EXPECT_NE(svg.find("Ld / (kd I / r²)"), std::string::npos);
    EXPECT_EQ(svg.find("NaN"), std::string::npos) << "no band for values that are not finite when there are none";
}

TEST(FunctionPlot, YoursFarOffReachesTwiceTheExpectedSpanAndIsDrawnAtTheEdge) {
    // Expected over [0, 1]; yours down to -1.5 (shown) and up to 1e30 (beyond the axis).
    const FunctionPlot plot = plotOf({{0, 0, -1.5f, true}, {1, 1, 1e30f, true}});
    const std::string svg = plotSvg(plot);
    double xLo = 0, xHi = 1, yLo = -1.5, yHi = 1 + kYoursReach * 1;
    pad(xLo, xHi);
    pad(yLo, yHi);
    expectAt(markers(svg, "expected"), {{pixelX(0, xLo, xHi), pixelY(0, yLo, yHi)}, {pixelX(1, xLo, xHi), pixelY(1, yLo, yHi)}},
             "expected");
    expectAt(markers(svg, "yours wrong"), {{pixelX(0, xLo, xHi), pixelY(-1.5, yLo, yHi)}}, "yours, wrong");
    expectAt(markers(svg, "yours beyond"), {{pixelX(1, xLo, xHi), kPlotAreaTop}}, "yours, beyond the top");
}

TEST(FunctionPlot, NaNInfinityAndHugeValuesGoToTheBandOrTheEdge) {
    const std::vector<float> hostile = {kNaN, kInf, -kInf, 3e38f, -3e38f, std::numeric_limits<float>::denorm_min()};
    std::vector<PlotPoint> points = {{0, 0, 0, false}, {1, 1, 1, false}};
    for (size_t i = 0; i < hostile.size(); ++i) points.push_back({float(i) / float(hostile.size()), 0.5f, hostile[i], true});
    const std::string svg = plotSvg(plotOf(points));
    expectEveryCoordinateInside(svg);
    const double band = kNonFiniteBandTop + kNonFiniteBandHeight / 2;
    const std::vector<Marker> notFinite = markers(svg, "yours wrong notfinite");
    ASSERT_EQ(notFinite.size(), 3u) << "NaN, +Inf and -Inf";
    for (const Marker& m : notFinite) EXPECT_NEAR(m.y, band, kPixel);
    const std::vector<Marker> beyond = markers(svg, "yours beyond");
    ASSERT_EQ(beyond.size(), 2u) << "3e38 and -3e38";
    EXPECT_NEAR(beyond[0].y, kPlotAreaTop, kPixel);
    EXPECT_NEAR(beyond[1].y, kPlotAreaTop + kPlotAreaHeight, kPixel);
    EXPECT_EQ(markers(svg, "yours wrong").size(), 1u) << "the denormal, inside";
    EXPECT_NE(svg.find("NaN, ∞"), std::string::npos) << "the band is named";
    // The expected curve keeps its place: y's range is [0 - 2, 1 + 2] (kYoursReach spans each way).
    double lo = -kYoursReach, hi = 1 + kYoursReach;
    pad(lo, hi);
    EXPECT_NEAR(markers(svg, "expected")[1].y, pixelY(1, lo, hi), kPixel);
}

TEST(FunctionPlot, AnExpectedValueThatIsConstantButForRoundingIsOneValue) {
    // yours · l of a unit l: 1 in the last bits only; the axis must not magnify the rounding.
    const std::vector<PlotPoint> right = {{0, 1 - 1e-7f, 1, false}, {1, 1 + 1e-7f, 1, false}};
    // All of it one value: widened to 1 ± 1/2.
    double lo = 0.5, hi = 1.5;
    pad(lo, hi);
    EXPECT_NEAR(markers(plotSvg(plotOf(right)), "expected")[1].y, pixelY(1, lo, hi), kPixel);
    // The span counts as 1, so yours reaches 2 below: -1 is shown, and the extent is [-1, 1].
    std::vector<PlotPoint> reversed = right;
    reversed.push_back({2, 1, -1, true});
    const std::string svg = plotSvg(plotOf(reversed));
    lo = -1, hi = 1;
    pad(lo, hi);
    EXPECT_NEAR(markers(svg, "yours wrong")[0].y, pixelY(-1, lo, hi), kPixel);
    reversed.back().yours = -1.5f;
    EXPECT_EQ(markers(plotSvg(plotOf(reversed)), "yours beyond").size(), 1u) << "-1.5 is beyond 1 - 2";
}

TEST(FunctionPlot, LogAxesMapDecadesAndPutValuesAtOrBelowZeroAtTheBottom) {
    FunctionPlot plot = plotOf({{1, 1, 1, false}, {10, 100, 10, true}, {100, 1e4f, 0, true}, {1000, 1e6f, -5, true}});
    plot.xScale = plot.yScale = AxisScale::Log;
    const std::string svg = plotSvg(plot);
    expectEveryCoordinateInside(svg);
    double xLo = 0, xHi = 3, yLo = 0, yHi = 6;  // log10 of the extents
    pad(xLo, xHi);
    pad(yLo, yHi);
    expectAt(markers(svg, "expected"),
             {{pixelX(0, xLo, xHi), pixelY(0, yLo, yHi)}, {pixelX(1, xLo, xHi), pixelY(2, yLo, yHi)},
              {pixelX(2, xLo, xHi), pixelY(4, yLo, yHi)}, {pixelX(3, xLo, xHi), pixelY(6, yLo, yHi)}},
             "expected");
    expectAt(markers(svg, "yours wrong"), {{pixelX(1, xLo, xHi), pixelY(1, yLo, yHi)}}, "yours 10 at 10");
    expectAt(markers(svg, "yours beyond"),
             {{pixelX(2, xLo, xHi), kPlotAreaTop + kPlotAreaHeight}, {pixelX(3, xLo, xHi), kPlotAreaTop + kPlotAreaHeight}},
             "0 and -5 on a log axis");
    EXPECT_NE(svg.find("(log scale)"), std::string::npos);
}

TEST(FunctionPlot, LabelsAreEscaped) {
    FunctionPlot plot = plotOf({{0, 0, 0, false}});
    plot.function = "f<script>alert(1)</script>";
    plot.xLabel = "a & b \"quoted\"";
    plot.yLabel = "<y>";
    const std::string svg = plotSvg(plot), caption = plotCaption(plot);
    EXPECT_EQ(svg.find("<script>"), std::string::npos);
    EXPECT_EQ(svg.find("<y>"), std::string::npos);
    EXPECT_NE(svg.find("a &amp; b &quot;quoted&quot;"), std::string::npos);
    EXPECT_NE(caption.find("<script>"), std::string::npos) << "the caption is text; the report escapes it";
}

TEST(FunctionPlot, AnEmptyOrOnePointPlotStillDraws) {
    for (const std::vector<PlotPoint>& points : {std::vector<PlotPoint>{}, std::vector<PlotPoint>{{2, 5, kNaN, true}}}) {
        const std::string svg = plotSvg(plotOf(points));
        expectEveryCoordinateInside(svg);
        EXPECT_NE(svg.find("</svg>"), std::string::npos);
    }
}

TEST(FunctionPlot, ChoosesEveryWrongPointWhileTheyFitAndSomeRightOnes) {
    std::vector<PlotPoint> all;
    for (int i = 0; i < 1000; ++i) all.push_back({float(i), 0, i % 100 == 0 ? 1.0f : 0.0f, i % 100 == 0});
    all.push_back({-1, 0, kNaN, true});
    const std::vector<PlotPoint> chosen = choosePoints(all);
    ASSERT_EQ(chosen.size(), kMaxPlotPoints);
    int wrong = 0, notFinite = 0;
    for (const PlotPoint& p : chosen) wrong += p.wrong, notFinite += !std::isfinite(p.yours);
    EXPECT_EQ(wrong, 11) << "the ten wrong points and the NaN";
    EXPECT_EQ(notFinite, 1);

    std::vector<PlotPoint> mostlyWrong;
    for (int i = 0; i < 1000; ++i) mostlyWrong.push_back({float(i), 0, 1, i % 10 != 0});
    int right = 0;
    for (const PlotPoint& p : choosePoints(mostlyWrong)) right += !p.wrong;
    EXPECT_EQ(right, int(kMaxPlotPoints) / 2) << "right points keep their share to show where yours agrees";
    EXPECT_EQ(choosePoints({{0, 0, 0, false}}).size(), 1u);
}

TEST(FunctionPlot, TravelsInTheChildReportWithNaNAndInfinity) {
    TestResult r;
    r.test = {"Lab01", "LambertMatchesFormula", 1, 15};
    r.plots.push_back(plotOf({{0, 0, kNaN, true}, {0.5f, 0.5f, -kInf, true}, {1, 1, 1.25f, false}}));
    r.plots[0].xScale = AxisScale::Log;
    r.plots[0].xLabel = "tab\there, newline\nhere";
    const ChildReport report = parseChildReport(startLine(r.test) + endLine(r));
    ASSERT_EQ(report.finished.size(), 1u);
    ASSERT_EQ(report.finished[0].plots.size(), 1u);
    const FunctionPlot& p = report.finished[0].plots[0];
    EXPECT_EQ(p.function, "lambertDiffuse");
    EXPECT_EQ(p.xLabel, r.plots[0].xLabel);
    EXPECT_EQ(p.xScale, AxisScale::Log);
    EXPECT_EQ(p.wrongCases, 2);
    ASSERT_EQ(p.points.size(), 3u);
    EXPECT_TRUE(std::isnan(p.points[0].yours));
    EXPECT_TRUE(std::isinf(p.points[1].yours) && p.points[1].yours < 0);
    EXPECT_FLOAT_EQ(p.points[2].yours, 1.25f);
    EXPECT_FALSE(p.points[2].wrong);
}

TEST(FunctionPlot, AMalformedOrOversizedPlotFieldGivesNoPlotNeverAnError) {
    for (const std::string& text : {std::string("not json"), std::string("[{\"points\": [[0, \"x\", 1, true]]}]"),
                                    std::string("{\"points\": []}"), std::string("[[1, 2]]"),
                                    std::string("[{\"points\": [[\"nan\", 0, 1, true]]}]")})
        EXPECT_TRUE(decodePlots(text).empty()) << text;
    FunctionPlot big = plotOf(std::vector<PlotPoint>(3 * kMaxPlotPoints, PlotPoint{1, 1, kInf, true}));
    big.xLabel = std::string(10 * kMaxPlotLabelBytes, 'x');
    const std::vector<FunctionPlot> back = decodePlots(encodePlots(std::vector<FunctionPlot>(2 * kMaxPlotsPerTest, big)));
    EXPECT_EQ(back.size(), kMaxPlotsPerTest);
    EXPECT_EQ(back[0].points.size(), kMaxPlotPoints);
    EXPECT_EQ(back[0].xLabel.size(), kMaxPlotLabelBytes);
    const std::vector<FunctionPlot> huge = decodePlots("[{\"points\": [[0, 0, 1e300, true]]}]");
    ASSERT_EQ(huge.size(), 1u);
    EXPECT_TRUE(std::isinf(huge[0].points[0].yours)) << "a double beyond float's range is infinite, not undefined";
    // A line without the plots' field (an older or a forged one) is still a test's end.
    const ChildReport old = parseChildReport("end\tLab01.X\tpassed\t\t\n");
    ASSERT_EQ(old.finished.size(), 1u);
    EXPECT_TRUE(old.finished[0].plots.empty());
}

TEST(FunctionPlot, TheReportShowsAFailingTestsPlotAndFoldsAPassingOnesAway) {
    LabResult lab{1, "01_diffuse", {}};
    TestResult failing, passing;
    failing.test = {"Lab01", "LambertMatchesFormula", 1, 15};
    failing.message = "wrong";
    failing.plots.push_back(plotOf({{0, 0, kNaN, true}}));
    passing.test = {"Lab01", "SquaredDistance", 1, 8};
    passing.passed = true;
    passing.plots.push_back(plotOf({{0, 0, 0, false}}));
    passing.plots[0].function = "squaredDistance";
    lab.tests = {failing, passing};
    const std::string html = htmlReport({lab});
    const size_t first = html.find("<svg"), second = html.find("<svg", first + 1), details = html.find("<details>");
    ASSERT_NE(second, std::string::npos) << "both plots are in the report";
    EXPECT_LT(first, details) << "the failing test's plot is open";
    EXPECT_LT(details, second) << "the passing test's plot is folded away";
    EXPECT_NE(html.find("1 of 1 inputs wrong"), std::string::npos);
}
