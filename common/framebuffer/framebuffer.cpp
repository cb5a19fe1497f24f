#include "framebuffer/framebuffer.h"

#include <algorithm>

#include "core/error.h"

namespace sandbox {
namespace {

// Depth outside a shadow map: the far plane, so nothing out there casts a shadow.
constexpr float kShadowBorderDepth = 1.0f;

// Binds a framebuffer for a while and puts back both previous bindings (draw and read)
// when it goes out of scope, so helpers never change what the caller draws into.
class ScopedFramebufferBinding {
public:
    ScopedFramebufferBinding(GLenum target, GLuint id) {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw_);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead_);
        glBindFramebuffer(target, id);
    }
    ~ScopedFramebufferBinding() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw_));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead_));
    }
    ScopedFramebufferBinding(const ScopedFramebufferBinding&) = delete;
    ScopedFramebufferBinding& operator=(const ScopedFramebufferBinding&) = delete;

private:
    GLint previousDraw_ = 0;
    GLint previousRead_ = 0;
};

// Puts back the active unit's GL_TEXTURE_2D binding when it goes out of scope: making a
// render target must not swap out the texture a caller has bound for drawing.
class ScopedTexture2DBinding {
public:
    ScopedTexture2DBinding() { glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous_); }
    ~ScopedTexture2DBinding() { glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous_)); }
    ScopedTexture2DBinding(const ScopedTexture2DBinding&) = delete;
    ScopedTexture2DBinding& operator=(const ScopedTexture2DBinding&) = delete;

private:
    GLint previous_ = 0;
};

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

void requireValidSize(const char* what, int width, int height) {
    GLint maxRenderbuffer = 0, maxTexture = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    const int limit = std::min(maxRenderbuffer, maxTexture);
    if (width <= 0 || height <= 0 || width > limit || height > limit)
        throw Error(ExitCode::Failure, std::string(what) + " size " + sizeText(width, height) +
                                           " is not within 1.." + std::to_string(limit) +
                                           " (GL_MAX_RENDERBUFFER_SIZE / GL_MAX_TEXTURE_SIZE)");
}

// The framebuffer bound to GL_FRAMEBUFFER must be complete.
void requireComplete(const std::string& what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error(ExitCode::Failure, what + " is incomplete: " + framebufferStatusName(status));
}

struct TextureFormat {
    GLint internalFormat;
    GLenum format;  // with type: how the (absent) initial data would be laid out
    GLenum type;
};
constexpr TextureFormat kRgba8{GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
constexpr TextureFormat kRgba32F{GL_RGBA32F, GL_RGBA, GL_FLOAT};
constexpr TextureFormat kDepth24{GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
constexpr TextureFormat kDepth32F{GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};

// An uninitialised render-target texture: one level, no mipmaps, so it is complete with
// a non-mipmap filter.
TextureName makeTargetTexture(const TextureFormat& f, int width, int height, GLint filter, GLint wrap) {
    TextureName texture = makeTextureName();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glTexImage2D(GL_TEXTURE_2D, 0, f.internalFormat, width, height, 0, f.format, f.type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    return texture;
}

FramebufferName makeFramebufferName() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return FramebufferName(id);
}

// glReadPixels of the whole target, bottom row first. Rows of 4-byte pixels or floats
// are always 4-byte aligned, so the default GL_PACK_ALIGNMENT of 4 is right.
// Straight into the caller's storage: a fresh image-sized buffer per read costs page faults.
template <typename T>
void readPixels(GLuint framebuffer, int width, int height, GLenum format, GLenum type, T* out, int x = 0) {
    ScopedFramebufferBinding binding(GL_READ_FRAMEBUFFER, framebuffer);
    glReadPixels(x, 0, width, height, format, type, out);
}

template <typename T>
std::vector<T> readPixels(GLuint framebuffer, int width, int height, GLenum format, GLenum type,
                          int valuesPerPixel) {
    std::vector<T> values(static_cast<std::size_t>(width) * height * valuesPerPixel);
    readPixels(framebuffer, width, height, format, type, values.data());
    return values;
}

void bindWithViewport(GLuint framebuffer, int width, int height, int x = 0) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(x, 0, width, height);
}

}  // namespace

