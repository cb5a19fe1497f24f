#pragma once
// A linked vertex + fragment shader program built from GLSL files, with error messages
// that name the file and line the student wrote, uniform setters that warn instead of
// failing silently, and hot reload.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl.h"

namespace sandbox {

struct ShaderSource;

// Told of every program built and of every change of the current program, with the files
// (stage files and includes) of that program. The grader's GL worker uses it to refuse to run
// a student file that timed out earlier (`current` may throw; the draw does not happen) and to
// know which files a hang is in (GL runs a program's draws by the next change or read-back at
// the latest).
struct ProgramObserver {
    std::function<void(const std::vector<std::string>& files)> built;
    std::function<void(const std::vector<std::string>& files)> current;
};
void setProgramObserver(ProgramObserver observer);

class Program {
public:
    // How often reloadIfChanged() looks at the files at most (a stat per file).
    static constexpr std::chrono::milliseconds kReloadCheckInterval{200};

    // An empty program (id() == 0): use() unbinds, set() does nothing.
    Program() = default;

    // Compiles, links and returns the program. Relative paths are relative to the shader
    // root (shaderRoot(), --shaders). Throws ShaderError:
    //   "path: cannot open shader file"
    //   "<stage> shader failed to compile (stage file):" then one "path:line: error: ..."
    //     line per driver message, pointing into the stage file or an included file
    //   "link error (vertex a.vert, fragment b.frag): <driver message>"
    // Compiler and linker warnings of a good build go to stderr.
    static Program fromFiles(const std::string& vertexPath, const std::string& fragmentPath);

    Program(Program&&) = default;
    Program& operator=(Program&&) = default;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    void use() const;
    // The GL name. It changes when reloadIfChanged() swaps in a rebuilt program.
    GLuint id() const { return handle_.id; }
    // Which build this is: unlike id(), never the same for two builds (GL reuses freed names),
    // so what was made with one build can tell when it is stale.
    std::uint64_t buildSerial() const { return serial_; }

    // Uniform setters. GL 3.3 has no glProgramUniform, so each call makes this program
    // current first. An unknown or optimised-out name, or a value of the wrong type (say an
    // int for a float uniform), prints one warning per name to stderr and sets nothing.
    void set(const std::string& name, float value) const;
    void set(const std::string& name, double value) const;  // so that set("t", 0.5) compiles
    void set(const std::string& name, int value) const;
    void set(const std::string& name, bool value) const;
    void set(const std::string& name, const glm::vec2& value) const;
    void set(const std::string& name, const glm::vec3& value) const;
    void set(const std::string& name, const glm::vec4& value) const;
    void set(const std::string& name, const glm::mat3& value) const;
    void set(const std::string& name, const glm::mat4& value) const;
    // Points a sampler uniform at texture unit `unit` (the N of GL_TEXTURE0 + N).
    void setTexture(const std::string& name, int unit) const;

    // Rebuilds the program when a stage file or an included file changed on disk. Looks at
    // most every kReloadCheckInterval unless `force`. On success the new program replaces
    // the old one (id() changes, uniform values and warnings start afresh) and it returns
    // true. On failure the last good program stays in use, the error is printed to stderr
    // once (until the files change again) and kept in lastError(), and it returns false.
    bool reloadIfChanged(bool force = false);
    // Rebuilds now, changed or not (a "reload" key), with the same outcome as above.
    bool reload();
    // The error of the last failed reload; empty after a successful build.
    std::string lastError() const { return lastError_; }

    const std::string& vertexPath() const { return vertexPath_; }
    const std::string& fragmentPath() const { return fragmentPath_; }

private:
    // Owns the GL program name, so that Program's moves can be the defaulted ones.
    struct Handle {
        GLuint id = 0;
        Handle() = default;
        explicit Handle(GLuint name) : id(name) {}
        Handle(Handle&& other) noexcept;
        Handle& operator=(Handle&& other) noexcept;
        ~Handle();
    };

    enum class ValueKind { Float, Int, Bool, Vec2, Vec3, Vec4, Mat3, Mat4 };

    struct Uniform {
        GLint location = -1;
        GLenum type = 0;  // 0: unknown (the name matched no active uniform exactly)
        bool warnedType = false;
    };

    struct WatchedFile {
        std::string path;
        std::filesystem::file_time_type mtime;  // file_time_type::min() while missing
    };

    // The location to pass to glUniform*, or -1 (after a first-time warning) when the
    // value cannot be set. Makes the program current.
    GLint prepare(const std::string& name, ValueKind kind) const;
    void makeCurrent() const;  // glUseProgram, telling the observer of a change
    std::vector<std::string> files() const;
    void warn(const std::string& message) const;
    std::string label() const;  // "shaders/a.vert, shaders/a.frag"
    // Records the modification times of the stage files and of every file in `sources`.
    void watch(const std::vector<ShaderSource>& sources);
    bool filesChanged() const;

    Handle handle_;
    std::uint64_t serial_ = 0;  // unique per build, unlike GL names, which are reused
    std::string vertexPath_, fragmentPath_;  // as resolved, absolute
    mutable std::unordered_map<std::string, Uniform> uniforms_;  // cache, reset on reload
    std::vector<WatchedFile> watched_;
    std::chrono::steady_clock::time_point lastCheck_{};
    std::string lastError_;
};

}  // namespace sandbox
