// Lab 04's probe: built with the student's labs/04_shading_frequency/vertex_normals.cpp into a
// program of its own (tests/grading/student_cpp.h), it reads one mesh, calls
// computeVertexNormals once and writes what came back, whatever its size or values.
//   input:   positions N, then N lines "x y z" (hex floats); indices M, then M integers
//   output:  normals K, then K lines "x y z" (hex floats: exact; NaN and Inf as nan, inf)
#include <cinttypes>
#include <cstdio>
#include <vector>

#include "probe_io.h"
#include "probe_main.h"
#include "vertex_normals.h"

namespace {

using probe::readCount;
using probe::readFloat;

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
