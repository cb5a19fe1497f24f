// The grader's result model: the child->parent protocol survives any message, and the
// writers give every lab's score and every failing test's message.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "results.h"

using namespace grading;

namespace {

TestResult result(const std::string& suite, const std::string& name, int points, bool passed,
                  const std::string& message = "") {
    TestResult r;
    r.test = {suite, name, std::stoi(suite.substr(3)), points};
    r.passed = passed;
    r.message = message;
    return r;
}

std::vector<LabResult> sampleLabs() {
    LabResult lab{1, "01_diffuse", {}};
    lab.tests.push_back(result("Lab01", "CosineLaw", 10, true));
    TestResult clamp = result("Lab01", "NoLightFromBehind", 15, false,
                              "max(0, n·l) missing:\n\tgot -0.5 \"below\" <zero> & \\ more");
    clamp.images.push_back({"shaded", "images/a.expected.png", "images/a.yours.png", "images/a.diff.png", 0.25});
    lab.tests.push_back(clamp);
    return {lab};
}

}  // namespace

TEST(GradingProtocol, RoundTripsMessagesWithTabsNewlinesAndBackslashes) {
    const auto labs = sampleLabs();
    std::string text = startLine(labs[0].tests[0].test) + endLine(labs[0].tests[0]) +
                       startLine(labs[0].tests[1].test) + endLine(labs[0].tests[1]);
    const ChildReport report = parseChildReport(text);
    ASSERT_EQ(report.started.size(), 2u);
    EXPECT_EQ(report.started[1], "Lab01.NoLightFromBehind");
    ASSERT_EQ(report.finished.size(), 2u);
    EXPECT_TRUE(report.finished[0].passed);
    EXPECT_FALSE(report.finished[1].passed);
    EXPECT_EQ(report.finished[1].message, labs[0].tests[1].message);
    ASSERT_EQ(report.finished[1].images.size(), 1u);
    EXPECT_EQ(report.finished[1].images[0].diff, "images/a.diff.png");
    EXPECT_DOUBLE_EQ(report.finished[1].images[0].differing, 0.25);
}

TEST(GradingProtocol, AStartWithoutEndIsTheTestThatDied) {
    const auto labs = sampleLabs();
    const ChildReport report =
        parseChildReport(startLine(labs[0].tests[0].test) + endLine(labs[0].tests[0]) + startLine(labs[0].tests[1].test));
    ASSERT_EQ(report.started.size(), 2u);
    EXPECT_EQ(report.finished.size(), 1u);
}

TEST(GradingResults, ScoresAreSummedPerLab) {
    const auto labs = sampleLabs();
    EXPECT_EQ(labs[0].score(), 10);
    EXPECT_EQ(labs[0].maxScore(), 25);
}

TEST(GradingResults, GradescopeJsonHasScoresMessagesAndImages) {
    RunSummary run;
    run.seconds = 1.5;
    run.missing = {"shaders/02_specular/specular.glsl"};
    const std::string text = gradescopeJson(sampleLabs(), run);
    EXPECT_EQ(text.find('\t'), std::string::npos) << "raw tabs are not valid inside JSON strings";
    const auto json = nlohmann::json::parse(text);
    EXPECT_EQ(json["score"], 10);
    EXPECT_EQ(json["max_score"], 25);
    ASSERT_EQ(json["tests"].size(), 2u);
    EXPECT_EQ(json["tests"][1]["status"], "failed");
    EXPECT_EQ(json["tests"][1]["output"], sampleLabs()[0].tests[1].message);
    EXPECT_EQ(json["tests"][1]["visibility"], "after_published") << "a test not in public/ is hidden";
    EXPECT_EQ(json["stdout_visibility"], "hidden") << "the grader's table names hidden tests and their messages";
    EXPECT_EQ(json["tests"][1]["extra_data"]["images"][0]["difference"], "images/a.diff.png");
    EXPECT_NE(json["output"].get<std::string>().find("shaders/02_specular/specular.glsl"), std::string::npos)
        << "the top-level output lists the missing files";
}

TEST(GradingResults, MessagesThatAreNotUtf8StillMakeValidJson) {
    auto labs = sampleLabs();
    labs[0].tests[1].message = "bad byte \xff\xfe here";
    for (const std::string& text : {gradescopeJson(labs, {}), prairielearnJson(labs, {}), classroomJson(labs, {})})
        EXPECT_TRUE(nlohmann::json::accept(text)) << text;
}

TEST(GradingResults, PrairieLearnScoreIsAShareAndNothingSubmittedIsNotGradable) {
    const auto json = nlohmann::json::parse(prairielearnJson(sampleLabs(), {}));
    EXPECT_DOUBLE_EQ(json["score"].get<double>(), 10.0 / 25.0);
    EXPECT_EQ(json["gradable"], true);
    EXPECT_EQ(json["tests"][1]["points"], 0);
    EXPECT_EQ(json["tests"][1]["max_points"], 15);
    RunSummary empty;
    empty.nothingSubmitted = true;
    empty.missing = {"shaders/01_diffuse/diffuse.glsl"};
    const auto none = nlohmann::json::parse(prairielearnJson(sampleLabs(), empty));
    EXPECT_EQ(none["gradable"], false);
    EXPECT_FALSE(none.contains("score"));
    EXPECT_EQ(none["format_errors"][0], "shaders/01_diffuse/diffuse.glsl");
}

