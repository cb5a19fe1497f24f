#include "shader/program.h"

#include <algorithm>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/paths.h"
#include "shader/source.h"

namespace sandbox {
namespace {
namespace fs = std::filesystem;

struct Stage {
    GLenum type;
    const char* name;
    const std::string& path;
};

// Deletes a shader object when the build is done with it, also on the error paths.
struct ShaderObject {
    GLuint id;
    explicit ShaderObject(GLenum type) : id(glCreateShader(type)) {}
    ShaderObject(ShaderObject&& other) noexcept : id(std::exchange(other.id, 0)) {}
    ShaderObject& operator=(ShaderObject&&) = delete;
    ~ShaderObject() { glDeleteShader(id); }  // 0 is ignored
};

// A shader's or a program's info log (getIv / getLog: the glGet*iv / glGet*InfoLog pair).
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
    GLint length = 0;
    getIv(object, GL_INFO_LOG_LENGTH, &length);
    if (length <= 0) return {};
    std::string log(static_cast<size_t>(length), '\0');
    getLog(object, length, nullptr, log.data());
    return log;
}

void appendLines(std::string& to, const std::string& lines) {
    if (lines.empty()) return;
    if (!to.empty()) to += '\n';
    to += lines;
}

// Compiles one stage. On failure appends "<stage> shader failed to compile (file):" and the
// mapped log to `errors`; on success appends the mapped log (warnings) to `warnings`.
void compileStage(const ShaderObject& shader, const Stage& stage, const ShaderSource& source,
                  std::string& errors, std::string& warnings) {
    const char* text = source.text.c_str();
    glShaderSource(shader.id, 1, &text, nullptr);
    glCompileShader(shader.id);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id, GL_COMPILE_STATUS, &ok);
    const std::string log = mapLog(infoLog(shader.id, glGetShaderiv, glGetShaderInfoLog), source.files);
    if (ok) {
        appendLines(warnings, log);
        return;
    }
    appendLines(errors, std::string(stage.name) + " shader failed to compile (" +
                            displayPath(source.files[0]) + "):\n" +
                            (log.empty() ? "(the driver gave no message)" : log));
}

// Preprocesses, compiles and links the two stages and returns the program name. `sources`
// keeps what was read, also when it throws ShaderError, so hot reload can watch those files.
GLuint build(const std::string& vertexPath, const std::string& fragmentPath,
             std::vector<ShaderSource>& sources, std::string& warnings) {
    const Stage stages[] = {{GL_VERTEX_SHADER, "vertex", vertexPath},
                            {GL_FRAGMENT_SHADER, "fragment", fragmentPath}};
    sources.assign(std::size(stages), {});
    for (size_t i = 0; i < std::size(stages); ++i) preprocessInto(stages[i].path, sources[i]);

    // Both stages are compiled before reporting, so the student sees all errors at once.
    std::vector<ShaderObject> shaders;
    shaders.reserve(std::size(stages));
    std::string errors;
    for (size_t i = 0; i < std::size(stages); ++i) {
        shaders.emplace_back(stages[i].type);
        compileStage(shaders.back(), stages[i], sources[i], errors, warnings);
    }
    if (!errors.empty()) throw ShaderError(errors);

    const GLuint program = glCreateProgram();
    for (const ShaderObject& shader : shaders) glAttachShader(program, shader.id);
    glLinkProgram(program);
    for (const ShaderObject& shader : shaders) glDetachShader(program, shader.id);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    // Link messages carry no file index: an empty file table keeps them verbatim.
    const std::string log = mapLog(infoLog(program, glGetProgramiv, glGetProgramInfoLog), {});
    const std::string stageFiles =
        "vertex " + displayPath(vertexPath) + ", fragment " + displayPath(fragmentPath);
    if (!ok) {
        glDeleteProgram(program);
        throw ShaderError("link error (" + stageFiles + "): " +
                          (log.empty() ? "(the driver gave no message)" : log));
    }
    if (!log.empty()) appendLines(warnings, "link (" + stageFiles + "): " + log);
    return program;
}

// Drivers may repeat a message (Mesa's linker did, in testing); print each line once.
void printWarnings(const std::string& warnings) {
    std::istringstream lines(warnings);
    std::set<std::string> printed;
    for (std::string line; std::getline(lines, line);)
        if (printed.insert(line).second) std::cerr << line << '\n';
}

std::string absoluteShaderPath(const std::string& path) {
    return fs::absolute(resolveShaderPath(path)).lexically_normal().string();
}

fs::file_time_type modificationTime(const std::string& path) {
    std::error_code ec;
    const fs::file_time_type time = fs::last_write_time(path, ec);
    return ec ? fs::file_time_type::min() : time;
}

