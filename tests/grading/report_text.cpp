#include "report_text.h"

#include <algorithm>

namespace grading {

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

std::string truncateUtf8(const std::string& s, std::size_t bytes) {
    constexpr unsigned char kContinuationMask = 0xC0, kContinuation = 0x80;
    std::size_t n = std::min(bytes, s.size());
    while (n > 0 && n < s.size() && (static_cast<unsigned char>(s[n]) & kContinuationMask) == kContinuation) --n;
    return s.substr(0, n);
}

}  // namespace grading
