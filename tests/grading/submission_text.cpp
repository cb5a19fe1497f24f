#include "submission_text.h"

#include "report_text.h"

namespace grading {

std::string withThousands(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string cutSubmissionText(const std::string& text, std::size_t maxBytes) {
    if (text.size() <= maxBytes) return text;
    // The note's length depends on the number it states: the longest a text can need.
    const std::string longestNote = "\n\u2026 (cut: " + withThousands(text.size()) + " more bytes)";
    const std::size_t room = maxBytes > longestNote.size() ? maxBytes - longestNote.size() : 0;
    const std::string kept = truncateUtf8(text, room);
    return kept + "\n\u2026 (cut: " + withThousands(text.size() - kept.size()) + " more bytes)";
}

}  // namespace grading
