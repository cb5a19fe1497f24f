#pragma once
// GLSL source assembly (no GL here): `#include "file.glsl"` resolution and the mapping of
// driver error logs back to the files and lines the student wrote.
//
// GLSL has no #include, so preprocess() pastes included files into one string and marks
// each switch of file with `#line <line> <fileIndex>`. The driver then reports errors as
// "<fileIndex>:<line>", and mapLog() turns those into "path:line". Because Mesa reports
// some errors with file index 0 regardless, the lines of included file k are numbered from
// k * 100000 + 1 (so __LINE__ is large there); mapLog() reads the file from either.
#include <string>
#include <vector>

namespace sandbox {

struct ShaderSource {
    std::string text;                // what glShaderSource receives
    std::vector<std::string> files;  // fileIndex -> path; files[0] is the stage file
};

// Reads a stage file and resolves its includes, recursively:
//   - `#include "name"` looks next to the including file first, then in the shader root
//     (overlays first, see shaderSearchPath());
//   - each file is pasted at most once per stage (like an include guard), so two files
//     may include the same helper;
//   - only the stage file may hold #version, and it must come before any #include.
// A relative `path` is relative to the shader root. Throws ShaderError
// "path: cannot open shader file" or "includer:line: cannot include "name": reason".
// #include is handled line by line: it is not skipped inside /* */ comments or #if 0.
ShaderSource preprocess(const std::string& path);

// As preprocess(), filling `out` as it goes. On a ShaderError, out.files still lists every
// file read so far plus the places a missing include was looked for, so that hot reload
// can watch them and retry once the student fixes or creates the file.
void preprocessInto(const std::string& path, ShaderSource& out);

// Rewrites a driver info log into "path:line: message" lines, using the file table of the
// preprocessed source. Understands Mesa "0:12(5): error: ...", NVIDIA "0(12) : error C0000:
// ..." and AMD/Intel "ERROR: 0:12: ..."; other lines (link messages, unknown formats, file
// indices outside the table) are kept verbatim. Blank lines are dropped.
std::string mapLog(const std::string& driverLog, const std::vector<std::string>& files);

// The path as shown to students: relative to the project root when inside it
// ("shaders/lab02/shade.frag"), else unchanged.
std::string displayPath(const std::string& path);

}  // namespace sandbox
