#include "scene/picture.h"

namespace sandbox::scene {
namespace {

// A unit of its own, so that a picture leaves the lab's texture bindings alone.
constexpr int kPictureUnit = 7;

}  // namespace

PictureDraw::PictureDraw(App& app) : program_(app.loadProgram("common/panel.vert", "common/picture.frag")) {}

void PictureDraw::draw(GLuint texture, float aspect, const Panel& panel) const {
    setFittedViewport(panel, aspect);
    program_.use();
    glActiveTexture(GL_TEXTURE0 + kPictureUnit);
    glBindTexture(GL_TEXTURE_2D, texture);
    program_.set("uImage", kPictureUnit);
    screen_.draw();
}

void PictureDraw::draw(const Texture2D& texture, const Panel& panel) const {
    draw(texture.id(), float(texture.width()) / float(texture.height()), panel);
}

}  // namespace sandbox::scene
