#include "results.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "plot_svg.h"
#include "report_text.h"
#include "submission_text.h"

namespace grading {
namespace {

constexpr char kField = '\t';
constexpr const char* kImageSeparator = ";";
constexpr const char* kImagePartSeparator = "|";
// "end", the test, passed or failed, the message, the images[, the plots]: a line without
// plots is still a test's end (the tamper tests forge such lines, and must still be refused).
constexpr size_t kEndFieldsWithoutPlots = 5, kEndFields = 6;
constexpr size_t kTableMessageWidth = 72;
constexpr int kJsonIndent = 2;
// PrairieLearn's limit less room for what follows the last image (the closing brackets).
constexpr size_t kPrairieLearnSlackBytes = 4096;

using nlohmann::json;

// A student's compiler message may hold bytes that are not UTF-8: they become U+FFFD, not an
// exception (a results file must always be written).
std::string dump(const json& j) { return j.dump(kJsonIndent, ' ', false, json::error_handler_t::replace) + "\n"; }

std::string escapeLine(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '\\') out += "\\\\";
        else if (c == '\t') out += "\\t";
        else if (c == '\n') out += "\\n";
        else out += c;
    }
    return out;
}

std::string unescapeLine(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\' || i + 1 == s.size()) {
            out += s[i];
            continue;
        }
        const char n = s[++i];
        out += n == 't' ? '\t' : n == 'n' ? '\n' : n;
    }
    return out;
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t at; (at = s.find(sep, start)) != std::string::npos; start = at + sep.size())
        parts.push_back(s.substr(start, at - start));
    parts.push_back(s.substr(start));
    return parts;
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

// What a results file's size is made of: the file written from `labs`, and the bytes one
// message takes in it (escaped as that format escapes it).
using Render = std::function<std::string(const std::vector<LabResult>&)>;
using MessageCost = std::function<std::size_t(const std::string&)>;

std::size_t jsonCost(const std::string& message) { return json(message).dump(-1, ' ', false, json::error_handler_t::replace).size(); }
std::size_t xmlCost(const std::string& message) { return xmlEscape(message).size(); }

std::string shortenedNote(std::size_t leftOut, std::size_t cap) {
    return "\n\u2026 (shortened: " + withThousands(leftOut) + " more bytes; this file is capped at " + withThousands(cap) +
           " bytes, and earlier messages filled it)";
}

// `labs` with their messages shortened, in order, so that `render` of them takes at most `cap`
// bytes: each message keeps what fits in the room the earlier ones left, and says so. The cap
// holds unless the file is larger than it with every message reduced to its note (the grader's
// own text: the tests' names, never a submission's).
std::vector<LabResult> fitMessages(std::vector<LabResult> labs, std::size_t cap, const Render& render,
                                   const MessageCost& cost) {
    if (render(labs).size() <= cap) return labs;
    std::vector<std::string*> messages;
    for (LabResult& lab : labs)
        for (TestResult& t : lab.tests)
            if (!t.message.empty()) messages.push_back(&t.message);
    std::vector<std::string> full;
    for (std::string* m : messages) {
        full.push_back(*m);
        *m = shortenedNote(m->size(), cap);
    }
    const std::size_t base = render(labs).size();
    // A message's cost is estimated from its bytes' average escaping: try less room until it fits.
    for (std::size_t room = cap > base ? cap - base : 0; room > 0; room /= 2) {
        std::size_t left = room;
        for (std::size_t i = 0; i < messages.size(); ++i) {
            const std::size_t note = cost(*messages[i]), whole = cost(full[i]);
            if (whole <= left + note) {
                *messages[i] = full[i];
                left -= whole - std::min(whole, note);
                continue;
            }
            const std::size_t keep = std::size_t(double(left) * double(full[i].size()) / double(whole));
            const std::string kept = truncateUtf8(full[i], keep);
            *messages[i] = kept + shortenedNote(full[i].size() - kept.size(), cap);
            left -= std::min(left, cost(*messages[i]) - std::min(cost(*messages[i]), note));
        }
        if (render(labs).size() <= cap) return labs;
        for (std::size_t i = 0; i < messages.size(); ++i) *messages[i] = shortenedNote(full[i].size(), cap);
    }
    return labs;
}

