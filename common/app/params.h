#pragma once
// A lab's parameters: declared with a type, a default and a description, set with
// --set name=value. Values are checked when set, so a typo is an error, not a silent default.
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace sandbox {

class Params {
public:
    // A text value (a file path, say) is a std::string: a bare "..." literal would become a bool.
    using Value = std::variant<float, int, bool, glm::vec3, std::string>;

    void declare(const std::string& name, Value defaultValue, const std::string& description);
    // Parses "name=value"; throws UsageError naming the argument, the name or the type.
    void set(const std::string& assignment);

    float getFloat(const std::string& name) const;
    int getInt(const std::string& name) const;
    bool getBool(const std::string& name) const;
    glm::vec3 getVec3(const std::string& name) const;  // "0.5" sets all three components
    const std::string& getString(const std::string& name) const;  // any text, even empty

    std::string describe() const;  // one line per parameter, for --help
    bool empty() const { return entries_.empty(); }

private:
    struct Entry {
        Value value;
        std::string description;
    };
    const Entry& entry(const std::string& name) const;
    std::vector<std::string> order_;
    std::map<std::string, Entry> entries_;
};

}  // namespace sandbox
