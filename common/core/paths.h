#pragma once
// Resource paths never depend on the working directory: the source root is compiled in,
// SANDBOX_ROOT in the environment overrides it, and --shaders DIR overrides the shader root.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sandbox {

// The repository root: $SANDBOX_ROOT if set, else the compile-time source root.
std::string sourceRoot();
// <root>/shaders, or the folder given to setShaderRoot (--shaders).
std::string shaderRoot();
void setShaderRoot(const std::string& dir);
// Folders searched before shaderRoot() for a root-relative shader path, first match wins:
// --solution puts shaders/solutions/ here, a graded submission puts its own shaders/ here,
// so the student's files are swapped while every other file comes from the project.
void setShaderOverlays(const std::vector<std::string>& dirs);
std::vector<std::string> shaderSearchPath();  // overlays, then shaderRoot()
// Single files swapped by their root-relative name ("01_diffuse/diffuse.glsl" -> a path),
// looked up before the search path, for stage files and #include alike. The grader uses it
// to take one lab's student files from a submission and every other lab's from the solutions.
void setShaderOverrides(const std::map<std::string, std::string>& files);
std::optional<std::string> shaderOverride(const std::string& relative);
// Folders an #include may reach (empty: any). The grader's GL worker gives the student's files
// and the framework's shader folders: a student's #include then names a file by a relative
// name without "..", and no reference solution or other file outside them, even by a link.
void setIncludeRoots(const std::vector<std::string>& dirs);
// Whether an #include's name leaves the folder it is looked up in: absolute, or with a "..".
bool nameLeavesFolder(const std::string& name);
const std::vector<std::string>& includeRoots();
// The root-relative names of the student files: exactly the files in shaders/solutions/ (in a
// handout, which has none, the list shaders/student-files.txt that ./sandbox handout wrote).
std::vector<std::string> studentFiles();
// Every file a student edits in `lab` ("01_diffuse"), repository-relative and sorted: its
// shaders ("shaders/01_diffuse/diffuse.glsl") and its C++, the files of labs/solutions/<lab>/
// (in a handout, the list labs/student-files.txt that ./sandbox handout wrote).
std::vector<std::string> studentFilesOfLab(const std::string& lab);
// The first existing <dir>/<relative> along shaderSearchPath(); if none exists,
// <shaderRoot()>/<relative>, so that the error names the expected place.
std::string resolveShaderPath(const std::string& relative);
// Reads a whole file; throws FileError naming the path when it cannot.
std::string readTextFile(const std::string& path);
bool fileExists(const std::string& path);
bool isDirectory(const std::string& path);

}  // namespace sandbox