std::string testTitle(const LabResult& lab, const TestResult& t) { return lab.labName + ": " + t.test.name; }

int totalScore(const std::vector<LabResult>& labs) {
    int s = 0;
    for (const LabResult& lab : labs) s += lab.score();
    return s;
}

int totalMaxScore(const std::vector<LabResult>& labs) {
    int s = 0;
    for (const LabResult& lab : labs) s += lab.maxScore();
    return s;
}

}  // namespace

int LabResult::score() const {
    int s = 0;
    for (const auto& t : tests) s += t.score();
    return s;
}

int LabResult::maxScore() const {
    int s = 0;
    for (const auto& t : tests) s += t.test.points;
    return s;
}

// A test's end in the child's report: passed, or failed, with how the wall clock ended it.
constexpr const char* kPassed = "passed";
constexpr const char* kFailed = "failed";
constexpr const char* kTimedOut = "timed-out";
constexpr const char* kAfterTimeOut = "after-time-out";

const char* statusOf(WallClock end) {
    return end == WallClock::TimedOut ? kTimedOut : end == WallClock::AfterTimeOut ? kAfterTimeOut : kFailed;
}

std::string startLine(const GradedTestInfo& test) { return "start" + std::string(1, kField) + test.fullName() + "\n"; }

std::string rendererReportLine(const std::string& renderer) {
    return "renderer" + std::string(1, kField) + escapeLine(renderer) + "\n";
}

std::string endLine(const TestResult& r) {
    std::string images;
    for (const auto& i : r.images) {
        if (!images.empty()) images += kImageSeparator;
        std::ostringstream differing;
        differing << i.differing;
        images += i.label + kImagePartSeparator + i.expected + kImagePartSeparator + i.yours + kImagePartSeparator +
                  i.diff + kImagePartSeparator + differing.str();
    }
    std::string line = "end";
    for (const std::string& f :
         {r.test.fullName(), std::string(r.passed ? kPassed : statusOf(r.wallClock)), r.message, images, encodePlots(r.plots)})
        line += kField + escapeLine(f);
    return line + "\n";
}

ChildReport parseChildReport(const std::string& text) {
    ChildReport report;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        const std::vector<std::string> f = split(line, std::string(1, kField));
        if (f.size() == 2 && f[0] == "start") report.started.push_back(unescapeLine(f[1]));
        if (f.size() == 2 && f[0] == "renderer") report.renderer = unescapeLine(f[1]);
        if ((f.size() != kEndFields && f.size() != kEndFieldsWithoutPlots) || f[0] != "end") continue;
        TestResult r;
        const std::string full = unescapeLine(f[1]);
        r.test.suite = full.substr(0, full.find('.'));
        r.test.name = full.substr(full.find('.') + 1);
        r.passed = f[2] == kPassed;
        r.wallClock = f[2] == kTimedOut ? WallClock::TimedOut : f[2] == kAfterTimeOut ? WallClock::AfterTimeOut : WallClock::None;
        r.message = unescapeLine(f[3]);
        const std::string images = unescapeLine(f[4]);
        if (!images.empty())
            for (const std::string& triple : split(images, kImageSeparator)) {
                const auto p = split(triple, kImagePartSeparator);
                if (p.size() == 5) r.images.push_back({p[0], p[1], p[2], p[3], std::atof(p[4].c_str())});
            }
        if (f.size() == kEndFields) r.plots = decodePlots(unescapeLine(f[5]));
        report.finished.push_back(r);
    }
    return report;
}

void printTable(std::ostream& out, const std::vector<LabResult>& labs, bool brief) {
    int total = 0, totalMax = 0;
    for (const LabResult& lab : labs) {
        out << "\n" << terminalText(lab.labName) << "  " << lab.score() << "/" << lab.maxScore() << "\n";
        for (const TestResult& t : lab.tests) {
            if (brief && t.passed) continue;
            out << "  " << (t.passed ? "PASS" : "FAIL") << "  " << std::setw(3) << t.score() << "/" << std::left
                << std::setw(3) << t.test.points << std::right << "  " << terminalText(t.test.name) << "\n";
            // The instructor's table shows one line per failure; a student's check shows it all.
            // A message's escapes and carriage returns must not rewrite the lines above it.
            std::istringstream lines(terminalText(t.message));
            for (std::string line; std::getline(lines, line);) {
                if (!brief && line.size() > kTableMessageWidth) line = truncateUtf8(line, kTableMessageWidth - 3) + "...";
                out << "          " << line << "\n";
                if (!brief) break;
            }
        }
        total += lab.score();
        totalMax += lab.maxScore();
    }
    out << "\ntotal  " << total << "/" << totalMax << "\n";
}