// GLSL names of the uniform types a set() overload can meet; anything else in GL 3.3 is
// a sampler.
const char* glslTypeName(GLenum type) {
    static const std::pair<GLenum, const char*> kNames[] = {
        {GL_FLOAT, "float"},       {GL_FLOAT_VEC2, "vec2"},  {GL_FLOAT_VEC3, "vec3"},
        {GL_FLOAT_VEC4, "vec4"},   {GL_INT, "int"},          {GL_INT_VEC2, "ivec2"},
        {GL_INT_VEC3, "ivec3"},    {GL_INT_VEC4, "ivec4"},   {GL_UNSIGNED_INT, "uint"},
        {GL_UNSIGNED_INT_VEC2, "uvec2"}, {GL_UNSIGNED_INT_VEC3, "uvec3"},
        {GL_UNSIGNED_INT_VEC4, "uvec4"}, {GL_BOOL, "bool"},  {GL_BOOL_VEC2, "bvec2"},
        {GL_BOOL_VEC3, "bvec3"},   {GL_BOOL_VEC4, "bvec4"},  {GL_FLOAT_MAT2, "mat2"},
        {GL_FLOAT_MAT3, "mat3"},   {GL_FLOAT_MAT4, "mat4"},  {GL_FLOAT_MAT2x3, "mat2x3"},
        {GL_FLOAT_MAT2x4, "mat2x4"}, {GL_FLOAT_MAT3x2, "mat3x2"}, {GL_FLOAT_MAT3x4, "mat3x4"},
        {GL_FLOAT_MAT4x2, "mat4x2"}, {GL_FLOAT_MAT4x3, "mat4x3"},
    };
    for (const auto& [t, name] : kNames)
        if (t == type) return name;
    return "sampler";
}

bool isSampler(GLenum type) { return glslTypeName(type) == std::string("sampler"); }

// "lights[2]" -> "lights": GL lists an array uniform once, as "lights[0]".
std::string withoutIndex(const std::string& name) {
    if (name.empty() || name.back() != ']') return name;
    return name.substr(0, name.rfind('['));
}

// The type of the active uniform `name` names, or 0 when none matches.
GLenum activeUniformType(GLuint program, const std::string& name) {
    GLint count = 0, maxLength = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
    std::string buffer(static_cast<size_t>(std::max(maxLength, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, static_cast<GLuint>(i), maxLength, &length, &size, &type,
                           buffer.data());
        const std::string active(buffer.data(), static_cast<size_t>(length));
        const bool isArray = active.size() > 3 && active.compare(active.size() - 3, 3, "[0]") == 0;
        if (active == name || (isArray && withoutIndex(active) == withoutIndex(name))) return type;
    }
    return 0;
}

}  // namespace

// --- Handle -------------------------------------------------------------------------------

Program::Handle::Handle(Handle&& other) noexcept : id(std::exchange(other.id, 0)) {}

Program::Handle& Program::Handle::operator=(Handle&& other) noexcept {
    if (this != &other) {
        if (id) glDeleteProgram(id);
        id = std::exchange(other.id, 0);
    }
    return *this;
}

Program::Handle::~Handle() {
    if (id) glDeleteProgram(id);
}

// --- building -----------------------------------------------------------------------------

namespace {
ProgramObserver& observer() {
    static ProgramObserver o;
    return o;
}
std::uint64_t& currentSerial() {
    static std::uint64_t serial = 0;
    return serial;
}
std::uint64_t nextSerial() {
    static std::uint64_t serial = 0;
    return ++serial;
}
}  // namespace

void setProgramObserver(ProgramObserver o) {
    observer() = std::move(o);
    currentSerial() = 0;
}

Program Program::fromFiles(const std::string& vertexPath, const std::string& fragmentPath) {
    Program program;
    program.vertexPath_ = absoluteShaderPath(vertexPath);
    program.fragmentPath_ = absoluteShaderPath(fragmentPath);
    std::vector<ShaderSource> sources;
    std::string warnings;
    program.handle_ = Handle(build(program.vertexPath_, program.fragmentPath_, sources, warnings));
    program.serial_ = nextSerial();
    program.watch(sources);
    if (observer().built) observer().built(program.files());
    printWarnings(warnings);
    return program;
}

std::vector<std::string> Program::files() const {
    std::vector<std::string> paths;
    for (const WatchedFile& f : watched_) paths.push_back(f.path);
    return paths;
}

void Program::makeCurrent() const {
    if (serial_ != currentSerial()) {
        currentSerial() = serial_;
        if (observer().current) observer().current(files());
    }
    glUseProgram(handle_.id);
}

void Program::use() const { makeCurrent(); }

std::string Program::label() const {
    return displayPath(vertexPath_) + ", " + displayPath(fragmentPath_);
}

// --- uniforms -----------------------------------------------------------------------------

namespace {
// Which GLSL types each glUniform* call used by a set() overload may legally write.
bool accepts(GLenum type, int components, bool integer, bool matrix) {
    switch (type) {
    case GL_FLOAT: return components == 1 && !integer && !matrix;
    case GL_INT: return components == 1 && integer;
    case GL_BOOL: return components == 1 && !matrix;  // glUniform1i and glUniform1f both work
    case GL_FLOAT_VEC2: case GL_BOOL_VEC2: return components == 2 && !matrix;
    case GL_FLOAT_VEC3: case GL_BOOL_VEC3: return components == 3 && !matrix;
    case GL_FLOAT_VEC4: case GL_BOOL_VEC4: return components == 4 && !matrix;
    case GL_FLOAT_MAT3: return components == 9 && matrix;
    case GL_FLOAT_MAT4: return components == 16 && matrix;
    default: return isSampler(type) && components == 1 && integer;
    }
}
}  // namespace

