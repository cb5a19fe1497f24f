#include "texture/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace sandbox {
namespace {

// Face names in GL order, for messages.
constexpr std::array<const char*, CubeMap::kFaces> kFaceNames = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

GLint glWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat: return GL_REPEAT;
        case TextureWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
        case TextureWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    }
    return GL_REPEAT;
}

GLint glMinFilter(TextureFilter filter) {
    switch (filter) {
        case TextureFilter::Nearest: return GL_NEAREST;
        case TextureFilter::Linear: return GL_LINEAR;
        case TextureFilter::LinearMipmap: return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLint glMagFilter(TextureFilter filter) {
    return filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
}

// Sets filtering on the texture bound to `target`, generating mipmaps if the filter
// samples them (call after all levels-0 images are uploaded).
void applyFilter(GLenum target, TextureFilter filter) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, glMinFilter(filter));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, glMagFilter(filter));
    if (filter == TextureFilter::LinearMipmap) glGenerateMipmap(target);
}

// Uploads level 0 of an RGBA8 image to a 2D target (GL_TEXTURE_2D or one cube face).
// RGBA8 rows are a multiple of 4 bytes, so the default GL_UNPACK_ALIGNMENT of 4 is safe.
void uploadRgba8(GLenum target, const Image& image) {
    glTexImage2D(target, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.pixels.data());
}

void bindToUnit(GLenum target, GLuint id, int unit) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(target, id);
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

}  // namespace

TextureName makeTextureName() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return TextureName(id);
}

// ---- Texture2D ----

Texture2D::Texture2D(const Image& image, const TextureOptions& options)
    : width_(image.width), height_(image.height) {
    if (image.empty()) throw Error(ExitCode::Failure, "cannot make a texture from an empty image");
    name_ = makeTextureName();
    glBindTexture(GL_TEXTURE_2D, name_.get());
    uploadRgba8(GL_TEXTURE_2D, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(options.wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(options.wrap));
    applyFilter(GL_TEXTURE_2D, options.filter);
}

Texture2D Texture2D::fromFile(const std::string& path, const TextureOptions& options) {
    return Texture2D(readPng(path), options);  // readPng throws FileError naming the file
}

Texture2D Texture2D::fromMipLevels(const std::vector<Image>& levels, TextureWrap wrap) {
    if (levels.empty()) throw Error(ExitCode::Failure, "cannot make a texture from no mip levels");
    int w = levels[0].width, h = levels[0].height;
    for (size_t level = 0; level < levels.size(); ++level) {
        if (levels[level].width != w || levels[level].height != h)
            throw Error(ExitCode::Failure, "mip level " + std::to_string(level) + " is " +
                                               std::to_string(levels[level].width) + "x" +
                                               std::to_string(levels[level].height) + ", it must be " +
                                               std::to_string(w) + "x" + std::to_string(h));
        if (w == 1 && h == 1 && level + 1 != levels.size())
            throw Error(ExitCode::Failure, "mip level " + std::to_string(level) + " is 1x1 but more levels follow");
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
    }
    if (levels.back().width != 1 || levels.back().height != 1)
        throw Error(ExitCode::Failure, "the last mip level must be 1x1");
    Texture2D texture;
    texture.width_ = levels[0].width;
    texture.height_ = levels[0].height;
    texture.name_ = makeTextureName();
    glBindTexture(GL_TEXTURE_2D, texture.name_.get());
    for (size_t level = 0; level < levels.size(); ++level)
        glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_RGBA8, levels[level].width, levels[level].height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, levels[level].pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels.size()) - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return texture;
}

Sampler::Sampler(TextureFilter filter, TextureWrap wrap) {
    GLuint id = 0;
    glGenSamplers(1, &id);
    name_ = SamplerName(id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, glMinFilter(filter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, glMagFilter(filter));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, glWrap(wrap));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, glWrap(wrap));
}

void Texture2D::bind(int unit) const { bindToUnit(GL_TEXTURE_2D, name_.get(), unit); }

// ---- CubeMap ----

namespace {

// Throws unless the six faces are square and of one size.
void requireCubeFaces(const std::array<Image, CubeMap::kFaces>& faces) {
    for (int i = 0; i < CubeMap::kFaces; ++i) {
        const Image& face = faces[i];
        if (face.empty() || face.width != face.height || face.width != faces[0].width)
            throw Error(ExitCode::Failure, std::string("cube map face ") + kFaceNames[i] + " is " +
                                               sizeText(face) + ": faces must be square and the "
                                               "size of face +X (" + sizeText(faces[0]) + ")");
    }
}

}  // namespace

CubeMap::CubeMap(const std::array<Image, kFaces>& faces, TextureFilter filter)
    : faceSize_(faces[0].width) {
    requireCubeFaces(faces);
    name_ = makeTextureName();
    glBindTexture(GL_TEXTURE_CUBE_MAP, name_.get());
    for (int i = 0; i < kFaces; ++i) {
        // GL wants the row at t = 0 first, which is the face's top row (see texture.h).
        uploadRgba8(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(i),
                    flippedVertically(faces[i]));
    }
    // Clamping keeps samples near a face edge from wrapping to the opposite edge.
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    applyFilter(GL_TEXTURE_CUBE_MAP, filter);
}

CubeMap CubeMap::fromFiles(const std::array<std::string, kFaces>& paths, TextureFilter filter) {
    std::array<Image, kFaces> faces;
    for (int i = 0; i < kFaces; ++i) {
        faces[i] = readPng(paths[i]);
        const bool square = faces[i].width == faces[i].height;
        if (!square || faces[i].width != faces[0].width)
            throw FileError("cube map face " + std::string(kFaceNames[i]) + " '" + paths[i] +
                            "' is " + sizeText(faces[i]) + ": faces must be square and the size "
                            "of '" + paths[0] + "' (" + sizeText(faces[0]) + ")");
    }
    return CubeMap(faces, filter);
}

void CubeMap::bind(int unit) const { bindToUnit(GL_TEXTURE_CUBE_MAP, name_.get(), unit); }

// ---- CubeFaceArray ----

CubeFaceArray::CubeFaceArray(const std::array<Image, CubeMap::kFaces>& faces, TextureFilter filter)
    : faceSize_(faces[0].width) {
    requireCubeFaces(faces);
    name_ = makeTextureName();
    glBindTexture(GL_TEXTURE_2D_ARRAY, name_.get());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, faceSize_, faceSize_, CubeMap::kFaces, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, nullptr);
    for (int i = 0; i < CubeMap::kFaces; ++i) {
        // The row at t = 0 first, as CubeMap uploads it.
        const Image rows = flippedVertically(faces[size_t(i)]);
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, i, faceSize_, faceSize_, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                        rows.pixels.data());
    }
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T})
        glTexParameteri(GL_TEXTURE_2D_ARRAY, wrap, GL_CLAMP_TO_EDGE);
    applyFilter(GL_TEXTURE_2D_ARRAY, filter);
}

void CubeFaceArray::bind(int unit) const { bindToUnit(GL_TEXTURE_2D_ARRAY, name_.get(), unit); }

}  // namespace sandbox
