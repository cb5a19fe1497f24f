#pragma once
// Resource paths never depend on the working directory: the source root is compiled in,
// SANDBOX_ROOT in the environment overrides it, and --shaders DIR overrides the shader root.
#include <string>

namespace sandbox {

// The repository root: $SANDBOX_ROOT if set, else the compile-time source root.
std::string sourceRoot();
// <root>/shaders, or the folder given to setShaderRoot (--shaders).
std::string shaderRoot();
void setShaderRoot(const std::string& dir);
// Reads a whole file; throws FileError naming the path when it cannot.
std::string readTextFile(const std::string& path);
bool fileExists(const std::string& path);
bool isDirectory(const std::string& path);

}  // namespace sandbox
