#pragma once
// Reading a probe's input (probe_protocol.h): floats as the grader writes them (hex, nan,
// inf), counts after their label ("positions 12"), and labelled lists of vectors.
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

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

// `label` and a count, then that many vectors, each its L floats.
template <glm::length_t L, glm::qualifier Q>
bool readVectors(std::FILE* in, const char* label, std::vector<glm::vec<L, float, Q>>& vectors) {
    std::size_t count = 0;
    if (!readCount(in, label, count)) return false;
    vectors.resize(count);
    for (glm::vec<L, float, Q>& v : vectors)
        for (glm::length_t i = 0; i < L; ++i)
            if (!readFloat(in, v[i])) return false;
    return true;
}

}  // namespace probe