std::string runOutput(const std::vector<LabResult>& labs, const RunSummary& run) {
    std::string text = "GL Shading Sandbox: " + std::to_string(totalScore(labs)) + "/" +
                       std::to_string(totalMaxScore(labs)) + " points";
    if (run.nothingSubmitted) text += "\nNone of the files to submit was found.";
    if (!run.missing.empty()) {
        text += "\nMissing from the submission (its tests score 0):";
        for (const std::string& f : run.missing) text += "\n  " + f;
        text += "\nUpload these files, or a folder that holds them as the repository does.";
    }
    for (const std::string& note : run.notes) text += "\n" + note;
    return text;
}

namespace {

json imagesJson(const TestResult& t) {
    json images = json::array();
    for (const ImageTriple& i : t.images)
        images.push_back({{"label", i.label}, {"expected", i.expected}, {"yours", i.yours}, {"difference", i.diff},
                          {"differing", i.differing}});
    return images;
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return in ? std::string(std::istreambuf_iterator<char>(in), {}) : std::string();
}

}  // namespace

static std::string gradescopeJsonUncapped(const std::vector<LabResult>& labs, const RunSummary& run) {
    json tests = json::array();
    for (const LabResult& lab : labs)
        for (const TestResult& t : lab.tests)
            tests.push_back({{"name", testTitle(lab, t)},
                             {"number", std::to_string(lab.lab) + "." + t.test.name},
                             {"score", t.score()},
                             {"max_score", t.test.points},
                             {"status", t.passed ? "passed" : "failed"},
                             {"output", t.passed ? "passed" : t.message},
                             {"tags", {lab.labName}},
                             {"visibility", t.test.visibility == Visibility::Public ? "visible" : "after_published"},
                             {"extra_data", {{"images", imagesJson(t)}}}});
    const json results = {{"score", totalScore(labs)},
                          {"max_score", totalMaxScore(labs)},
                          {"execution_time", std::round(run.seconds * 100) / 100},
                          {"output", runOutput(labs, run)},
                          {"visibility", "visible"},
                          {"stdout_visibility", "hidden"},  // the table names hidden tests and their messages
                          {"extra_data",
                           {{"containment", run.containment},
                            {"containment_text", run.containmentText},
                            {"missing", run.missing}}},
                          {"tests", tests}};
    return dump(results);
}

// PrairieLearn's file without images: its messages are fitted to it first, the images after.
static json prairielearnMessages(const std::vector<LabResult>& labs, const RunSummary& run) {
    const int totalMax = totalMaxScore(labs);
    json results = {{"gradable", true},
                    {"score", totalMax > 0 ? double(totalScore(labs)) / totalMax : 0.0},
                    {"message", runOutput(labs, run)},
                    {"tests", json::array()}};
    for (const LabResult& lab : labs)
        for (const TestResult& t : lab.tests)
            results["tests"].push_back({{"name", testTitle(lab, t)},
                                        {"description", lab.labName},
                                        {"points", t.score()},
                                        {"max_points", t.test.points},
                                        {"message", t.passed ? "passed" : t.message},
                                        {"images", json::array()}});
    return results;
}

