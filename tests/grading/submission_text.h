#pragma once
// Text that comes from a submission: GLSL compiler logs, C++ compiler messages, the exception
// messages of student C++ probes, the names of its files. A submission controls it, so it may
// be megabytes long (a macro that expands to thousands of errors) and hold terminal escapes.
// Every such text is cut here, to one limit, before it reaches a message of the grader (and so
// any results file); the GL worker cuts what it sends, so that no log can outgrow its protocol.
// Control characters are replaced where text is printed (report_text.h, terminalText).
#include <cstddef>
#include <string>

namespace grading {

// The most bytes of one submission text that a message keeps, the cut note included: a page
// of compiler errors, more than a student reads, far less than a results file's cap (results.h).
inline constexpr std::size_t kSubmissionTextMaxBytes = 16 * 1024;

// `text` if it fits in `maxBytes`, else its start, cut on a UTF-8 character boundary, and a
// note of what was left out: "… (cut: 1,523,114 more bytes)"; the whole at most maxBytes.
std::string cutSubmissionText(const std::string& text, std::size_t maxBytes = kSubmissionTextMaxBytes);

// 1523114 -> "1,523,114".
std::string withThousands(std::size_t n);

}  // namespace grading
