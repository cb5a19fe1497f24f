#include "worker_protocol.h"

#include <cctype>
#include <cstring>
#include <sstream>

namespace grading {
namespace {
constexpr std::size_t kMaxNameBytes = 32;
constexpr std::size_t kMaxHeaderBytes = 64;
constexpr const char* kEnd = "end";
constexpr const char* kTexturesField = "textures";
constexpr const char* kTexelsField = "texels";
constexpr const char* kNearestWord = "nearest";
constexpr const char* kLinearWord = "linear";
constexpr const char* kCubeWord = "cube";       // a samplerCube
constexpr const char* kFaceArrayWord = "faces"; // a sampler2DArray of the six faces
constexpr std::size_t kMaxIdentifierBytes = 64;
constexpr std::size_t kBytesPerTexel = 4;  // RGBA8
}  // namespace

const std::string& Message::at(const std::string& name) const {
    const auto it = fields.find(name);
    if (it == fields.end()) throw ProtocolError("the worker's message has no field '" + name + "'");
    return it->second;
}

std::string encode(const Message& message) {
    std::string out;
    for (const auto& [name, value] : message.fields) out += name + " " + std::to_string(value.size()) + "\n" + value;
    return out + kEnd + " 0\n";
}

void MessageReader::feed(const char* bytes, std::size_t size) {
    buffer_.erase(0, pos_);
    pos_ = 0;
    buffer_.append(bytes, size);
}

std::optional<Message> MessageReader::next() {
    for (;;) {
        const std::size_t eol = buffer_.find('\n', pos_);
        if (eol == std::string::npos) {
            if (buffer_.size() - pos_ > kMaxHeaderBytes) throw ProtocolError("a field header is too long");
            return std::nullopt;
        }
        const std::string header = buffer_.substr(pos_, eol - pos_);
        const std::size_t space = header.find(' ');
        if (space == std::string::npos || space == 0 || space > kMaxNameBytes)
            throw ProtocolError("a malformed field header");
        const std::string name = header.substr(0, space), digits = header.substr(space + 1);
        if (digits.empty() || digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string::npos)
            throw ProtocolError("field '" + name + "': a malformed size");
        const std::size_t size = std::stoull(digits);
        if (size > kMaxFieldBytes) throw ProtocolError("field '" + name + "' is too large");
        if (buffer_.size() - (eol + 1) < size) return std::nullopt;  // the rest has not come yet
        pos_ = eol + 1 + size;
        if (name == kEnd) {
            Message done = std::move(current_);
            current_ = {};
            return done;
        }
        if (current_.fields.size() >= kMaxFields) throw ProtocolError("a message with too many fields");
        current_.fields[name] = buffer_.substr(eol + 1, size);
    }
}

std::string joinLines(const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += item + "\n";
    return text;
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> items;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) items.push_back(line);
    return items;
}

std::string packFloats(const std::vector<glm::vec4>& values) {
    std::string bytes(values.size() * sizeof(glm::vec4), '\0');
    if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

std::vector<glm::vec4> unpackFloats(const std::string& bytes) {
    if (bytes.size() % sizeof(glm::vec4)) throw ProtocolError("a float field that is not whole vec4s");
    std::vector<glm::vec4> values(bytes.size() / sizeof(glm::vec4));
    if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
    return values;
}

int parseCount(const std::string& field, const std::string& name) {
    if (field.empty() || field.size() > 9 || field.find_first_not_of("0123456789") != std::string::npos)
        throw ProtocolError("field '" + name + "' is not a count: " + field.substr(0, 20));
    return std::stoi(field);
}

bool isGlslIdentifier(const std::string& name) {
    if (name.empty() || name.size() > kMaxIdentifierBytes || std::isdigit(static_cast<unsigned char>(name[0])))
        return false;
    for (const char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return name.rfind("gl_", 0) != 0;  // GLSL reserves the prefix
}

void putTextures(Message& message, const std::vector<TextureField>& textures) {
    if (textures.empty()) return;
    std::string lines, texels;
    for (const TextureField& t : textures) {
        lines += t.sampler + " " + std::to_string(t.width) + " " + std::to_string(t.height) + " " +
                 (t.linear ? kLinearWord : kNearestWord);
        if (t.shape == TextureShape::Cube) lines += std::string(" ") + kCubeWord;
        if (t.shape == TextureShape::FaceArray) lines += std::string(" ") + kFaceArrayWord;
        lines += "\n";
        texels += t.rgba;
    }
    message.fields[kTexturesField] = lines;
    message.fields[kTexelsField] = texels;
}

std::vector<TextureField> takeTextures(const Message& message) {
    if (!message.has(kTexturesField) && !message.has(kTexelsField)) return {};
    const std::vector<std::string> lines = splitLines(message.at(kTexturesField));
    const std::string& texels = message.at(kTexelsField);
    if (lines.size() > kMaxTextures) throw ProtocolError("more than " + std::to_string(kMaxTextures) + " textures");
    std::vector<TextureField> textures;
    std::size_t used = 0;
    for (const std::string& line : lines) {
        std::istringstream in(line);
        TextureField t;
        std::string width, height, filter, shape, extra;
        if (!(in >> t.sampler >> width >> height >> filter) || ((in >> shape) && (in >> extra)))
            throw ProtocolError("a malformed texture line: " + line.substr(0, 40));
        if (shape == kCubeWord) t.shape = TextureShape::Cube;
        else if (shape == kFaceArrayWord) t.shape = TextureShape::FaceArray;
        else if (!shape.empty()) throw ProtocolError("a texture of an unknown shape: " + line.substr(0, 40));
        if (!isGlslIdentifier(t.sampler)) throw ProtocolError("a texture's sampler is not a GLSL name: " + t.sampler.substr(0, 40));
        t.width = parseCount(width, "width");
        t.height = parseCount(height, "height");
        if (t.width < 1 || t.height < 1 || t.width > kMaxTextureSide || t.height > kMaxTextureSide)
            throw ProtocolError("texture " + t.sampler + ": a size out of 1.." + std::to_string(kMaxTextureSide));
        if (filter != kNearestWord && filter != kLinearWord)
            throw ProtocolError("texture " + t.sampler + ": an unknown filter '" + filter.substr(0, 20) + "'");
        t.linear = filter == kLinearWord;
        if (t.shape != TextureShape::Plane && t.width != t.height)
            throw ProtocolError("texture " + t.sampler + ": cube faces must be square");
        const std::size_t bytes = std::size_t(t.width) * std::size_t(t.height) * kBytesPerTexel * std::size_t(t.layers());
        if (texels.size() - used < bytes) throw ProtocolError("texture " + t.sampler + ": fewer texels than its size");
        t.rgba = texels.substr(used, bytes);
        used += bytes;
        for (const TextureField& earlier : textures)
            if (earlier.sampler == t.sampler) throw ProtocolError("two textures named " + t.sampler);
        textures.push_back(std::move(t));
    }
    if (used != texels.size()) throw ProtocolError("more texels than the textures' sizes");
    return textures;
}

}  // namespace grading