std::string prairielearnJson(const std::vector<LabResult>& uncapped, const RunSummary& run) {
    if (run.nothingSubmitted)
        return dump({{"gradable", false}, {"format_errors", run.missing}, {"message", runOutput(uncapped, run)}});
    const std::vector<LabResult> labs =
        fitMessages(uncapped, kPrairieLearnMaxBytes - kPrairieLearnSlackBytes,
                    [&](const std::vector<LabResult>& l) { return dump(prairielearnMessages(l, run)); }, jsonCost);
    json results = prairielearnMessages(labs, run);
    // The failing tests' images and plots, in order, while they fit: a test whose images or
    // plot do not is told where to find them.
    size_t bytes = dump(results).size();
    size_t index = 0;
    std::vector<size_t> withImages;  // the tests given images, in order
    for (const LabResult& lab : labs)
        for (const TestResult& t : lab.tests) {
            const size_t at = index++;
            json& test = results["tests"][at];
            if (t.passed) continue;
            const auto addIfItFits = [&](const json& images, const std::string& elsewhere) {
                size_t size = 0;
                for (const json& image : images) size += image.dump().size() + 1;
                if (bytes + size + kPrairieLearnSlackBytes > kPrairieLearnMaxBytes) {
                    const std::string note = "\n(" + elsewhere + ")";
                    test["message"] = test["message"].get<std::string>() + note;
                    bytes += jsonCost(note);
                    return;
                }
                for (const json& image : images) test["images"].push_back(image);
                bytes += size;
                if (withImages.empty() || withImages.back() != at) withImages.push_back(at);
            };
            for (const ImageTriple& i : t.images) {
                json images = json::array();
                for (const auto& [caption, path] : {std::pair<const char*, const std::string&>{"Expected", i.expected},
                                                    {"Yours", i.yours},
                                                    {"Difference", i.diff}}) {
                    const std::string png = readBytes(run.outDir + "/" + path);
                    if (!png.empty())
                        images.push_back({{"label", i.label + ": " + caption}, {"url", "data:image/png;base64," + base64(png)}});
                }
                addIfItFits(images, i.label + ": the images are in report.html; they would not fit PrairieLearn's 1 MB");
            }
            for (const FunctionPlot& plot : t.plots)
                addIfItFits(json::array({{{"label", plotCaption(plot)},
                                          {"url", "data:image/svg+xml;base64," + base64(plotSvg(plot))}}}),
                            plot.function + ": the plot of yours against expected is in report.html; it would not fit "
                                            "PrairieLearn's 1 MB");
        }
    // The estimate leaves out the file's indentation: where it fell short, the last tests'
    // images go, one test at a time, until the file fits.
    std::string text = dump(results);
    while (text.size() > kPrairieLearnMaxBytes && !withImages.empty()) {
        json& test = results["tests"][withImages.back()];
        withImages.pop_back();
        test["images"] = json::array();
        test["message"] = test["message"].get<std::string>() + "\n(the images are in report.html; they would not fit "
                                                               "PrairieLearn's 1 MB)";
        text = dump(results);
    }
    return text.size() <= kPrairieLearnMaxBytes ? text : dump(prairielearnMessages(labs, run));
}

static std::string classroomJsonUncapped(const std::vector<LabResult>& labs, const RunSummary& run) {
    json tests = json::array();
    bool allPassed = true;
    for (const LabResult& lab : labs)
        for (const TestResult& t : lab.tests) {
            allPassed = allPassed && t.passed;
            tests.push_back({{"name", testTitle(lab, t)},
                             {"status", t.passed ? "pass" : "fail"},
                             {"score", t.score()},
                             {"message", t.passed ? "" : t.message},
                             {"test_code", t.test.fullName()},
                             {"filename", ""},
                             {"line_no", 0},
                             {"duration", 0}});
        }
    const json result = {{"version", 1},
                         {"status", run.nothingSubmitted ? "error" : allPassed ? "pass" : "fail"},
                         {"max_score", totalMaxScore(labs)},
                         {"score", totalScore(labs)},
                         {"message", runOutput(labs, run)},
                         {"tests", tests}};
    return dump(result);
}

std::string base64(const std::string& bytes) {
    static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        unsigned v = 0;
        for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3F] : '=';
    }
    return out;
}

static std::string junitXmlUncapped(const std::vector<LabResult>& labs) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n";
    for (const LabResult& lab : labs) {
        int failures = 0;
        for (const auto& t : lab.tests) failures += t.passed ? 0 : 1;
        out << "  <testsuite name=\"" << xmlEscape(lab.labName) << "\" tests=\"" << lab.tests.size()
            << "\" failures=\"" << failures << "\">\n";
        for (const TestResult& t : lab.tests) {
            out << "    <testcase classname=\"" << xmlEscape(t.test.suite) << "\" name=\"" << xmlEscape(t.test.name)
                << "\">\n      <properties><property name=\"points\" value=\"" << t.score() << "/" << t.test.points
                << "\"/></properties>\n";
            if (!t.passed)
                out << "      <failure message=\"" << xmlEscape(firstLine(t.message)) << "\">" << xmlEscape(t.message)
                    << "</failure>\n";
            out << "    </testcase>\n";
        }
        out << "  </testsuite>\n";
    }
    out << "</testsuites>\n";
    return out.str();
}

