#include "scene/panels.h"

#include <stdexcept>
#include <string>

#include "gl/gl.h"

namespace sandbox::scene {

Panel panelAt(const PanelLayout& layout, int screenWidth, int screenHeight, int index) {
    if (layout.columns < 1 || layout.rows < 1 || index < 0 || index >= layout.count())
        throw std::invalid_argument("panelAt: no panel " + std::to_string(index) + " in a " +
                                    std::to_string(layout.columns) + "x" + std::to_string(layout.rows) + " layout");
    const int column = index % layout.columns;
    const int rowFromBottom = layout.rows - 1 - index / layout.columns;
    Panel p;
    p.x = column * screenWidth / layout.columns;
    p.y = rowFromBottom * screenHeight / layout.rows;
    p.width = (column + 1) * screenWidth / layout.columns - p.x;
    p.height = (rowFromBottom + 1) * screenHeight / layout.rows - p.y;
    return p;
}

void setFittedViewport(const Panel& panel, float aspect) {
    int w = panel.width, h = int(float(panel.width) / aspect);
    if (h > panel.height) h = panel.height, w = int(float(panel.height) * aspect);
    glViewport(panel.x + (panel.width - w) / 2, panel.y + (panel.height - h) / 2, w, h);
}

void forEachPanel(const PanelLayout& layout, int screenWidth, int screenHeight, const glm::vec3& clear,
                  const std::function<void(int index, const Panel& panel)>& draw) {
    // The panels tile the screen: one clear of it all (llvmpipe clears a whole target by
    // filling memory, a scissored part by drawing a rectangle over it).
    glDisable(GL_SCISSOR_TEST);
    glClearColor(clear.r, clear.g, clear.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // The screen starts where the viewport does (App::bindScreen: the window beside its panel).
    GLint screen[4];
    glGetIntegerv(GL_VIEWPORT, screen);
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < layout.count(); ++i) {
        Panel p = panelAt(layout, screenWidth, screenHeight, i);
        p.x += screen[0];
        p.y += screen[1];
        glViewport(p.x, p.y, p.width, p.height);
        glScissor(p.x, p.y, p.width, p.height);
        draw(i, p);
    }
    glDisable(GL_SCISSOR_TEST);
    glViewport(screen[0], screen[1], screenWidth, screenHeight);
}

}  // namespace sandbox::scene
