#include "function_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>

#include "report_text.h"

namespace grading {
namespace {

using nlohmann::json;

// JSON has no NaN or infinity: those travel as these strings.
constexpr const char* kNaNText = "nan";
constexpr const char* kInfinityText = "inf";
constexpr const char* kMinusInfinityText = "-inf";
constexpr const char* kLinearText = "linear";
constexpr const char* kLogText = "log";
constexpr std::size_t kGroups = 3;  // not finite, wrong, right
constexpr std::size_t kFloatTextBytes = 32;

// Every `n / take`-th of `group`, `take` of them.
void takeEvenly(const std::vector<const PlotPoint*>& group, std::size_t take, std::vector<PlotPoint>& out) {
    for (std::size_t i = 0; i < take; ++i) out.push_back(*group[i * group.size() / take]);
}

json numberJson(float v) {
    if (std::isnan(v)) return kNaNText;
    if (std::isinf(v)) return v > 0 ? kInfinityText : kMinusInfinityText;
    // The double nearest the float's shortest digits: "0.1", not "0.10000000149011612".
    char digits[kFloatTextBytes];
    std::snprintf(digits, sizeof digits, "%.*g", std::numeric_limits<float>::max_digits10, double(v));
    return std::strtod(digits, nullptr);
}

// A number or one of the strings above; false for anything else.
bool numberOf(const json& j, float& v) {
    if (j.is_number()) {
        const double d = j.get<double>();
        const double most = std::numeric_limits<float>::max();
        v = d > most ? std::numeric_limits<float>::infinity() : d < -most ? -std::numeric_limits<float>::infinity() : float(d);
        return true;
    }
    if (!j.is_string()) return false;
    const std::string s = j.get<std::string>();
    if (s == kNaNText) v = std::numeric_limits<float>::quiet_NaN();
    else if (s == kInfinityText) v = std::numeric_limits<float>::infinity();
    else if (s == kMinusInfinityText) v = -std::numeric_limits<float>::infinity();
    else return false;
    return true;
}

std::string labelOf(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? truncateUtf8(it->get<std::string>(), kMaxPlotLabelBytes) : "";
}

int countOf(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number_integer() ? std::max(0, it->get<int>()) : 0;
}

AxisScale scaleOf(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() && it->get<std::string>() == kLogText ? AxisScale::Log : AxisScale::Linear;
}

// A plot from its JSON, or false when a point is malformed or x or expected is not finite.
bool plotOf(const json& j, FunctionPlot& plot) {
    if (!j.is_object()) return false;
    plot.function = labelOf(j, "function");
    plot.xLabel = labelOf(j, "x");
    plot.yLabel = labelOf(j, "y");
    plot.note = labelOf(j, "note");
    plot.xScale = scaleOf(j, "xScale");
    plot.yScale = scaleOf(j, "yScale");
    plot.cases = countOf(j, "cases");
    plot.wrongCases = countOf(j, "wrongCases");
    plot.candidates = countOf(j, "candidates");
    const auto points = j.find("points");
    if (points == j.end() || !points->is_array()) return false;
    for (const json& p : *points) {
        if (plot.points.size() == kMaxPlotPoints) break;
        PlotPoint point;
        if (!p.is_array() || p.size() != 4 || !numberOf(p[0], point.x) || !numberOf(p[1], point.expected) ||
            !numberOf(p[2], point.yours) || !p[3].is_boolean())
            return false;
        if (!std::isfinite(point.x) || !std::isfinite(point.expected)) return false;
        point.wrong = p[3].get<bool>();
        plot.points.push_back(point);
    }
    return true;
}

}  // namespace

std::vector<PlotPoint> choosePoints(const std::vector<PlotPoint>& all, std::size_t most) {
    std::array<std::vector<const PlotPoint*>, kGroups> groups;
    for (const PlotPoint& p : all) groups[!p.wrong ? 2 : std::isfinite(p.yours) ? 1 : 0].push_back(&p);
    // The smallest groups first: each takes what it needs up to an equal share of what is left.
    std::array<std::size_t, kGroups> order = {0, 1, 2}, take{};
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return groups[a].size() < groups[b].size(); });
    std::size_t left = most;
    for (std::size_t k = 0; k < kGroups; ++k) {
        const std::size_t g = order[k];
        take[g] = std::min(groups[g].size(), left / (kGroups - k));
        left -= take[g];
    }
    // What the shares' rounding left over, to the first groups that still have points.
    for (std::size_t g = 0; g < kGroups && left > 0; ++g) {
        const std::size_t more = std::min(left, groups[g].size() - take[g]);
        take[g] += more;
        left -= more;
    }
    std::vector<PlotPoint> chosen;
    for (std::size_t g = 0; g < kGroups; ++g)
        if (take[g] > 0) takeEvenly(groups[g], take[g], chosen);
    return chosen;
}

std::string encodePlots(const std::vector<FunctionPlot>& plots) {
    json list = json::array();
    for (const FunctionPlot& plot : plots) {
        json points = json::array();
        for (const PlotPoint& p : plot.points)
            points.push_back({numberJson(p.x), numberJson(p.expected), numberJson(p.yours), p.wrong});
        list.push_back({{"function", plot.function},
                        {"x", plot.xLabel},
                        {"y", plot.yLabel},
                        {"note", plot.note},
                        {"xScale", plot.xScale == AxisScale::Log ? kLogText : kLinearText},
                        {"yScale", plot.yScale == AxisScale::Log ? kLogText : kLinearText},
                        {"cases", plot.cases},
                        {"wrongCases", plot.wrongCases},
                        {"candidates", plot.candidates},
                        {"points", points}});
    }
    return list.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::vector<FunctionPlot> decodePlots(const std::string& text) {
    if (text.empty()) return {};
    const json list = json::parse(text, nullptr, false);
    if (!list.is_array()) return {};
    std::vector<FunctionPlot> plots;
    for (const json& j : list) {
        if (plots.size() == kMaxPlotsPerTest) break;
        FunctionPlot plot;
        if (plotOf(j, plot)) plots.push_back(std::move(plot));
    }
    return plots;
}

}  // namespace grading
