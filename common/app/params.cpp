#include "app/params.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace sandbox {
namespace {

const char* typeName(const Params::Value& v) {
    switch (v.index()) {
        case 0: return "number";
        case 1: return "whole number";
        case 2: return "bool (true/false/1/0)";
        case 3: return "vec3 (x,y,z or one number)";
        default: return "text";
    }
}

std::string format(const Params::Value& v) {
    std::ostringstream out;
    if (auto f = std::get_if<float>(&v)) out << *f;
    else if (auto i = std::get_if<int>(&v)) out << *i;
    else if (auto b = std::get_if<bool>(&v)) out << (*b ? "true" : "false");
    else if (auto t = std::get_if<std::string>(&v)) out << *t;
    else {
        const glm::vec3 c = std::get<glm::vec3>(v);
        out << c.x << "," << c.y << "," << c.z;
    }
    return out.str();
}

bool parseFloat(const std::string& text, float& out) {
    size_t used = 0;
    try {
        out = std::stof(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == text.size() && std::isfinite(out);
}

bool parseInt(const std::string& text, int& out) {
    size_t used = 0;
    try {
        out = std::stoi(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == text.size();
}

bool parseValue(const std::string& text, Params::Value& value) {
    if (auto f = std::get_if<float>(&value)) return parseFloat(text, *f);
    if (auto i = std::get_if<int>(&value)) return parseInt(text, *i);
    if (auto b = std::get_if<bool>(&value)) {
        if (text == "true" || text == "1") return *b = true, true;
        if (text == "false" || text == "0") return *b = false, true;
        return false;
    }
    if (auto t = std::get_if<std::string>(&value)) return *t = text, true;
    glm::vec3& c = std::get<glm::vec3>(value);
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
    if (parts.size() == 1) {
        float s;
        if (!parseFloat(parts[0], s)) return false;
        c = glm::vec3(s);
        return true;
    }
    if (parts.size() != 3) return false;
    for (int k = 0; k < 3; ++k)
        if (!parseFloat(parts[k], c[k])) return false;
    return true;
}

}  // namespace

void Params::declare(const std::string& name, Value defaultValue, const std::string& description,
                     std::optional<Range> range) {
    if (!entries_.count(name)) order_.push_back(name);
    entries_[name] = {defaultValue, description, defaultValue, range};
}

Params::Range Params::range(const std::string& name) const {
    constexpr float kSpanPerDefault = 4.0f, kMinSpan = 1.0f, kMinWholeSpan = 10.0f;
    const Entry& e = entry(name);
    if (e.range) return *e.range;
    float d = 0.0f, minSpan = kMinSpan;
    bool symmetric = false;
    if (auto f = std::get_if<float>(&e.defaultValue)) d = *f;
    else if (auto i = std::get_if<int>(&e.defaultValue)) d = float(*i), minSpan = kMinWholeSpan;
    else if (auto v = std::get_if<glm::vec3>(&e.defaultValue)) {
        d = std::max({std::abs(v->x), std::abs(v->y), std::abs(v->z)});
        symmetric = true;
    }
    const float span = std::max(minSpan, kSpanPerDefault * std::abs(d));
    return {symmetric || d < 0.0f ? -span : 0.0f, span};
}

bool Params::isColour(const std::string& name) const {
    const Entry& e = entry(name);
    if (!std::holds_alternative<glm::vec3>(e.value)) return false;
    if (name == "kd" || name == "ks" || name == "ka") return true;
    std::string text = name + " " + e.description;
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const char* word : {"colour", "color", "rgb"})
        if (text.find(word) != std::string::npos) return true;
    return false;
}

void Params::setValue(const std::string& name, const Value& value) {
    auto it = entries_.find(name);
    if (it == entries_.end()) throw std::logic_error("parameter '" + name + "' was never declared");
    if (it->second.value.index() != value.index())
        throw std::logic_error("parameter '" + name + "' is a " + typeName(it->second.value) + ", not a " +
                               typeName(value));
    it->second.value = value;
}

void Params::set(const std::string& assignment) {
    const std::string arg = "--set " + assignment;
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError(arg + ": expected name=value");
    const std::string name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    auto it = entries_.find(name);
    if (it == entries_.end()) {
        std::string known;
        for (const auto& n : order_) known += (known.empty() ? "" : ", ") + n;
        throw UsageError(arg + ": unknown parameter '" + name + "' (this lab has: " +
                         (known.empty() ? "none" : known) + ")");
    }
    Value parsed = it->second.value;
    if (!parseValue(text, parsed))
        throw UsageError(arg + ": '" + text + "' is not a " + typeName(parsed) + " (" + name + " is a " +
                         typeName(parsed) + ")");
    it->second.value = parsed;
}

void Params::setDrag(const std::string& name, Drag drag) {
    if (!std::holds_alternative<glm::vec3>(entry(name).value))
        throw std::logic_error("parameter '" + name + "' is not a vec3: it cannot be dragged");
    entries_.at(name).drag = drag;
}

const Params::Entry& Params::entry(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) throw std::logic_error("parameter '" + name + "' was never declared");
    return it->second;
}

float Params::getFloat(const std::string& name) const { return std::get<float>(entry(name).value); }
int Params::getInt(const std::string& name) const { return std::get<int>(entry(name).value); }
bool Params::getBool(const std::string& name) const { return std::get<bool>(entry(name).value); }
glm::vec3 Params::getVec3(const std::string& name) const { return std::get<glm::vec3>(entry(name).value); }
const std::string& Params::getString(const std::string& name) const {
    return std::get<std::string>(entry(name).value);
}

std::string Params::describe() const {
    std::ostringstream out;
    for (const auto& name : order_) {
        const Entry& e = entries_.at(name);
        out << "  " << name << " = " << format(e.value) << "  (" << typeName(e.value) << ") " << e.description
            << "\n";
    }
    return out.str();
}

}  // namespace sandbox
