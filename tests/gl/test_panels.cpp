// forEachPanel (scene/panels.h) leaves out the columns the window's panel covers
// (app/app.h coveredColumns): nothing is drawn there, the rest of each panel is drawn as before.
#include <gtest/gtest.h>

#include <vector>

#include "app/app.h"
#include "framebuffer/framebuffer.h"
#include "gl_fixture.h"
#include "image/image.h"
#include "scene/panels.h"

// A namespace of its own: test programs may compile their files in batches (a unity build),
// where file-local names would meet.
namespace gl_panels {

using namespace sandbox;

constexpr int kWidth = 64, kHeight = 16;
const scene::PanelLayout kTwoPanels{2, 1};  // x in [0, 32) and [32, 64)
const glm::vec3 kClear{0.0f, 0.0f, 1.0f};
const glm::u8vec4 kClearPixel{0, 0, 255, 255}, kDrawnPixel{255, 0, 0, 255};

struct Drawn {
    Image picture;
    std::vector<scene::Panel> panels;    // what each draw was handed
    std::vector<glm::ivec4> viewports;   // the viewport while it drew
};

// Each panel "drawn" by a red clear, which the scissor limits as it limits triangles.
Drawn drawPanels() {
    const Framebuffer target(kWidth, kHeight, ColorFormat::RGBA8);
    target.bind();
    Drawn drawn;
    scene::forEachPanel(kTwoPanels, kWidth, kHeight, kClear, [&](int, const scene::Panel& p) {
        drawn.panels.push_back(p);
        glm::ivec4 viewport;
        glGetIntegerv(GL_VIEWPORT, &viewport[0]);
        drawn.viewports.push_back(viewport);
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    });
    drawn.picture = target.readColor();
    return drawn;
}

class PanelsTest : public sandbox::testing::GLTest {};

TEST_F(PanelsTest, UncoveredPanelsAreDrawnWhole) {
    ASSERT_EQ(coveredColumns(), 0);
    const Drawn drawn = drawPanels();
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(drawn.picture.at(x, kHeight / 2), kDrawnPixel) << "x " << x;
}

TEST_F(PanelsTest, CoveredColumnsAreLeftOut) {
    constexpr int kCovered = 40;  // all of panel 0, a quarter of panel 1
    Drawn drawn;
    {
        const ScopedCover cover(kCovered);
        EXPECT_EQ(coveredColumns(), kCovered);
        drawn = drawPanels();
    }
    EXPECT_EQ(coveredColumns(), 0) << "the cover ends with its scope";
    for (int x = 0; x < kWidth; ++x)
        EXPECT_EQ(drawn.picture.at(x, kHeight / 2), x < kCovered ? kClearPixel : kDrawnPixel) << "x " << x;
    // The panels and their viewports are the whole panels: the pictures keep their framing.
    ASSERT_EQ(drawn.panels.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        const scene::Panel& p = drawn.panels[i];
        EXPECT_EQ(p.x, int(i) * kWidth / 2);
        EXPECT_EQ(p.width, kWidth / 2);
        EXPECT_EQ(drawn.viewports[i], glm::ivec4(p.x, p.y, p.width, p.height));
    }
}

}  // namespace gl_panels
