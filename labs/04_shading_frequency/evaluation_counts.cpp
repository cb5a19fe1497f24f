#include "evaluation_counts.h"

#include <iostream>

#include "gl/gl.h"
#include "scene.h"

namespace shading_frequency {

unsigned countSamples(const std::function<void()>& draw) {
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    draw();
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint samples = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
    glDeleteQueries(1, &query);
    return samples;
}

void printEvaluationCounts(int width, int height, const std::vector<unsigned>& samples) {
    const int columns = kGridLayout.columns;
    const auto column = [](Frequency f) { return static_cast<int>(f); };
    long total[4] = {0, 0, 0, 0};
    std::cout << "Blinn-Phong evaluations per frame, view grid at " << width << "x" << height << "\n"
              << "| row | sphere (segments x rings) | flat: per triangle | Gouraud: per vertex"
              << " | Phong: per covered pixel | flat in this lab: per covered pixel |\n"
              << "|---|---|---|---|---|---|\n";
    for (int row = 0; row < kGridLayout.rows; ++row) {
        const Tessellation& t = kGridTessellations[size_t(row)];
        const long counts[4] = {t.triangleCount(), t.vertexCount(),
                                long(samples[size_t(row * columns + column(Frequency::Phong))]),
                                long(samples[size_t(row * columns + column(Frequency::Flat))])};
        std::cout << "| " << row << " | " << t.segments << " x " << t.rings;
        for (int k = 0; k < 4; ++k) {
            std::cout << " | " << counts[k];
            total[k] += counts[k];
        }
        std::cout << " |\n";
    }
    std::cout << "| all | ";
    for (long k : total) std::cout << " | " << k;
    std::cout << " |\n";
}

}  // namespace shading_frequency
