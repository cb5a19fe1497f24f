// forEachPanel (scene/panels.h): the panels tile the screen, which starts where the viewport
// does (the window's screen is right of its panel), each drawn with the viewport and the
// scissor of its own rectangle.
#include <gtest/gtest.h>

#include <vector>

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

// Panel `redPanel` "drawn" by a red clear, which the scissor limits as it limits triangles,
// on the screen of the target's columns x >= screenX.
Drawn drawPanels(int redPanel, int screenX = 0) {
    const Framebuffer target(kWidth, kHeight, ColorFormat::RGBA8);
    target.bind();
    glViewport(screenX, 0, kWidth - screenX, kHeight);
    Drawn drawn;
    scene::forEachPanel(kTwoPanels, kWidth - screenX, kHeight, kClear, [&](int index, const scene::Panel& p) {
        drawn.panels.push_back(p);
        glm::ivec4 viewport;
        glGetIntegerv(GL_VIEWPORT, &viewport[0]);
        drawn.viewports.push_back(viewport);
        if (index != redPanel) return;
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    });
    glm::ivec4 after;
    glGetIntegerv(GL_VIEWPORT, &after[0]);
    EXPECT_EQ(after, glm::ivec4(screenX, 0, kWidth - screenX, kHeight)) << "the screen's viewport again";
    drawn.picture = target.readColor();
    return drawn;
}

class PanelsTest : public sandbox::testing::GLTest {};

TEST_F(PanelsTest, PanelsTileTheScreenEachWithItsViewport) {
    const Drawn drawn = drawPanels(1);
    for (int x = 0; x < kWidth; ++x)
        EXPECT_EQ(drawn.picture.at(x, kHeight / 2), x < kWidth / 2 ? kClearPixel : kDrawnPixel) << "x " << x;
    ASSERT_EQ(drawn.panels.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        const scene::Panel& p = drawn.panels[i];
        EXPECT_EQ(p.x, int(i) * kWidth / 2);
        EXPECT_EQ(p.width, kWidth / 2);
        EXPECT_EQ(drawn.viewports[i], glm::ivec4(p.x, p.y, p.width, p.height));
    }
}

TEST_F(PanelsTest, TheScreenStartsWhereTheViewportDoes) {
    constexpr int kScreenX = 16;  // as the window's panel takes the columns left of it
    const Drawn drawn = drawPanels(1, kScreenX);
    constexpr int kPanelWidth = (kWidth - kScreenX) / 2;
    for (int x = 0; x < kWidth; ++x)
        EXPECT_EQ(drawn.picture.at(x, kHeight / 2), x < kScreenX + kPanelWidth ? kClearPixel : kDrawnPixel) << "x " << x;
    ASSERT_EQ(drawn.panels.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        const scene::Panel& p = drawn.panels[i];
        EXPECT_EQ(p.x, kScreenX + int(i) * kPanelWidth) << "a panel's x is the framebuffer's";
        EXPECT_EQ(p.width, kPanelWidth);
        EXPECT_EQ(drawn.viewports[i], glm::ivec4(p.x, p.y, p.width, p.height));
    }
}

}  // namespace gl_panels
