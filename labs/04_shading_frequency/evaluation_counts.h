#pragma once
// The grid view's count (--set count): how many times each shading frequency evaluates
// blinnPhong() per frame, the table of slides-notes/04_shading_frequency.md.
#include <functional>
#include <vector>

namespace shading_frequency {

// The number of samples (= pixels: the screen has one sample per pixel) that `draw` lets
// through the depth test: an occlusion query. With back faces culled, each covered pixel of a
// sphere counts once.
unsigned countSamples(const std::function<void()>& draw);

// Prints the table for a width x height screen: per grid row, flat per triangle, Gouraud per
// vertex, Phong per covered pixel, and flat as this lab computes it (per covered pixel), from
// samples[i] = countSamples of grid panel i.
void printEvaluationCounts(int width, int height, const std::vector<unsigned>& samples);

}  // namespace shading_frequency
