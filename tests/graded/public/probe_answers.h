#pragma once
// Reading what a probe wrote (probes/probe_protocol.h), for the graded tests of the labs whose
// student C++ runs in one: vectors as the probes write them.
#include <cstdlib>
#include <istream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace graded {

// `label` and a count, then that many vectors of three floats (hex, nan, inf: exact). False
// when the text is not that.
inline bool readVectors(std::istream& in, const char* label, std::vector<glm::vec3>& out) {
    std::string word, token;
    std::size_t count = 0;
    if (!(in >> word >> count) || word != label) return false;
    out.resize(count);
    for (glm::vec3& v : out)
        for (int i = 0; i < 3; ++i) {
            if (!(in >> token)) return false;
            char* end = nullptr;
            v[i] = std::strtof(token.c_str(), &end);
            if (end == token.c_str() || *end != '\0') return false;
        }
    return true;
}

}  // namespace graded
