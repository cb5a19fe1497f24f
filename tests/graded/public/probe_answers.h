#pragma once
// Reading what a probe wrote (probes/probe_protocol.h), for the graded tests of the labs whose
// student C++ runs in one: vectors as the probes write them; and writing vectors as the probes
// read them (probes/probe_io.h).
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace graded {

// `label` and a count, then that many vectors of L floats each (hex, nan, inf: exact). False
// when the text is not that.
template <glm::length_t L, glm::qualifier Q>
bool readVectors(std::istream& in, const char* label, std::vector<glm::vec<L, float, Q>>& out) {
    std::string word, token;
    std::size_t count = 0;
    if (!(in >> word >> count) || word != label) return false;
    out.resize(count);
    for (glm::vec<L, float, Q>& v : out)
        for (glm::length_t i = 0; i < L; ++i) {
            if (!(in >> token)) return false;
            char* end = nullptr;
            v[i] = std::strtof(token.c_str(), &end);
            if (end == token.c_str() || *end != '\0') return false;
        }
    return true;
}

// Appends `label`, the count and one line of L hex floats (exact) per vector to `text`.
template <glm::length_t L, glm::qualifier Q>
void writeVectors(std::string& text, const char* label, const std::vector<glm::vec<L, float, Q>>& vectors) {
    text += std::string(label) + " " + std::to_string(vectors.size()) + "\n";
    char number[32];
    for (const glm::vec<L, float, Q>& v : vectors)
        for (glm::length_t i = 0; i < L; ++i) {
            std::snprintf(number, sizeof number, "%a", double(v[i]));
            text += number;
            text += i + 1 < L ? " " : "\n";
        }
}

}  // namespace graded
