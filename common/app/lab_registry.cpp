#include "app/lab_registry.h"

#include <algorithm>
#include <map>

namespace sandbox {
namespace {
std::map<std::string, LabFactory>& registry() {
    static std::map<std::string, LabFactory> labs;  // sorted by name, i.e. lecture order
    return labs;
}
}  // namespace

bool registerLab(LabFactory factory) {
    const std::string name = factory()->name();
    registry()[name] = std::move(factory);
    return true;
}

std::vector<std::string> registeredLabs() {
    std::vector<std::string> names;
    for (const auto& [name, factory] : registry()) names.push_back(name);
    return names;
}

std::unique_ptr<Lab> makeLab(const std::string& name) {
    auto it = registry().find(name);
    if (it == registry().end()) {
        std::string known;
        for (const auto& n : registeredLabs()) known += (known.empty() ? "" : ", ") + n;
        throw UsageError("unknown lab '" + name + "' (known: " + known + ")");
    }
    return it->second();
}

}  // namespace sandbox
