#pragma once
// Reading a probe's input (probe_protocol.h): floats as the grader writes them (hex, nan,
// inf), and counts after their label ("positions 12").
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace probe {

inline bool readFloat(std::FILE* in, float& value) {
    char token[64];
    if (std::fscanf(in, "%63s", token) != 1) return false;
    char* end = nullptr;
    value = std::strtof(token, &end);
    return end != token && *end == '\0';
}

inline bool readCount(std::FILE* in, const char* label, std::size_t& count) {
    char word[32];
    unsigned long long n = 0;
    if (std::fscanf(in, "%31s %llu", word, &n) != 2 || std::string_view(word) != label) return false;
    count = std::size_t(n);
    return true;
}

}  // namespace probe
