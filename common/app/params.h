#pragma once
// A lab's parameters: declared with a type, a default and a description, set with
// --set name=value. Values are checked when set, so a typo is an error, not a silent default.
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace sandbox {

class Params {
public:
    // A text value (a file path, say) is a std::string: a bare "..." literal would become a bool.
    using Value = std::variant<float, int, bool, glm::vec3, std::string>;

    // The span a window's slider offers (a number, a whole number, a vec3's components);
    // --set is not limited by it.
    struct Range {
        float min, max;
    };
    void declare(const std::string& name, Value defaultValue, const std::string& description,
                 std::optional<Range> range = std::nullopt);
    // Parses "name=value"; throws UsageError naming the argument, the name or the type.
    void set(const std::string& assignment);

    float getFloat(const std::string& name) const;
    int getInt(const std::string& name) const;
    bool getBool(const std::string& name) const;
    glm::vec3 getVec3(const std::string& name) const;  // "0.5" sets all three components
    const std::string& getString(const std::string& name) const;  // any text, even empty

    std::string describe() const;  // one line per parameter, for --help
    bool empty() const { return entries_.empty(); }

    // For a window's panel: the names in declaration order and each one's value, default,
    // description and range.
    const std::vector<std::string>& names() const { return order_; }
    const Value& value(const std::string& name) const { return entry(name).value; }
    const Value& defaultValue(const std::string& name) const { return entry(name).defaultValue; }
    const std::string& description(const std::string& name) const { return entry(name).description; }
    // The declared range, else by the rule: a number or whole number with default d >= 0
    // spans [0, s], with d < 0 [-s, s], where s = max(1, 4|d|) (10 at least for a whole
    // number); a vec3 spans [-s, s] with s from its largest component.
    Range range(const std::string& name) const;
    // A vec3 shown as a colour: the name is kd, ks or ka, or the name or description says
    // colour, color or RGB.
    bool isColour(const std::string& name) const;
    // Sets a value of the declared type (std::logic_error otherwise).
    void setValue(const std::string& name, const Value& value);

    // A vec3 the window's right mouse button turns about the camera's target: a point in
    // world space (a light's position) or a world-space direction (towards a light).
    enum class Drag { None, Point, Direction };
    void setDrag(const std::string& name, Drag drag);  // std::logic_error unless a vec3
    Drag drag(const std::string& name) const { return entry(name).drag; }

private:
    struct Entry {
        Value value;
        std::string description;
        Value defaultValue;
        std::optional<Range> range;
        Drag drag = Drag::None;
    };
    const Entry& entry(const std::string& name) const;
    std::vector<std::string> order_;
    std::map<std::string, Entry> entries_;
};

}  // namespace sandbox
