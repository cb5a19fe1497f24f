#include "diagnosis.h"

#include <map>
#include <stdexcept>

#include "registry.h"

namespace grading {
namespace {
struct Registered {
    const std::type_info* seen;
    ErasedDiagnosis diagnose;
};
std::map<std::string, Registered>& diagnoses() {
    static std::map<std::string, Registered> all;
    return all;
}
}  // namespace

bool registerDiagnosis(const std::string& test, const std::type_info& seen, ErasedDiagnosis diagnose) {
    if (!diagnoses().emplace(test, Registered{&seen, std::move(diagnose)}).second)
        throw std::logic_error("graded test " + test + " has two diagnoses");
    return true;
}

std::string diagnose(const std::string& test, const std::type_info& type, const void* seen) {
    const auto it = diagnoses().find(test);
    if (it == diagnoses().end()) return "";
    if (*it->second.seen != type)
        throw std::logic_error("the diagnosis of " + test + " sees a " + it->second.seen->name() + ", not a " +
                               type.name());
    return it->second.diagnose(seen);
}

std::vector<std::string> diagnosesWithoutPublicTest() {
    std::vector<std::string> stray;
    for (const auto& [name, registered] : diagnoses()) {
        bool found = false;
        for (const GradedTestInfo& t : gradedTests())
            found = found || (t.fullName() == name && t.visibility == Visibility::Public);
        if (!found) stray.push_back(name);
    }
    return stray;
}

}  // namespace grading
