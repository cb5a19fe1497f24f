#include "app/comparison.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"

namespace sandbox {
namespace {

constexpr float kGroundGrey = 0.18f;  // around a picture that does not fill the window

}  // namespace

const char* showingName(Showing showing) {
    switch (showing) {
        case Showing::Yours: return "yours";
        case Showing::Reference: return "reference";
        case Showing::Difference: return "difference";
    }
    return "?";
}

Showing nextShowing(Showing showing) { return Showing((int(showing) + 1) % kShowingCount); }

std::string Difference::describe() const {
    char line[160];
    std::snprintf(line, sizeof line, "%.1f%% of the pixels differ (%d of %d)", 100.0 * share(), differing, pixels);
    return line;
}

Difference differenceOf(const Image& reference, const Image& yours) {
    const CompareResult r = compareImages(reference, yours);  // the graded image tests' options
    Difference d;
    d.heatMap = r.diff;
    d.differing = r.badPixels;
    d.pixels = r.width * r.height;
    return d;
}

void ImageOverlay::show(const Image& image) {
    texture_ = Texture2D(image, TextureOptions{TextureWrap::ClampToEdge, TextureFilter::Linear});
    if (framebuffer_.get() == 0) {
        GLuint id = 0;
        glGenFramebuffers(1, &id);
        framebuffer_ = FramebufferName(id);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.get());
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_.id(), 0);
    const GLenum status = glCheckFramebufferStatus(GL_READ_FRAMEBUFFER);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error(ExitCode::Failure, "the window's picture overlay: framebuffer " + framebufferStatusName(status));
}

void ImageOverlay::draw(int windowWidth, int windowHeight, int left) const {
    if (empty()) return;
    const int w = texture_.width(), h = texture_.height();
    const int areaW = std::max(windowWidth - left, 1);
    // The largest size of the picture's aspect that fits, centred.
    const double scale = std::min(double(areaW) / w, double(windowHeight) / h);
    const int drawnW = int(w * scale), drawnH = int(h * scale);
    const int x0 = left + (areaW - drawnW) / 2, y0 = (windowHeight - drawnH) / 2;
    Framebuffer::bindDefault(windowWidth, windowHeight);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(kGroundGrey, kGroundGrey, kGroundGrey, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.get());
    glBlitFramebuffer(0, 0, w, h, x0, y0, x0 + drawnW, y0 + drawnH, GL_COLOR_BUFFER_BIT,
                      drawnW == w && drawnH == h ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace sandbox