namespace {

// RFC 4648 base64 back to bytes: the oracle for what a data URL holds.
std::string fromBase64(const std::string& text) {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string bytes;
    unsigned bits = 0, count = 0;
    for (char c : text) {
        if (c == '=') break;
        bits = (bits << 6) | unsigned(alphabet.find(c));
        if ((count += 6) >= 8) bytes += char((bits >> (count -= 8)) & 0xffu);
    }
    return bytes;
}

// A plot of `points` points of lambertDiffuse against n·l, every other one wrong.
FunctionPlot diffusePlot(int points) {
    FunctionPlot plot;
    plot.function = "lambertDiffuse";
    plot.xLabel = "n·l";
    plot.yLabel = "Ld / (kd I / r²)";
    plot.cases = plot.candidates = points;
    for (int k = 0; k < points; ++k) {
        const float x = float(k) / float(points);
        plot.points.push_back({x, x, k % 2 ? x : -x, k % 2 == 0});
        plot.wrongCases += k % 2 == 0;
    }
    return plot;
}

}  // namespace

TEST(GradingResults, PrairieLearnShowsAFailingFunctionTestsPlotAsSvg) {
    std::vector<LabResult> labs = sampleLabs();
    labs[0].tests[0].plots.push_back(diffusePlot(10));  // a passing test: no plot shown
    labs[0].tests[1].plots.push_back(diffusePlot(10));
    const auto json = nlohmann::json::parse(prairielearnJson(labs, {}));
    EXPECT_TRUE(json["tests"][0]["images"].empty());
    ASSERT_EQ(json["tests"][1]["images"].size(), 1u) << "the PNGs are not there (no out folder): only the plot";
    const auto& image = json["tests"][1]["images"][0];
    EXPECT_NE(image["label"].get<std::string>().find("lambertDiffuse"), std::string::npos);
    const std::string url = image["url"], prefix = "data:image/svg+xml;base64,";
    ASSERT_EQ(url.substr(0, prefix.size()), prefix);
    const std::string svg = fromBase64(url.substr(prefix.size()));
    EXPECT_EQ(svg.substr(0, 40), "<svg xmlns=\"http://www.w3.org/2000/svg\" ");
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(GradingResults, PrairieLearnPlotsThatDoNotFitAreNamedInTheMessage) {
    constexpr int kTests = 200;  // of the largest plots: far more than 1 MB of them
    LabResult lab{1, "01_diffuse", {}};
    for (int k = 0; k < kTests; ++k) {
        lab.tests.push_back(result("Lab01", "Case" + std::to_string(k), 1, false, "wrong"));
        lab.tests.back().plots.push_back(diffusePlot(int(kMaxPlotPoints)));
    }
    const std::string text = prairielearnJson({lab}, {});
    EXPECT_LE(text.size(), kPrairieLearnMaxBytes);
    const auto json = nlohmann::json::parse(text);
    EXPECT_EQ(json["tests"][0]["images"].size(), 1u) << "the first plots fit";
    const auto& last = json["tests"][kTests - 1];
    EXPECT_TRUE(last["images"].empty());
    EXPECT_NE(last["message"].get<std::string>().find("lambertDiffuse: the plot of yours against expected is in report.html"),
              std::string::npos)
        << last["message"];
}

TEST(GradingResults, ClassroomResultSumsScores) {
    const auto json = nlohmann::json::parse(classroomJson(sampleLabs(), {}));
    EXPECT_EQ(json["version"], 1);
    EXPECT_EQ(json["status"], "fail");
    EXPECT_EQ(json["max_score"], 25);
    EXPECT_EQ(json["tests"][0]["status"], "pass");
    EXPECT_EQ(json["tests"][1]["score"], 0);
}

TEST(GradingResults, Base64OfEveryPaddingLength) {
    // RFC 4648's test vectors.
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64("foob"), "Zm9vYg==");
    EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
    EXPECT_EQ(base64(std::string("\xff\x00", 2)), "/wA=");
}

TEST(GradingResults, JunitAndHtmlEscapeAndShowTheImages) {
    const std::string xml = junitXml(sampleLabs());
    EXPECT_NE(xml.find("failures=\"1\""), std::string::npos);
    EXPECT_NE(xml.find("&lt;zero&gt; &amp;"), std::string::npos);
    EXPECT_EQ(xml.find("<zero>"), std::string::npos);
    const std::string html = htmlReport(sampleLabs());
    for (const char* s : {"images/a.expected.png", "images/a.yours.png", "images/a.diff.png", "Expected", "Yours",
                          "Difference", "10 / 25"})
        EXPECT_NE(html.find(s), std::string::npos) << s;
}

TEST(GradingResults, TableShowsEveryTestOrOnlyFailuresWhenBrief) {
    std::ostringstream full, brief;
    printTable(full, sampleLabs(), false);
    printTable(brief, sampleLabs(), true);
    EXPECT_NE(full.str().find("CosineLaw"), std::string::npos);
    EXPECT_EQ(brief.str().find("CosineLaw"), std::string::npos);
    EXPECT_NE(brief.str().find("NoLightFromBehind"), std::string::npos);
    EXPECT_NE(brief.str().find("10/25"), std::string::npos);
}

TEST(GradingResults, TableNeverCutsAUtf8Character) {
    LabResult lab{1, "01_diffuse", {}};
    // Each 朗 is three bytes: a byte-count cut would leave half a character.
    std::string longChinese;
    for (int i = 0; i < 40; ++i) longChinese += "朗";
    // One ASCII letter first, so that the width limit falls inside a character.
    lab.tests.push_back(result("Lab01", "CosineLaw", 10, false, "x" + longChinese));
    std::ostringstream out;
    printTable(out, {lab}, false);
    const std::string text = out.str();
    const size_t start = text.find("朗");
    ASSERT_NE(start, std::string::npos);
    const size_t end = text.find("...", start);
    ASSERT_NE(end, std::string::npos) << "a long message is shortened";
    EXPECT_EQ((end - start) % 3, 0u) << "only whole three-byte characters before the ellipsis";
}