GLint Program::prepare(const std::string& name, ValueKind kind) const {
    if (!handle_.id) return -1;
    auto [entry, isNew] = uniforms_.try_emplace(name);
    Uniform& uniform = entry->second;
    if (isNew) {
        uniform.location = glGetUniformLocation(handle_.id, name.c_str());
        uniform.type = activeUniformType(handle_.id, name);
        if (uniform.location < 0)
            warn("uniform '" + name + "' not found (unknown name, or unused so the compiler removed it)");
    }
    if (uniform.location < 0) return -1;

    struct KindInfo { const char* name; int components; bool integer, matrix; };
    static const KindInfo kKinds[] = {
        {"float", 1, false, false},      {"int", 1, true, false},        {"bool", 1, true, false},
        {"glm::vec2", 2, false, false},  {"glm::vec3", 3, false, false}, {"glm::vec4", 4, false, false},
        {"glm::mat3", 9, false, true},   {"glm::mat4", 16, false, true},
    };
    const KindInfo& info = kKinds[static_cast<int>(kind)];
    // glUniform* with the wrong type is a silent GL_INVALID_OPERATION: say so instead.
    if (uniform.type && !accepts(uniform.type, info.components, info.integer, info.matrix)) {
        if (!uniform.warnedType)
            warn("uniform '" + name + "' is declared " + glslTypeName(uniform.type) +
                 " in the shader but was set with a C++ " + info.name + ", so nothing was set");
        uniform.warnedType = true;
        return -1;
    }
    makeCurrent();
    return uniform.location;
}

void Program::warn(const std::string& message) const {
    std::cerr << "warning: " << label() << ": " << message << '\n';
}

void Program::set(const std::string& name, float value) const {
    if (const GLint at = prepare(name, ValueKind::Float); at >= 0) glUniform1f(at, value);
}
void Program::set(const std::string& name, double value) const {
    set(name, static_cast<float>(value));  // GLSL 3.30 has no double uniforms
}
void Program::set(const std::string& name, int value) const {
    if (const GLint at = prepare(name, ValueKind::Int); at >= 0) glUniform1i(at, value);
}
void Program::set(const std::string& name, bool value) const {
    if (const GLint at = prepare(name, ValueKind::Bool); at >= 0) glUniform1i(at, value ? 1 : 0);
}
void Program::set(const std::string& name, const glm::vec2& value) const {
    if (const GLint at = prepare(name, ValueKind::Vec2); at >= 0) glUniform2fv(at, 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::vec3& value) const {
    if (const GLint at = prepare(name, ValueKind::Vec3); at >= 0) glUniform3fv(at, 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::vec4& value) const {
    if (const GLint at = prepare(name, ValueKind::Vec4); at >= 0) glUniform4fv(at, 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::mat3& value) const {
    if (const GLint at = prepare(name, ValueKind::Mat3); at >= 0)
        glUniformMatrix3fv(at, 1, GL_FALSE, glm::value_ptr(value));  // glm is column-major, like GL
}
void Program::set(const std::string& name, const glm::mat4& value) const {
    if (const GLint at = prepare(name, ValueKind::Mat4); at >= 0)
        glUniformMatrix4fv(at, 1, GL_FALSE, glm::value_ptr(value));
}
void Program::setTexture(const std::string& name, int unit) const { set(name, unit); }

// --- hot reload ---------------------------------------------------------------------------

void Program::watch(const std::vector<ShaderSource>& sources) {
    std::vector<std::string> files = {vertexPath_, fragmentPath_};
    for (const ShaderSource& source : sources)
        files.insert(files.end(), source.files.begin(), source.files.end());
    watched_.clear();
    for (const std::string& path : files) {
        const bool seen = std::any_of(watched_.begin(), watched_.end(),
                                      [&](const WatchedFile& w) { return w.path == path; });
        if (!seen) watched_.push_back({path, modificationTime(path)});
    }
}

bool Program::filesChanged() const {
    return std::any_of(watched_.begin(), watched_.end(),
                       [](const WatchedFile& w) { return modificationTime(w.path) != w.mtime; });
}

bool Program::reloadIfChanged(bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - lastCheck_ < kReloadCheckInterval) return false;
    lastCheck_ = now;
    return filesChanged() && reload();
}

bool Program::reload() {
    std::vector<ShaderSource> sources;
    std::string warnings;
    try {
        handle_ = Handle(build(vertexPath_, fragmentPath_, sources, warnings));
        serial_ = nextSerial();
    } catch (const ShaderError& error) {
        watch(sources);  // the same broken files are not rebuilt (nor reported) again
        lastError_ = error.what();
        std::cerr << "shader reload failed, the last working program stays in use:\n"
                  << lastError_ << '\n';
        return false;
    }
    watch(sources);
    uniforms_.clear();
    lastError_.clear();
    std::cerr << "reloaded " << label() << '\n';
    printWarnings(warnings);
    return true;
}

}  // namespace sandbox
