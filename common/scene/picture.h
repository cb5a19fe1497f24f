#pragma once
// A 2D picture (a texture: a probe, a height map, a normal map) shown at its own aspect,
// centred in a panel, through shaders/common/panel.vert and picture.frag.
#include "app/app.h"
#include "geometry/gpu_mesh.h"
#include "gl/gl.h"
#include "scene/panels.h"
#include "texture/texture.h"

namespace sandbox::scene {

class PictureDraw {
public:
    explicit PictureDraw(App& app);  // loads the program; needs a current GL context

    // The GL_TEXTURE_2D `texture`, `aspect` (width / height) as it is shown.
    void draw(GLuint texture, float aspect, const Panel& panel) const;
    void draw(const Texture2D& texture, const Panel& panel) const;

private:
    const Program& program_;
    ScreenTriangle screen_;
};

}  // namespace sandbox::scene
