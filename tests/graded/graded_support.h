#pragma once
// What every lab's graded tests do alike: run the student's GLSL, fail with the student's feedback alone, compare a view with the reference.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/paths.h"
#include "graded_random.h"
#include "harness.h"

namespace graded {

// One test texture per size, sampler name(i) for the i-th, every channel of every texel (alpha
// too) a random 8-bit level.
inline std::vector<grading::GpuTexture> randomTextures(Random& random, const std::vector<glm::ivec2>& sizes,
                                                       const std::function<std::string(size_t)>& name,
                                                       grading::TexelFilter filter) {
    constexpr int kLevels = 256;
    std::vector<grading::GpuTexture> textures;
    for (size_t i = 0; i < sizes.size(); ++i) {
        grading::GpuTexture texture{name(i), sandbox::Image(sizes[i].x, sizes[i].y), filter};
        for (std::uint8_t& level : texture.image.pixels) level = std::uint8_t(random.index(kLevels));
        textures.push_back(std::move(texture));
    }
    return textures;
}

// Fails with the result's message alone, the student's feedback (without GoogleTest's
// "Value of:"), then `more`.
inline void expectOk(const ::testing::AssertionResult& result, const std::string& more = "") {
    if (!result) ADD_FAILURE() << result.message() << more;
}

// grading::evaluateGlsl with the student's shaders.
inline std::vector<glm::vec4> runStudent(const std::vector<std::string>& includes, const std::string& body,
                                         const std::vector<grading::GpuCase>& cases,
                                         const std::vector<grading::GpuTexture>& textures = {}) {
    grading::useShaders(grading::Shaders::Student);
    return grading::evaluateGlsl(includes, body, cases, textures);
}

// Where a student sees the reference of a view: with --solution in the instructor's tree, in
// the shipped reference images in a handout.
inline std::string compareWithReference(const std::string& lab, const std::string& view) {
    const std::string run = "./sandbox run " + lab + " --view " + view;
    if (grading::haveReferenceSolutions()) return "Compare " + run + " with the same run with --solution.";
    return "Compare " + run + " with " + grading::referenceImageFolder().substr(sandbox::sourceRoot().size() + 1) +
           "/" + lab + "/ (report.html shows Expected | Yours | Difference).";
}

// One view of `lab` rendered with the student's shaders against the reference: on a
// difference, the comparison's message, "The <view> view shows <whatItShows>." and `more`.
inline void expectViewMatchesReference(const std::string& lab, const std::string& view,
                                       const sandbox::RenderSettings& settings, const std::string& whatItShows,
                                       const std::string& more = "") {
    const sandbox::Image expected = grading::renderView(lab, view, grading::Shaders::Reference, settings);
    const sandbox::Image yours = grading::renderView(lab, view, grading::Shaders::Student, settings);
    expectOk(grading::imagesMatch(view, expected, yours), "\nThe " + view + " view shows " + whatItShows + "." + more);
}

}  // namespace graded
