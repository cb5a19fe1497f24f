#pragma once
// Errors that end a program with a documented exit code and a one-line message.
#include <stdexcept>
#include <string>

namespace sandbox {

enum class ExitCode : int {
    Ok = 0,
    Failure = 1,    // a runtime problem not covered below (missing image, bad OBJ, ...)
    Usage = 2,      // bad command line
    Shader = 3,     // shader file missing, compile or link error
    NoContext = 4,  // no GL context could be created
};

class Error : public std::runtime_error {
public:
    Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ExitCode code() const { return code_; }

private:
    ExitCode code_;
};

struct UsageError : Error {
    explicit UsageError(const std::string& m) : Error(ExitCode::Usage, m) {}
};
struct ShaderError : Error {
    explicit ShaderError(const std::string& m) : Error(ExitCode::Shader, m) {}
};
struct ContextError : Error {
    explicit ContextError(const std::string& m) : Error(ExitCode::NoContext, m) {}
};
struct FileError : Error {
    explicit FileError(const std::string& m) : Error(ExitCode::Failure, m) {}
};

}  // namespace sandbox
