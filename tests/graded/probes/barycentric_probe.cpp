// Lab 05's probe: built with the student's labs/05_texture_mapping/barycentric.cpp into a
// program of its own (tests/grading/student_cpp.h), it calls barycentric once per point and
// interpolate once per set of weights, and writes what came back, whatever the values.
//   input:   barycentric N, then N lines "px py ax ay bx by cx cy" (hex floats);
//            interpolate M, then M lines "wx wy wz fi.x fi.y fi.z fj.x fj.y fj.z fk.x fk.y fk.z"
//   output:  weights N, then N lines "x y z"; values M, then M lines "x y z"
//            (hex floats: exact; NaN and Inf as nan, inf)
#include <array>
#include <cstdio>
#include <vector>

#include "barycentric.h"
#include "probe_io.h"
#include "probe_main.h"

namespace {

using probe::readCount;
using probe::readFloat;

template <std::size_t N>
bool readFloats(std::FILE* in, std::array<float, N>& values) {
    for (float& v : values)
        if (!readFloat(in, v)) return false;
    return true;
}

void write(std::FILE* out, const glm::vec3& v) { std::fprintf(out, "%a %a %a\n", double(v.x), double(v.y), double(v.z)); }

}  // namespace

int main(int argc, char** argv) {
    return probe::runProbe(argc, argv, [](std::FILE* in, std::FILE* out) {
        // Everything is read before the student's code runs: its answers are all that is written.
        std::size_t points = 0, sets = 0;
        if (!readCount(in, "barycentric", points)) return false;
        std::vector<std::array<float, 8>> triangles(points);
        for (auto& t : triangles)
            if (!readFloats(in, t)) return false;
        if (!readCount(in, "interpolate", sets)) return false;
        std::vector<std::array<float, 12>> values(sets);
        for (auto& v : values)
            if (!readFloats(in, v)) return false;

        std::fprintf(out, "weights %zu\n", points);
        for (const auto& t : triangles)
            write(out, barycentric({t[0], t[1]}, {t[2], t[3]}, {t[4], t[5]}, {t[6], t[7]}));
        std::fprintf(out, "values %zu\n", sets);
        for (const auto& v : values)
            write(out, interpolate({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, {v[9], v[10], v[11]}));
        return true;
    });
}
