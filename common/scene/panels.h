#pragma once
// Multi-panel views: the screen divided into a grid of equal panels (the lecture's strips
// and grids of spheres), each with its own viewport, so every panel shows its own small
// scene with its own aspect-correct camera.
#include <functional>

#include <glm/glm.hpp>

namespace sandbox::scene {

struct PanelLayout {
    int columns = 1;
    int rows = 1;
    int count() const { return columns * rows; }
};

// A rectangle of pixels in GL window coordinates: (x, y) is the bottom-left pixel, y grows
// upwards (the order in which the screen is read back: row 0 at the bottom).
struct Panel {
    int x = 0, y = 0, width = 0, height = 0;
    float aspect() const { return float(width) / float(height); }
    bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

// Panel `index` of `layout` on a screenWidth x screenHeight screen. Panels are numbered in
// reading order: index = row * columns + column, row 0 at the TOP. Integer division splits
// the pixels: column c covers x in [c*W/columns, (c+1)*W/columns), and row r (from the top)
// covers, counted from the bottom, y in [(rows-1-r)*H/rows, (rows-r)*H/rows).
Panel panelAt(const PanelLayout& layout, int screenWidth, int screenHeight, int index);

// Sets the viewport to the largest rectangle of width / height = aspect centred in `panel`:
// a picture shown at its own aspect (a texture, a cube cross) inside any panel.
void setFittedViewport(const Panel& panel, float aspect);

// Clears the bound framebuffer (colour `clear` and depth: the panels tile the screen), then
// for each panel in index order sets the viewport and the scissor to it and calls
// draw(index, panel). The screen is screenWidth x screenHeight from the viewport's bottom-left
// corner (App::bindScreen sets it; in the window, the screen is right of its panel), and each
// panel's x and y are the framebuffer's. Afterwards the viewport is the whole screen again
// and the scissor test is off.
void forEachPanel(const PanelLayout& layout, int screenWidth, int screenHeight, const glm::vec3& clear,
                  const std::function<void(int index, const Panel& panel)>& draw);

}  // namespace sandbox::scene
