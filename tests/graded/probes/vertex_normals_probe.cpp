// Lab 04's probe: built with the student's labs/04_shading_frequency/vertex_normals.cpp into a
// program of its own (tests/grading/student_cpp.h), it reads one mesh, calls
// computeVertexNormals once and writes what came back, whatever its size or values.
//   input:   positions N, then N lines "x y z" (hex floats); indices M, then M integers
//   output:  normals K, then K lines "x y z" (hex floats: exact; NaN and Inf as nan, inf)
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "probe_main.h"
#include "vertex_normals.h"

namespace {

bool readFloat(std::FILE* in, float& value) {
    char token[64];
    if (std::fscanf(in, "%63s", token) != 1) return false;
    char* end = nullptr;
    value = std::strtof(token, &end);
    return end != token && *end == '\0';
}

bool readCount(std::FILE* in, const char* label, std::size_t& count) {
    char word[32];
    unsigned long long n = 0;
    if (std::fscanf(in, "%31s %llu", word, &n) != 2 || std::string_view(word) != label) return false;
    count = std::size_t(n);
    return true;
}

bool readMesh(std::FILE* in, std::vector<glm::vec3>& positions, std::vector<std::uint32_t>& indices) {
    std::size_t count = 0;
    if (!readCount(in, "positions", count)) return false;
    positions.resize(count);
    for (glm::vec3& p : positions)
        if (!readFloat(in, p.x) || !readFloat(in, p.y) || !readFloat(in, p.z)) return false;
    if (!readCount(in, "indices", count)) return false;
    indices.resize(count);
    for (std::uint32_t& i : indices)
        if (std::fscanf(in, "%" SCNu32, &i) != 1) return false;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    return probe::runProbe(argc, argv, [](std::FILE* in, std::FILE* out) {
        std::vector<glm::vec3> positions;
        std::vector<std::uint32_t> indices;
        if (!readMesh(in, positions, indices)) return false;
        const std::vector<glm::vec3> normals = computeVertexNormals(positions, indices);
        std::fprintf(out, "normals %zu\n", normals.size());
        for (const glm::vec3& n : normals) std::fprintf(out, "%a %a %a\n", double(n.x), double(n.y), double(n.z));
        return true;
    });
}
