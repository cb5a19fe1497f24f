// The panel of a build without Dear ImGui (no libimgui-dev when it was configured): the
// window shows the lab without it. Keys still work (window.cpp); shader errors are printed on
// the terminal as always.
#include <iostream>

#include "app/panel.h"
#include "framebuffer/framebuffer.h"

namespace sandbox {

Panel::Panel(Context&, bool) : visible_(false) {
    std::cerr << "this build has no Dear ImGui: the window has no panel (install libimgui-dev and "
                 "configure again to have it)\n";
}

Panel::~Panel() = default;

bool Panel::wantsMouse() const { return false; }
bool Panel::wantsText() const { return false; }

PanelRequests Panel::draw(const PanelModel&, Params&) { return {}; }

}  // namespace sandbox
