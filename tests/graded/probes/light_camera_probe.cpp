// Lab 08's probe: built with the student's labs/08_shadow_mapping/light_camera.cpp into a
// program of its own (tests/grading/student_cpp.h), it calls directionalLightCamera on every
// directional case and spotLightCamera on every spot case, and writes the matrices that came
// back, whatever their values. All vectors are in WORLD space.
//   input:   directional K, then K lines "tx ty tz  minx miny minz  maxx maxy maxz" (the
//            direction towards the light and the scene's box; hex floats);
//            spot K, then K lines the same with the light's position for t
//   output:  directional K, then K lines of 32 floats: the view, then the projection, each
//            column by column (glm's order); spot K, the same (hex floats: exact; NaN and Inf
//            as nan, inf)
#include <cstdio>

#include "light_camera.h"
#include "probe_io.h"
#include "probe_main.h"

namespace {

using probe::readCount;
using probe::readFloat;

bool readVector(std::FILE* in, glm::vec3& v) { return readFloat(in, v.x) && readFloat(in, v.y) && readFloat(in, v.z); }

void writeMatrix(std::FILE* out, const glm::mat4& m) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) std::fprintf(out, " %a", double(m[column][row]));
}

// One section: its label and count, then each case's camera from `camera`.
bool runSection(std::FILE* in, std::FILE* out, const char* label, LightCamera (*camera)(glm::vec3, glm::vec3, glm::vec3)) {
    std::size_t count = 0;
    if (!readCount(in, label, count)) return false;
    std::fprintf(out, "%s %zu\n", label, count);
    for (std::size_t i = 0; i < count; ++i) {
        glm::vec3 light, sceneMin, sceneMax;
        if (!readVector(in, light) || !readVector(in, sceneMin) || !readVector(in, sceneMax)) return false;
        const LightCamera c = camera(light, sceneMin, sceneMax);
        writeMatrix(out, c.view);
        writeMatrix(out, c.projection);
        std::fprintf(out, "\n");
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    return probe::runProbe(argc, argv, [](std::FILE* in, std::FILE* out) {
        return runSection(in, out, "directional", directionalLightCamera) &&
               runSection(in, out, "spot", spotLightCamera);
    });
}
