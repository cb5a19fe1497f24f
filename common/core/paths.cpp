#include "core/paths.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace sandbox {
namespace {
std::string& shaderRootOverride() {
    static std::string dir;
    return dir;
}
std::vector<std::string>& overlays() {
    static std::vector<std::string> dirs;
    return dirs;
}
}  // namespace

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

std::string resolveShaderPath(const std::string& relative) {
    if (std::filesystem::path(relative).is_absolute()) return relative;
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
