#pragma once
// Off-screen render targets: a colour + depth framebuffer (post-processing, read-back for
// tests and PNGs) and a depth-only map (shadow mapping).
//
// Read-back order: every read returns rows bottom-up (row 0 = bottom of the target), the
// convention of image/image.h; writePng flips them so the file looks like the screen.
// Creating a target leaves the framebuffer bindings and the active unit's GL_TEXTURE_2D
// binding as they were (the renderbuffer binding does change); reading leaves the read
// binding as it was.
#include <string>
#include <vector>

#include "gl/gl.h"
#include "image/image.h"
#include "texture/texture.h"

namespace sandbox {

inline void deleteFramebufferName(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void deleteRenderbufferName(GLuint id) { glDeleteRenderbuffers(1, &id); }
using FramebufferName = UniqueGLName<deleteFramebufferName>;
using RenderbufferName = UniqueGLName<deleteRenderbufferName>;

enum class ColorFormat {
    RGBA8,    // 0..1 in 8 bits per channel, like the screen
    RGBA32F,  // full float: HDR, or exact values for tests
};

enum class DepthAttachment {
    None,
    Renderbuffer,  // 24-bit, cannot be sampled; readDepth still works
    Texture,       // 24-bit texture that shaders can sample (depthTexture())
};

// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT" etc. for a glCheckFramebufferStatus value.
std::string framebufferStatusName(GLenum status);

class Framebuffer {
public:
    Framebuffer() = default;  // no framebuffer (id 0)
    // Throws sandbox::Error for a size outside 1..GL_MAX_RENDERBUFFER_SIZE or when GL
    // reports the framebuffer incomplete (the message names the status).
    Framebuffer(int width, int height, ColorFormat color = ColorFormat::RGBA8,
                DepthAttachment depth = DepthAttachment::Renderbuffer);

    // Draws go here from now on; the viewport is set to the whole target.
    void bind() const;
    // Back to framebuffer 0 (the window) with a w x h viewport whose left column is x.
    static void bindDefault(int w, int h, int x = 0);
    // What framebuffer 0 (the window's back buffer) shows there, bottom row first.
    static Image readDefault(int width, int height, int x = 0);

    Image readColor() const;                // RGBA8 (float targets are clamped to 0..1)
    ImageF readColorFloat() const;          // RGBA32F (RGBA8 targets give k / 255)
    std::vector<float> readDepth() const;   // width * height values in 0..1, bottom row first

    GLuint id() const { return framebuffer_.get(); }
    GLuint colorTexture() const { return color_.get(); }
    GLuint depthTexture() const { return depthTexture_.get(); }  // 0 unless DepthAttachment::Texture
    int width() const { return width_; }
    int height() const { return height_; }
    ColorFormat colorFormat() const { return colorFormat_; }

private:
    FramebufferName framebuffer_;
    TextureName color_;
    TextureName depthTexture_;
    RenderbufferName depthRenderbuffer_;
    int width_ = 0;
    int height_ = 0;
    ColorFormat colorFormat_ = ColorFormat::RGBA8;
    DepthAttachment depth_ = DepthAttachment::None;
};

enum class DepthPrecision {
    Depth24,   // GL_DEPTH_COMPONENT24
    Depth32F,  // GL_DEPTH_COMPONENT32F
};

// A depth-only framebuffer for shadow maps. The texture samples with:
//   - nearest filtering and compare mode off: a sampler2D reads the stored depth;
//     setCompareMode(true) switches to a sampler2DShadow with GL_LEQUAL and linear
//     filtering (the hardware's 2x2 percentage-closer filter);
//   - clamp to border with depth 1.0 outside, so points outside the light's view are lit.
class DepthMap {
public:
    DepthMap() = default;
    DepthMap(int width, int height, DepthPrecision precision = DepthPrecision::Depth24);

    void bind() const;  // as Framebuffer::bind
    void setCompareMode(bool enabled);  // leaves texture bindings as they were
    std::vector<float> read() const;    // width * height depths, bottom row first

    GLuint id() const { return framebuffer_.get(); }
    GLuint texture() const { return texture_.get(); }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    FramebufferName framebuffer_;
    TextureName texture_;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace sandbox