std::string framebufferStatusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
        case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
            return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
        case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
        case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS: return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
        case 0: return "glCheckFramebufferStatus failed (status 0)";
        default: return "unknown framebuffer status " + std::to_string(status);
    }
}

// ---- Framebuffer ----

Framebuffer::Framebuffer(int width, int height, ColorFormat color, DepthAttachment depth)
    : width_(width), height_(height), colorFormat_(color), depth_(depth) {
    requireValidSize("framebuffer", width, height);
    framebuffer_ = makeFramebufferName();
    ScopedFramebufferBinding binding(GL_FRAMEBUFFER, framebuffer_.get());
    ScopedTexture2DBinding keepTexture;

    color_ = makeTargetTexture(color == ColorFormat::RGBA32F ? kRgba32F : kRgba8, width, height,
                               GL_LINEAR, GL_CLAMP_TO_EDGE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);

    if (depth == DepthAttachment::Texture) {
        depthTexture_ = makeTargetTexture(kDepth24, width, height, GL_NEAREST, GL_CLAMP_TO_EDGE);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depthTexture_.get(), 0);
    } else if (depth == DepthAttachment::Renderbuffer) {
        GLuint id = 0;
        glGenRenderbuffers(1, &id);
        depthRenderbuffer_ = RenderbufferName(id);
        glBindRenderbuffer(GL_RENDERBUFFER, id);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, id);
    }
    requireComplete("framebuffer " + sizeText(width, height));
}

void Framebuffer::bind() const { bindWithViewport(framebuffer_.get(), width_, height_); }

void Framebuffer::bindDefault(int w, int h, int x) { bindWithViewport(0, w, h, x); }

Image Framebuffer::readColor() const {
    Image image(width_, height_);
    readPixels(framebuffer_.get(), width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    return image;
}

Image Framebuffer::readDefault(int width, int height, int x) {
    Image image(width, height);
    readPixels(0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data(), x);
    return image;
}

ImageF Framebuffer::readColorFloat() const {
    ImageF image(width_, height_);
    readPixels(framebuffer_.get(), width_, height_, GL_RGBA, GL_FLOAT, image.pixels.data());
    return image;
}

std::vector<float> Framebuffer::readDepth() const {
    if (depth_ == DepthAttachment::None)
        throw Error(ExitCode::Failure, "readDepth: this framebuffer has no depth attachment");
    return readPixels<float>(framebuffer_.get(), width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, 1);
}

// ---- DepthMap ----

DepthMap::DepthMap(int width, int height, DepthPrecision precision) : width_(width), height_(height) {
    requireValidSize("depth map", width, height);
    framebuffer_ = makeFramebufferName();
    ScopedFramebufferBinding binding(GL_FRAMEBUFFER, framebuffer_.get());
    ScopedTexture2DBinding keepTexture;

    texture_ = makeTargetTexture(precision == DepthPrecision::Depth32F ? kDepth32F : kDepth24, width,
                                 height, GL_NEAREST, GL_CLAMP_TO_BORDER);
    const float border[4] = {kShadowBorderDepth, kShadowBorderDepth, kShadowBorderDepth,
                             kShadowBorderDepth};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_.get(), 0);
    // No colour attachment: say so, or GL calls the framebuffer incomplete.
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    requireComplete("depth map " + sizeText(width, height));
}

void DepthMap::bind() const { bindWithViewport(framebuffer_.get(), width_, height_); }

void DepthMap::setCompareMode(bool enabled) {
    ScopedTexture2DBinding keepTexture;
    glBindTexture(GL_TEXTURE_2D, texture_.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, enabled ? GL_COMPARE_REF_TO_TEXTURE : GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    // With comparison on, linear filtering averages four comparisons (2x2 PCF) for free.
    const GLint filter = enabled ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
}

std::vector<float> DepthMap::read() const {
    return readPixels<float>(framebuffer_.get(), width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, 1);
}

}  // namespace sandbox
