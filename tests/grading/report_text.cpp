#include "report_text.h"

#include <algorithm>

namespace grading {
namespace {

constexpr unsigned char kContinuationMask = 0xC0, kContinuation = 0x80;
constexpr char32_t kDelete = 0x7F, kLastC1 = 0x9F, kFirstNonCharacter = 0xFFFE, kLastNonCharacter = 0xFFFF;
constexpr char32_t kNotUtf8 = 0xFFFFFFFF;

bool continuation(unsigned char c) { return (c & kContinuationMask) == kContinuation; }

// The code point that starts at s[i] and its length in bytes; kNotUtf8 (length 1) for a byte
// that does not start a well-formed sequence (overlong forms and surrogates included).
char32_t decode(const std::string& s, std::size_t i, std::size_t& length) {
    const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = at(0);
    length = 1;
    if (c < 0x80) return c;
    std::size_t n;
    char32_t cp;
    unsigned char low = 0x80, high = 0xBF;  // the second byte's range
    if (c >= 0xC2 && c <= 0xDF) n = 2, cp = c & 0x1F;
    else if (c >= 0xE0 && c <= 0xEF) n = 3, cp = c & 0x0F, low = c == 0xE0 ? 0xA0 : 0x80, high = c == 0xED ? 0x9F : 0xBF;
    else if (c >= 0xF0 && c <= 0xF4) n = 4, cp = c & 0x07, low = c == 0xF0 ? 0x90 : 0x80, high = c == 0xF4 ? 0x8F : 0xBF;
    else return kNotUtf8;
    if (i + n > s.size() || at(1) < low || at(1) > high) return kNotUtf8;
    for (std::size_t k = 1; k < n; ++k) {
        if (!continuation(at(k))) return kNotUtf8;
        cp = cp << 6 | (at(k) & 0x3F);
    }
    length = n;
    return cp;
}

bool unsafe(char32_t cp) {
    if (cp == '\n' || cp == '\t') return false;
    return cp < 0x20 || (cp >= kDelete && cp <= kLastC1) || cp == kFirstNonCharacter || cp == kLastNonCharacter ||
           cp == kNotUtf8;
}

}  // namespace

std::string terminalText(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0, length; i < s.size(); i += length) {
        const char32_t cp = decode(s, i, length);
        if (unsafe(cp)) out += kReplacementCharacter;
        else out.append(s, i, length);
    }
    return out;
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : terminalText(s)) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string truncateUtf8(const std::string& s, std::size_t bytes) {
    std::size_t n = std::min(bytes, s.size());
    while (n > 0 && n < s.size() && continuation(static_cast<unsigned char>(s[n]))) --n;
    return s.substr(0, n);
}

}  // namespace grading