static std::string htmlReportUncapped(const std::vector<LabResult>& labs) {
    std::ostringstream out;
    out << R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>GL Shading Sandbox: grading report</title>
<style>
body { font-family: sans-serif; margin: 2em; color: #222; }
h2 { border-bottom: 1px solid #ccc; }
.test { margin: 1em 0; padding: 0.5em 1em; border-left: 6px solid #3a3; background: #f6fff6; }
.test.failed { border-color: #c33; background: #fff6f6; }
pre { white-space: pre-wrap; margin: 0.3em 0; }
figure { display: inline-block; margin: 0.5em 1em 0.5em 0; text-align: center; }
figure img { width: 256px; image-rendering: pixelated; border: 1px solid #999; }
figure.plot { display: block; text-align: left; }
figure.plot figcaption { max-width: 640px; font-size: 0.9em; }
details { margin: 0.3em 0; }
</style></head><body>
<h1>Grading report</h1>
)";
    for (const LabResult& lab : labs) {
        out << "<h2>" << xmlEscape(lab.labName) << ": " << lab.score() << " / " << lab.maxScore() << "</h2>\n";
        for (const TestResult& t : lab.tests) {
            out << "<div class=\"test" << (t.passed ? "" : " failed") << "\"><b>" << xmlEscape(t.test.name) << "</b> "
                << t.score() << " / " << t.test.points << (t.passed ? " passed" : " failed") << "\n";
            if (!t.message.empty()) out << "<pre>" << xmlEscape(t.message) << "</pre>\n";
            for (const ImageTriple& i : t.images) {
                out << "<div>" << xmlEscape(i.label) << "<br>\n";
                for (const auto& [caption, path] : {std::pair<const char*, const std::string&>{"Expected", i.expected},
                                                    {"Yours", i.yours},
                                                    {"Difference", i.diff}})
                    out << "<figure><img src=\"" << xmlEscape(path) << "\" alt=\"" << caption << "\"><figcaption>"
                        << caption << "</figcaption></figure>\n";
                out << "</div>\n";
            }
            for (const FunctionPlot& plot : t.plots) {
                const std::string figure = "<figure class=\"plot\">\n" + plotSvg(plot) + "<figcaption>" +
                                           xmlEscape(plotCaption(plot)) + "</figcaption></figure>\n";
                if (t.passed)
                    out << "<details><summary>" << xmlEscape(plot.function) << ": the plot of yours against expected</summary>\n"
                        << figure << "</details>\n";
                else out << figure;
            }
            out << "</div>\n";
        }
    }
    out << "</body></html>\n";
    return out.str();
}

std::string gradescopeJson(const std::vector<LabResult>& labs, const RunSummary& run) {
    const Render render = [&](const std::vector<LabResult>& l) { return gradescopeJsonUncapped(l, run); };
    return render(fitMessages(labs, kGradescopeMaxBytes, render, jsonCost));
}

std::string classroomJson(const std::vector<LabResult>& labs, const RunSummary& run) {
    const Render render = [&](const std::vector<LabResult>& l) { return classroomJsonUncapped(l, run); };
    return render(fitMessages(labs, kClassroomMaxBytes, render, jsonCost));
}

std::string junitXml(const std::vector<LabResult>& labs) {
    // A failure's first line is written twice: as its message attribute and in its text.
    const auto cost = [](const std::string& m) { return xmlCost(firstLine(m)) + xmlCost(m); };
    return junitXmlUncapped(fitMessages(labs, kJunitMaxBytes, junitXmlUncapped, cost));
}

std::string htmlReport(const std::vector<LabResult>& labs) {
    return htmlReportUncapped(fitMessages(labs, kHtmlReportMaxBytes, htmlReportUncapped, xmlCost));
}

}  // namespace grading
