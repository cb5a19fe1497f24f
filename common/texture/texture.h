#pragma once
// Textures: 2D images and cube maps on the GPU, and the CPU side of the lat-long
// (equirectangular) convention. (Making cube faces from a lat-long map is lab 06's task.)
//
// Conventions
//   2D textures: Image row 0 (its bottom row) is uploaded first, so texture coordinate
//     (0, 0) is the bottom-left of the picture and (1, 1) its top-right.
//   World directions: right-handed, +Y up; the default camera looks down -Z.
//   Cube faces: GL order +X, -X, +Y, -Y, +Z, -Z (index = GL_TEXTURE_CUBE_MAP_POSITIVE_X + i).
//     Each face Image is laid out as cube-map files usually are: written with writePng,
//     its columns run along GL's face coordinate s (left to right) and its rows along t
//     (top to bottom). In Image coordinates: pixel (x, y) of an NxN face has
//       s = (x + 0.5) / N,   t = 1 - (y + 0.5) / N,
//     and looks in the direction  axis + (2s-1) * sDirection + (2t-1) * tDirection
//     from GL's cube-map table:
//       face  axis   sDirection  tDirection
//       +X    +X     -Z          -Y
//       -X    -X     +Z          -Y
//       +Y    +Y     +X          +Z
//       -Y    -Y     +X          -Z
//       +Z    +Z     +X          -Y
//       -Z    -Z     -X          -Y
//     The table is left-handed: seen from inside in our right-handed world, a side face
//     appears mirrored left-right and a top/bottom face mirrored top-bottom. That is
//     GL's convention, not a bug (see makeLabelledCubeFaces).
//   Lat-long maps: W x H Image, u = (x + 0.5) / W, v = (y + 0.5) / H.
//     v = 0 is straight down (-Y), v = 0.5 the horizon, v = 1 straight up (+Y).
//     u = 0.5 is -Z (straight ahead), 0.75 is +X (to the right), 0.25 is -X, 0 and 1 are
//     +Z (behind): the panorama, seen from inside, reads left to right as you turn right.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl.h"
#include "image/image.h"
#include "texture/conventions.h"  // the CPU side of the conventions above

namespace sandbox {

// Owns one GL object name and deletes it exactly once. Move-only, so copying a texture
// or framebuffer object can never delete the GL object twice.
template <void (*Delete)(GLuint)>
class UniqueGLName {
public:
    UniqueGLName() = default;
    explicit UniqueGLName(GLuint id) : id_(id) {}
    ~UniqueGLName() { reset(); }
    UniqueGLName(UniqueGLName&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    UniqueGLName& operator=(UniqueGLName&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    UniqueGLName(const UniqueGLName&) = delete;
    UniqueGLName& operator=(const UniqueGLName&) = delete;

    GLuint get() const { return id_; }
    void reset() {
        if (id_ != 0) Delete(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

inline void deleteTextureName(GLuint id) { glDeleteTextures(1, &id); }
using TextureName = UniqueGLName<deleteTextureName>;
// glGenTextures wrapped so the new name is owned from the first moment.
TextureName makeTextureName();

enum class TextureWrap { Repeat, MirroredRepeat, ClampToEdge };
enum class TextureFilter {
    Nearest,        // blocky: shows single texels
    Linear,         // bilinear, no mipmaps: shimmers when minified
    LinearMipmap,   // trilinear: mipmaps are generated
};

struct TextureOptions {
    TextureWrap wrap = TextureWrap::Repeat;  // cube maps always clamp to edge
    TextureFilter filter = TextureFilter::LinearMipmap;
};

// An RGBA8 2D texture.
class Texture2D {
public:
    Texture2D() = default;  // no texture (id 0)
    // Uploads the image (row 0 = t = 0, see the conventions above). Leaves the new texture
    // bound to GL_TEXTURE_2D on the active texture unit.
    explicit Texture2D(const Image& image, const TextureOptions& options = {});
    // Any file stb_image reads; throws FileError naming the file if it is missing or corrupt.
    static Texture2D fromFile(const std::string& path, const TextureOptions& options = {});
    // Every mip level given, not generated: levels[0] is the full size and each next one half
    // of it (rounded down, at least 1) down to 1x1; trilinear filtering (e.g. a test texture
    // whose levels each have their own colour, to show which level is sampled where). Throws
    // sandbox::Error naming the first level whose size is wrong.
    static Texture2D fromMipLevels(const std::vector<Image>& levels, TextureWrap wrap = TextureWrap::Repeat);

    void bind(int unit) const;  // glActiveTexture(GL_TEXTURE0 + unit) + glBindTexture
    GLuint id() const { return name_.get(); }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    TextureName name_;
    int width_ = 0;
    int height_ = 0;
};

// A sampler object: filtering and wrapping that override those of whatever texture is bound
// on its unit, so one texture can be shown filtered several ways (GL 3.3 core).
inline void deleteSamplerName(GLuint id) { glDeleteSamplers(1, &id); }
using SamplerName = UniqueGLName<deleteSamplerName>;
class Sampler {
public:
    Sampler() = default;  // no sampler (id 0): textures use their own parameters
    // TextureFilter::LinearMipmap needs a texture that has mip levels.
    explicit Sampler(TextureFilter filter, TextureWrap wrap = TextureWrap::Repeat);
    void bind(int unit) const { glBindSampler(static_cast<GLuint>(unit), name_.get()); }
    static void unbind(int unit) { glBindSampler(static_cast<GLuint>(unit), 0); }
    GLuint id() const { return name_.get(); }

private:
    SamplerName name_;
};

// An RGBA8 cube map: six square faces of one size, in the face convention above.
class CubeMap {
public:
    static constexpr int kFaces = kCubeFaces;

    CubeMap() = default;
    // Faces in GL order +X, -X, +Y, -Y, +Z, -Z. Throws sandbox::Error unless all six are
    // square and the same size. Leaves the cube map bound on the active texture unit.
    explicit CubeMap(const std::array<Image, kFaces>& faces,
                     TextureFilter filter = TextureFilter::LinearMipmap);
    // Six image files in GL order; throws FileError naming a file that is missing,
    // corrupt, not square or not the size of the first.
    static CubeMap fromFiles(const std::array<std::string, kFaces>& paths,
                             TextureFilter filter = TextureFilter::LinearMipmap);

    void bind(int unit) const;
    GLuint id() const { return name_.get(); }
    int faceSize() const { return faceSize_; }

private:
    TextureName name_;
    int faceSize_ = 0;
};

// The six faces of a cube map as the six layers of a 2D array texture (GL_TEXTURE_2D_ARRAY,
// a sampler2DArray in GLSL): layer i is face i in GL order, texel for texel as CubeMap stores
// it, so texture(faces, vec3(s, t, i)) reads what the cube map reads at face i's (s, t). A
// shader that picks the face and (s, t) itself (a cube-map lookup by hand) samples it.
// Clamped to each layer's edge, no mipmaps unless the filter asks for them.
class CubeFaceArray {
public:
    CubeFaceArray() = default;
    // Throws sandbox::Error unless all six faces are square and the same size. Leaves the
    // array bound on the active texture unit.
    explicit CubeFaceArray(const std::array<Image, CubeMap::kFaces>& faces,
                           TextureFilter filter = TextureFilter::Linear);

    void bind(int unit) const;
    GLuint id() const { return name_.get(); }
    int faceSize() const { return faceSize_; }

private:
    TextureName name_;
    int faceSize_ = 0;
};

}  // namespace sandbox
