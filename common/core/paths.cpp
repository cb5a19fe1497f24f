#include "core/paths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace sandbox {
namespace {
constexpr const char* kStudentFileList = "shaders/student-files.txt";
constexpr const char* kCppStudentFileList = "labs/student-files.txt";
std::string& shaderRootOverride() {
    static std::string dir;
    return dir;
}
std::map<std::string, std::string>& overrides() {
    static std::map<std::string, std::string> files;
    return files;
}
std::vector<std::string>& overlays() {
    static std::vector<std::string> dirs;
    return dirs;
}
std::vector<std::string>& includeRootList() {
    static std::vector<std::string> dirs;
    return dirs;
}
}  // namespace

void setIncludeRoots(const std::vector<std::string>& dirs) {
    std::vector<std::string> canonical;
    for (const std::string& d : dirs) canonical.push_back(std::filesystem::weakly_canonical(d).string());
    includeRootList() = canonical;
}
const std::vector<std::string>& includeRoots() { return includeRootList(); }

bool nameLeavesFolder(const std::string& name) {
    const std::filesystem::path p(name);
    for (const std::filesystem::path& part : p)
        if (part == "..") return true;
    return p.is_absolute();
}

std::string sourceRoot() {
    if (const char* env = std::getenv("SANDBOX_ROOT"); env && *env) return env;
    return SANDBOX_SOURCE_ROOT;
}

std::string shaderRoot() {
    if (!shaderRootOverride().empty()) return shaderRootOverride();
    return sourceRoot() + "/shaders";
}

void setShaderRoot(const std::string& dir) { shaderRootOverride() = dir; }

void setShaderOverlays(const std::vector<std::string>& dirs) { overlays() = dirs; }

std::vector<std::string> shaderSearchPath() {
    std::vector<std::string> path = overlays();
    path.push_back(shaderRoot());
    return path;
}

void setShaderOverrides(const std::map<std::string, std::string>& files) { overrides() = files; }

std::optional<std::string> shaderOverride(const std::string& relative) {
    const std::string key = std::filesystem::path(relative).lexically_normal().generic_string();
    auto it = overrides().find(key);
    if (it == overrides().end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> studentFiles() {
    const std::filesystem::path solutions = sourceRoot() + "/shaders/solutions";
    std::vector<std::string> files;
    if (isDirectory(solutions.string())) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(solutions))
            if (entry.is_regular_file()) files.push_back(entry.path().lexically_relative(solutions).generic_string());
    } else {
        // A handout has no solutions; ./sandbox handout listed the student files instead.
        std::ifstream list(sourceRoot() + "/" + kStudentFileList);
        for (std::string name; std::getline(list, name);)
            if (!name.empty()) files.push_back(name);
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> studentFilesOfLab(const std::string& lab) {
    std::vector<std::string> files;
    for (const std::string& f : studentFiles())
        if (f.rfind(lab + "/", 0) == 0) files.push_back("shaders/" + f);
    const std::string cppSolutions = sourceRoot() + "/labs/solutions/" + lab;
    if (isDirectory(cppSolutions)) {
        for (const auto& entry : std::filesystem::directory_iterator(cppSolutions))
            if (entry.is_regular_file()) files.push_back("labs/" + lab + "/" + entry.path().filename().string());
    } else {
        std::ifstream list(sourceRoot() + "/" + kCppStudentFileList);
        for (std::string line; std::getline(list, line);)
            if (line.rfind(lab + "/", 0) == 0) files.push_back("labs/" + line);
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string resolveShaderPath(const std::string& relative) {
    if (std::filesystem::path(relative).is_absolute()) return relative;
    if (auto file = shaderOverride(relative)) return *file;
    for (const std::string& dir : shaderSearchPath()) {
        const std::string candidate = dir + "/" + relative;
        if (fileExists(candidate)) return candidate;
    }
    return shaderRoot() + "/" + relative;
}

std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path + ": cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool fileExists(const std::string& path) { return std::filesystem::is_regular_file(path); }
bool isDirectory(const std::string& path) { return std::filesystem::is_directory(path); }

}  // namespace sandbox
