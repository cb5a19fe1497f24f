#pragma once
// Messages between the grader and its GL worker (gl_worker.h): each a list of named fields
// of bytes, written as "name size\n" then the bytes, ended by "end 0\n". The worker runs
// student shaders, so what it sends is read with limits: a malformed or oversized message is
// a ProtocolError, never a crash or an unbounded allocation.
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace grading {

struct ProtocolError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxFieldBytes = std::size_t(64) << 20;
inline constexpr std::size_t kMaxFields = 32;

struct Message {
    std::map<std::string, std::string> fields;
    // The field, or ProtocolError naming it.
    const std::string& at(const std::string& name) const;
    bool has(const std::string& name) const { return fields.count(name) > 0; }
};

std::string encode(const Message& message);

// Bytes in, whole messages out.
class MessageReader {
public:
    void feed(const char* bytes, std::size_t size);
    std::optional<Message> next();  // throws ProtocolError on malformed input

private:
    std::string buffer_;
    std::size_t pos_ = 0;
    Message current_;
};

// Fields that hold lists and numbers.
std::string joinLines(const std::vector<std::string>& items);
std::vector<std::string> splitLines(const std::string& text);
std::string packFloats(const std::vector<glm::vec4>& values);
std::vector<glm::vec4> unpackFloats(const std::string& bytes);  // ProtocolError unless whole vec4s
int parseCount(const std::string& field, const std::string& name);  // a non-negative int, or ProtocolError

// A test texture that a GLSL body samples (harness.h's GpuTexture) as a request carries it:
// a 2D image, or six square faces for a cube map or a 2D array of the faces.
enum class TextureShape { Plane, Cube, FaceArray };
inline constexpr int kCubeFaces = 6;
struct TextureField {
    std::string sampler;  // the uniform the body names: a GLSL identifier
    int width = 0, height = 0;  // of one layer (a face: width == height)
    bool linear = false;  // GL_LINEAR, else GL_NEAREST; never mipmaps
    TextureShape shape = TextureShape::Plane;
    std::string rgba;     // layers() layers of width * height RGBA8 texels, each row 0 first
    int layers() const { return shape == TextureShape::Plane ? 1 : kCubeFaces; }
    bool operator==(const TextureField& o) const {
        return sampler == o.sampler && width == o.width && height == o.height && linear == o.linear &&
               shape == o.shape && rgba == o.rgba;
    }
};
inline constexpr std::size_t kMaxTextures = 8;
inline constexpr int kMaxTextureSide = 4096;
// Two fields: "textures", a line "sampler width height nearest|linear [cube|faces]" per
// texture (no fifth word: a 2D texture), and "texels", their bytes one after the other.
// takeTextures gives none when both are absent, and a ProtocolError for anything malformed (a
// name that is not an identifier, a size out of 1..kMaxTextureSide, faces that are not square,
// bytes that do not add up, more than kMaxTextures).
void putTextures(Message& message, const std::vector<TextureField>& textures);
std::vector<TextureField> takeTextures(const Message& message);
bool isGlslIdentifier(const std::string& name);

}  // namespace grading
