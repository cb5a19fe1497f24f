// A submission's text is hostile: a compiler log of megabytes, terminal escapes in an
// exception's message. It is cut to one limit (submission_text.h), every results file keeps
// its cap (results.h), and nothing printed or written holds a control character.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "report_text.h"
#include "results.h"
#include "submission_text.h"

using namespace grading;

namespace {

constexpr std::size_t kFloodBytes = 1523114;  // the red team's log of one shader
constexpr int kFloodedTests = 13;             // the tests of a lab that build the shader
const std::string kEscapes = "\x1b[1A\x1b[2K\r  PASS   15/15  NoLightFromBehind\x1b]0;title\x07";

// A log that repeats one warning (with quotes and <>, which escaping makes longer) to `bytes`.
std::string flood(std::size_t bytes) {
    const std::string warning = "shaders/01_diffuse/diffuse.glsl:3: warning: \"x\" <redefined> & \x1b[32mPASS\x1b[0m\n";
    std::string log;
    while (log.size() < bytes) log += warning;
    return log.substr(0, bytes);
}

std::vector<LabResult> floodedLabs(std::size_t bytes) {
    LabResult lab{1, "01_diffuse", {}};
    for (int i = 0; i < kFloodedTests; ++i) {
        TestResult t;
        t.test = {"Lab01", "Test" + std::to_string(i), 1, 5};
        t.message = flood(bytes);
        lab.tests.push_back(t);
    }
    TestResult passed;
    passed.test = {"Lab01", "Passes", 1, 5};
    passed.passed = true;
    lab.tests.push_back(passed);
    return {lab};
}

bool hasRawControl(const std::string& text) {
    for (unsigned char c : text)
        if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) return true;
    return false;
}

}  // namespace

TEST(SubmissionText, ThousandsAreGrouped) {
    EXPECT_EQ(withThousands(0), "0");
    EXPECT_EQ(withThousands(999), "999");
    EXPECT_EQ(withThousands(1000), "1,000");
    EXPECT_EQ(withThousands(1523114), "1,523,114");
}

TEST(SubmissionText, AShortTextIsKeptAndALongOneCutOnACharacterWithANote) {
    EXPECT_EQ(cutSubmissionText("a log\n"), "a log\n");
    std::string chinese;
    while (chinese.size() < kFloodBytes) chinese += "朗";  // three bytes each
    const std::string cut = cutSubmissionText(chinese);
    EXPECT_LE(cut.size(), kSubmissionTextMaxBytes);
    const std::size_t note = cut.find("\n\u2026 (cut: ");
    ASSERT_NE(note, std::string::npos) << "says that it was cut";
    EXPECT_EQ(note % 3, 0u) << "only whole characters before the note";
    EXPECT_EQ(cut.substr(note), "\n\u2026 (cut: " + withThousands(chinese.size() - note) + " more bytes)");
    EXPECT_GT(note, kSubmissionTextMaxBytes / 2) << "keeps most of what it may";
}

TEST(SubmissionText, TerminalTextReplacesEveryControlCharacter) {
    const std::string fffd = "\uFFFD";
    // ESC, CR, BEL, DEL, U+009B (CSI) as UTF-8, a raw 0x9B byte, an overlong '/', U+FFFF.
    const std::string in = "a\x1b[2K\rb\x07\x7f" "c\xc2\x9b" "d\x9b" "e\xc0\xaf" "f\xef\xbf\xbf" "g\n\t朗é";
    const std::string expected = "a" + fffd + "[2K" + fffd + "b" + fffd + fffd + "c" + fffd + "d" + fffd + "e" +
                                 fffd + fffd + "f" + fffd + "g\n\t朗é";
    EXPECT_EQ(terminalText(in), expected);
    EXPECT_EQ(terminalText("plain 朗读 text\n"), "plain 朗读 text\n");
}

TEST(SubmissionText, NoEscapeReachesTheTable) {
    std::vector<LabResult> labs = floodedLabs(100);
    labs[0].tests[0].message = kEscapes;
    for (bool brief : {false, true}) {
        std::ostringstream out;
        printTable(out, labs, brief);
        EXPECT_EQ(out.str().find('\x1b'), std::string::npos);
        EXPECT_EQ(out.str().find('\r'), std::string::npos);
        EXPECT_EQ(out.str().find('\x07'), std::string::npos);
        EXPECT_NE(out.str().find("FAIL    0/5    Test0"), std::string::npos) << out.str();
    }
}

TEST(SubmissionText, EveryResultsFileKeepsItsCapUnderAFlood) {
    RunSummary run;
    run.notes = {"shaders/01_diffuse/\x1b[2Kx.glsl is a link: submit the file itself"};
    for (std::size_t bytes : {kSubmissionTextMaxBytes, kFloodBytes}) {
        const std::vector<LabResult> labs = floodedLabs(bytes);
        const struct {
            const char* file;
            std::string text;
            std::size_t cap;
        } files[] = {{"results.json", gradescopeJson(labs, run), kGradescopeMaxBytes},
                     {"prairielearn.json", prairielearnJson(labs, run), kPrairieLearnMaxBytes},
                     {"classroom.json", classroomJson(labs, run), kClassroomMaxBytes},
                     {"junit.xml", junitXml(labs), kJunitMaxBytes},
                     {"report.html", htmlReport(labs), kHtmlReportMaxBytes}};
        for (const auto& f : files) {
            EXPECT_LE(f.text.size(), f.cap) << f.file << " with messages of " << bytes << " bytes";
            EXPECT_FALSE(hasRawControl(f.text)) << f.file;
            if (bytes == kFloodBytes) {
                EXPECT_GT(f.text.size(), f.cap / 4) << f.file << ": the room is used, not wasted";
            }
        }
        for (const auto& f : {files[0], files[1], files[2]}) {
            const auto json = nlohmann::json::parse(f.text);  // throws unless whole
            const auto& tests = json["tests"];
            const std::string key = f.file == std::string("results.json") ? "output" : "message";
            ASSERT_EQ(tests.size(), std::size_t(kFloodedTests + 1)) << f.file;
            if (bytes == kFloodBytes) {
                EXPECT_NE(tests[kFloodedTests - 1][key].get<std::string>().find("(shortened: "), std::string::npos)
                    << f.file << ": the last flooded message says it was shortened";
            }
        }
        EXPECT_EQ(files[3].text.substr(files[3].text.size() - 14), "</testsuites>\n");
        EXPECT_EQ(files[4].text.substr(files[4].text.size() - 15), "</body></html>\n");
    }
}

TEST(SubmissionText, AMessageThatFitsIsKeptWhole) {
    const std::vector<LabResult> labs = floodedLabs(kSubmissionTextMaxBytes);
    const auto json = nlohmann::json::parse(prairielearnJson(labs, RunSummary{}));
    EXPECT_EQ(json["tests"][0]["message"], labs[0].tests[0].message);
}
