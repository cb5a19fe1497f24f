#include "worker_protocol.h"

#include <cstring>
#include <sstream>

namespace grading {
namespace {
constexpr std::size_t kMaxNameBytes = 32;
constexpr std::size_t kMaxHeaderBytes = 64;
constexpr const char* kEnd = "end";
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

}  // namespace grading
