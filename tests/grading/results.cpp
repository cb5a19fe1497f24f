#include "results.h"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace grading {
namespace {

constexpr char kField = '\t';
constexpr const char* kImageSeparator = ";";
constexpr const char* kImagePartSeparator = "|";
constexpr size_t kTableMessageWidth = 72;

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

std::string jsonString(const std::string& s) {
    std::ostringstream out;
    out << '"';
    for (unsigned char c : s) {
        switch (c) {
            case '"': out << "\\\""; break;
            case '\\': out << "\\\\"; break;
            case '\n': out << "\\n"; break;
            case '\t': out << "\\t"; break;
            case '\r': out << "\\r"; break;
            default:
                if (c < 0x20) out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
                else out << c;
        }
    }
    out << '"';
    return out.str();
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else if (c < 0x20 && c != '\n' && c != '\t') out += ' ';  // not allowed in XML 1.0
        else out += char(c);
    }
    return out;
}

// At most `bytes` bytes, never cutting a UTF-8 character (the messages hold Chinese terms).
std::string truncateUtf8(const std::string& s, size_t bytes) {
    constexpr unsigned char kContinuationMask = 0xC0, kContinuation = 0x80;
    size_t n = std::min(bytes, s.size());
    while (n > 0 && n < s.size() && (static_cast<unsigned char>(s[n]) & kContinuationMask) == kContinuation) --n;
    return s.substr(0, n);
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string testTitle(const LabResult& lab, const TestResult& t) { return lab.labName + ": " + t.test.name; }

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

std::string startLine(const GradedTestInfo& test) { return "start" + std::string(1, kField) + test.fullName() + "\n"; }

std::string endLine(const TestResult& r) {
    std::string images;
    for (const auto& i : r.images) {
        if (!images.empty()) images += kImageSeparator;
        images += i.label + kImagePartSeparator + i.expected + kImagePartSeparator + i.yours + kImagePartSeparator + i.diff;
    }
    std::string line = "end";
    for (const std::string& f : {r.test.fullName(), std::string(r.passed ? "passed" : "failed"), r.message, images})
        line += kField + escapeLine(f);
    return line + "\n";
}

ChildReport parseChildReport(const std::string& text) {
    ChildReport report;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        const std::vector<std::string> f = split(line, std::string(1, kField));
        if (f.size() == 2 && f[0] == "start") report.started.push_back(unescapeLine(f[1]));
        if (f.size() != 5 || f[0] != "end") continue;
        TestResult r;
        const std::string full = unescapeLine(f[1]);
        r.test.suite = full.substr(0, full.find('.'));
        r.test.name = full.substr(full.find('.') + 1);
        r.passed = f[2] == "passed";
        r.message = unescapeLine(f[3]);
        const std::string images = unescapeLine(f[4]);
        if (!images.empty())
            for (const std::string& triple : split(images, kImageSeparator)) {
                const auto p = split(triple, kImagePartSeparator);
                if (p.size() == 4) r.images.push_back({p[0], p[1], p[2], p[3]});
            }
        report.finished.push_back(r);
    }
    return report;
}

void printTable(std::ostream& out, const std::vector<LabResult>& labs, bool brief) {
    int total = 0, totalMax = 0;
    for (const LabResult& lab : labs) {
        out << "\n" << lab.labName << "  " << lab.score() << "/" << lab.maxScore() << "\n";
        for (const TestResult& t : lab.tests) {
            if (brief && t.passed) continue;
            out << "  " << (t.passed ? "PASS" : "FAIL") << "  " << std::setw(3) << t.score() << "/" << std::left
                << std::setw(3) << t.test.points << std::right << "  " << t.test.name << "\n";
            // The instructor's table shows one line per failure; a student's check shows it all.
            std::istringstream lines(t.message);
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

std::string gradescopeJson(const std::vector<LabResult>& labs, double seconds, const std::string& containment,
                           const std::string& containmentText) {
    int total = 0, totalMax = 0;
    std::ostringstream tests;
    bool first = true;
    for (const LabResult& lab : labs) {
        total += lab.score();
        totalMax += lab.maxScore();
        for (const TestResult& t : lab.tests) {
            tests << (first ? "" : ",\n") << "    {\"name\": " << jsonString(testTitle(lab, t))
                  << ", \"number\": " << jsonString(std::to_string(lab.lab) + "." + t.test.name)
                  << ", \"score\": " << t.score() << ", \"max_score\": " << t.test.points
                  << ", \"status\": " << jsonString(t.passed ? "passed" : "failed")
                  << ", \"output\": " << jsonString(t.passed ? "passed" : t.message)
                  << ", \"tags\": [" << jsonString(lab.labName) << "], \"visibility\": "
                  << jsonString(t.test.visibility == Visibility::Public ? "visible" : "after_published") << "}";
            first = false;
        }
    }
    std::ostringstream out;
    out << "{\n  \"score\": " << total << ",\n  \"max_score\": " << totalMax << ",\n  \"execution_time\": "
        << std::fixed << std::setprecision(2) << seconds << ",\n  \"output\": "
        << jsonString("GL Shading Sandbox: " + std::to_string(total) + "/" + std::to_string(totalMax) + " points")
        << ",\n  \"visibility\": \"visible\",\n  \"stdout_visibility\": \"visible\",\n  \"extra_data\": {\"containment\": "
        << jsonString(containment) << ", \"containment_text\": " << jsonString(containmentText) << "},\n  \"tests\": [\n"
        << tests.str() << "\n  ]\n}\n";
    return out.str();
}

std::string junitXml(const std::vector<LabResult>& labs) {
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

std::string htmlReport(const std::vector<LabResult>& labs) {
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
            out << "</div>\n";
        }
    }
    out << "</body></html>\n";
    return out.str();
}

}  // namespace grading
