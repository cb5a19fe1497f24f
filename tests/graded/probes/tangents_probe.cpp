// Lab 07's probe: built with the student's labs/07_bump_mapping/tangents.cpp into a program of
// its own (tests/grading/student_cpp.h), it calls computeTangents once per mesh and writes what
// came back, whatever its size or values.
//   input:   meshes K, then per mesh: positions N and N lines "x y z"; normals N and N lines
//            "x y z"; uvs N and N lines "u v" (hex floats); indices M and M integers
//   output:  meshes K, then per mesh: tangents T and T lines "x y z w" (hex floats: exact; NaN
//            and Inf as nan, inf)
#include <cinttypes>
#include <cstdio>
#include <vector>

#include "probe_io.h"
#include "probe_main.h"
#include "tangents.h"

namespace {

struct Mesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> indices;
};

bool readMesh(std::FILE* in, Mesh& mesh) {
    std::size_t count = 0;
    if (!probe::readVectors(in, "positions", mesh.positions) || !probe::readVectors(in, "normals", mesh.normals) ||
        !probe::readVectors(in, "uvs", mesh.uvs) || !probe::readCount(in, "indices", count))
        return false;
    mesh.indices.resize(count);
    for (std::uint32_t& i : mesh.indices)
        if (std::fscanf(in, "%" SCNu32, &i) != 1) return false;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    return probe::runProbe(argc, argv, [](std::FILE* in, std::FILE* out) {
        // Everything is read before the student's code runs: its answers are all that is written.
        std::size_t count = 0;
        if (!probe::readCount(in, "meshes", count)) return false;
        std::vector<Mesh> meshes(count);
        for (Mesh& mesh : meshes)
            if (!readMesh(in, mesh)) return false;
        std::fprintf(out, "meshes %zu\n", count);
        for (const Mesh& mesh : meshes) {
            const std::vector<glm::vec4> tangents =
                computeTangents(mesh.positions, mesh.normals, mesh.uvs, mesh.indices);
            std::fprintf(out, "tangents %zu\n", tangents.size());
            for (const glm::vec4& t : tangents)
                std::fprintf(out, "%a %a %a %a\n", double(t.x), double(t.y), double(t.z), double(t.w));
        }
        return true;
    });
}
