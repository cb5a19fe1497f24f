#pragma once
// Text as the reports write it: escaped for XML and HTML, cut without breaking a UTF-8
// character (the messages hold the lecture's Chinese terms), made safe for a terminal.
#include <cstddef>
#include <string>

namespace grading {

// What replaces a control character or a byte that is not UTF-8: U+FFFD, visible and inert.
inline constexpr const char* kReplacementCharacter = "\uFFFD";

// Every character of s, kept, except what could drive a terminal or break an XML file: the C0
// controls other than newline and tab (ESC, CR, backspace...), DEL, the C1 controls (U+0080 to
// U+009F, among them U+009B, a one-character CSI), bytes that are not UTF-8, and U+FFFE, U+FFFF
// (not XML characters) each become kReplacementCharacter. Printed text, and every report, goes
// through it: an escape sequence in a message can then not rewrite a line of the table to PASS.
std::string terminalText(const std::string& s);
// terminalText, then &, <, >, " escaped: text and attribute values of XML 1.0 and HTML.
std::string xmlEscape(const std::string& s);
// At most `bytes` bytes of s, never cutting a UTF-8 character.
std::string truncateUtf8(const std::string& s, std::size_t bytes);

}  // namespace grading
