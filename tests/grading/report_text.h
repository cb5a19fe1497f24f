#pragma once
// Text as the reports write it: escaped for XML and HTML, cut without breaking a UTF-8
// character (the messages hold the lecture's Chinese terms).
#include <cstddef>
#include <string>

namespace grading {

// &, <, >, " escaped; control characters other than newline and tab (not allowed in XML 1.0) a space.
std::string xmlEscape(const std::string& s);
// At most `bytes` bytes of s, never cutting a UTF-8 character.
std::string truncateUtf8(const std::string& s, std::size_t bytes);

}  // namespace grading
