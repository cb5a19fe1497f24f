#include "shader/source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"

namespace sandbox {
namespace {
namespace fs = std::filesystem;

// GLSL 3.30 and GLSL ES changed #line: the line after `#line L` is numbered L. Before 3.30
// it was L + 1 (Mesa follows both rules, by the #version of the shader).
constexpr int kFirstVersionWithNewLineRule = 330;
// A shader without #version is GLSL 1.10.
constexpr int kDefaultVersion = 110;
// Included file k is numbered from k * kLinesPerFile + 1, so that the line alone tells the
// file: Mesa 22 reports semantic errors (undeclared name, wrong type) with source string 0
// whatever #line said; only syntax errors carry the right one.
constexpr long kLinesPerFile = 100000;

// A number of more digits than this is no line number or version (and would not fit an int).
constexpr size_t kMaxDigits = 9;

// Reads one line left to right, for the few fixed shapes of line below (a regular expression
// library costs the build more than these few lines).
class LineReader {
public:
    explicit LineReader(std::string_view line) : s_(line) {}
    void skipSpace() {
        while (!atEnd() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    // At least one space, then any more.
    bool spaces() {
        const size_t from = i_;
        skipSpace();
        return i_ > from;
    }
    bool literal(std::string_view word) {
        if (s_.substr(i_, word.size()) != word) return false;
        i_ += word.size();
        return true;
    }
    // 1 to maxDigits decimal digits, and no more.
    std::optional<std::string> digits(size_t maxDigits = kMaxDigits) {
        size_t end = i_;
        while (end < s_.size() && std::isdigit(static_cast<unsigned char>(s_[end]))) ++end;
        if (end == i_ || end - i_ > maxDigits) return std::nullopt;
        return take(end);
    }
    // Letters, digits and '_' (possibly none).
    std::string word() {
        size_t end = i_;
        while (end < s_.size() && isWordChar(s_[end])) ++end;
        return take(end);
    }
    // One or more characters before `close`, and `close` itself.
    std::optional<std::string> before(char close) {
        const size_t end = s_.find(close, i_);
        if (end == std::string_view::npos || end == i_) return std::nullopt;
        std::string text = take(end);
        ++i_;
        return text;
    }
    std::string rest() { return take(s_.size()); }
    bool atEnd() const { return i_ >= s_.size(); }
    bool atWordEnd() const { return atEnd() || !isWordChar(s_[i_]); }

private:
    static bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
    std::string take(size_t end) {
        std::string text(s_.substr(i_, end - i_));
        i_ = end;
        return text;
    }
    std::string_view s_;
    size_t i_ = 0;
};

// Past `#directive` at the start of a line (spaces allowed around '#').
bool directive(LineReader& r, std::string_view name) {
    r.skipSpace();
    if (!r.literal("#")) return false;
    r.skipSpace();
    return r.literal(name);
}

struct VersionLine {
    int version;
    std::string profile;  // "core", "es" or ""
};
// `#version 330 core`
std::optional<VersionLine> versionLine(std::string_view line) {
    LineReader r(line);
    if (!directive(r, "version") || !r.spaces()) return std::nullopt;
    const std::optional<std::string> number = r.digits();
    if (!number) return std::nullopt;
    r.skipSpace();
    return VersionLine{std::stoi(*number), r.word()};
}

// `#include "name"`, optionally followed by a // comment: the name.
std::optional<std::string> includeLine(std::string_view line) {
    LineReader r(line);
    if (!directive(r, "include") || !r.spaces() || !r.literal("\"")) return std::nullopt;
    std::optional<std::string> name = r.before('"');
    if (!name) return std::nullopt;
    r.skipSpace();
    if (!r.atEnd() && !r.literal("//")) return std::nullopt;
    return name;
}

// Any other line that starts `#include`.
bool anyIncludeLine(std::string_view line) {
    LineReader r(line);
    return directive(r, "include") && r.atWordEnd();
}

std::string absoluteNormal(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

// The key that identifies a file whatever path reached it ("a/../b.glsl", symlinks).
std::string identity(const std::string& path) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(path, ec);
    return ec ? absoluteNormal(path) : canonical.string();
}

std::optional<std::string> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// `dir` relative to `base` if dir lies inside base.
std::optional<fs::path> relativeInside(const fs::path& dir, const fs::path& base) {
    const fs::path rel = fs::path(absoluteNormal(dir)).lexically_relative(absoluteNormal(base));
    if (rel.empty() || *rel.begin() == "..") return std::nullopt;
    return rel;
}

// Where `#include "name"` in `includer` may live, best first. An includer inside the shader
// search path (overlays, then shaderRoot()) has a logical folder there, e.g. "lab02": its
// neighbours are looked up in that folder of every search directory, so an overlaid file
// still finds the project's helpers and a project file finds an overlaid helper.
std::vector<std::string> includeCandidates(const std::string& includer, const std::string& name) {
    if (fs::path(name).is_absolute()) return {name};
    const std::vector<std::string> searchPath = shaderSearchPath();
    const fs::path includerDir = fs::path(includer).parent_path();

    std::optional<fs::path> logicalDir;
    for (const std::string& dir : searchPath)
        if (!logicalDir) logicalDir = relativeInside(includerDir, dir);

    std::vector<std::string> candidates;
    auto add = [&](const fs::path& p) {
        const std::string c = absoluteNormal(p);
        if (std::find(candidates.begin(), candidates.end(), c) == candidates.end())
            candidates.push_back(c);
    };
    // A single-file override (the grader's) is the only candidate: a submission that lacks
    // the file must fail naming it, not fall back to the project's starter.
    if (logicalDir)
        if (auto file = shaderOverride((*logicalDir / name).generic_string())) return {absoluteNormal(*file)};
    if (auto file = shaderOverride(name)) return {absoluteNormal(*file)};
    if (logicalDir) {
        for (const std::string& dir : searchPath) add(fs::path(dir) / *logicalDir / name);
    } else {
        add(includerDir / name);
    }
    for (const std::string& dir : searchPath) add(fs::path(dir) / name);
    return candidates;
}

std::string folderList(const std::vector<std::string>& candidates) {
    std::string list;
    for (const std::string& c : candidates) {
        if (!list.empty()) list += ", ";
        list += displayPath(fs::path(c).parent_path().string());
    }
    return list;
}

class Preprocessor {
public:
    explicit Preprocessor(ShaderSource& out) : out_(out) {}

    void run(const std::string& stagePath) {
        out_.files.push_back(stagePath);
        if (!fs::is_regular_file(stagePath))
            throw ShaderError(displayPath(stagePath) + ": cannot open shader file");
        pasteFile(0);
    }

private:
    struct OpenFile {
        std::string identity;
        std::string path;
    };

    // Pastes out_.files[index] into out_.text, resolving its includes.
    void pasteFile(size_t index) {
        const std::string path = out_.files[index];
        const std::optional<std::string> text = readFile(path);
        if (!text) throw ShaderError(displayPath(path) + ": cannot open shader file");
        open_.push_back({identity(path), path});
        pasted_.insert(open_.back().identity);

        std::istringstream lines(*text);
        std::string line;
        for (int lineNo = 1; std::getline(lines, line); ++lineNo) {
            if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
            if (const std::optional<VersionLine> version = versionLine(line)) {
                acceptVersion(index, lineNo, *version);
                emit(line);
            } else if (const std::optional<std::string> name = includeLine(line)) {
                include(index, lineNo, *name);
            } else if (anyIncludeLine(line)) {
                throw errorAt(path, lineNo, "malformed #include: write #include \"file.glsl\"");
            } else {
                emit(line);
            }
        }
        open_.pop_back();
    }

    void acceptVersion(size_t index, int lineNo, const VersionLine& line) {
        const std::string& path = out_.files[index];
        if (index != 0)
            throw errorAt(path, lineNo, "#version belongs in the stage file (" +
                                            displayPath(out_.files[0]) +
                                            ") only; remove it from this included file");
        if (sawInclude_) throw errorAt(path, lineNo, "#version must come before any #include");
        nextLineIsL_ = line.version >= kFirstVersionWithNewLineRule || line.profile == "es";
    }

    void include(size_t includerIndex, int lineNo, const std::string& name) {
        sawInclude_ = true;
        const std::string includer = out_.files[includerIndex];
        refuseEscapingName(includer, lineNo, name);
        const std::vector<std::string> candidates = includeCandidates(includer, name);
        // A file this process may not look at (the grader's, to a jailed user) is not there either.
        const auto found = std::find_if(candidates.begin(), candidates.end(), [](const std::string& c) {
            std::error_code ec;
            return fs::is_regular_file(c, ec);
        });
        if (found == candidates.end()) {
            // Watched by hot reload: creating the file retries the build.
            out_.files.insert(out_.files.end(), candidates.begin(), candidates.end());
            throw errorAt(includer, lineNo,
                          "cannot include \"" + name + "\": no such file in " + folderList(candidates));
        }
        const std::string key = identity(*found);
        refuseOutsideRoots(includer, lineNo, name, key);
        const auto cycleStart = std::find_if(open_.begin(), open_.end(),
                                             [&](const OpenFile& f) { return f.identity == key; });
        if (cycleStart != open_.end()) {
            std::string chain;
            for (auto f = cycleStart; f != open_.end(); ++f) chain += displayPath(f->path) + " -> ";
            throw errorAt(includer, lineNo,
                          "cannot include \"" + name + "\": include cycle " + chain + displayPath(*found));
        }
        if (pasted_.count(key)) {
            emit("// #include \"" + name + "\" skipped: already included");  // keeps the line count
            return;
        }
        const size_t index = out_.files.size();
        out_.files.push_back(*found);
        emitLineDirective(1, index);
        pasteFile(index);
        emitLineDirective(lineNo + 1, includerIndex);
    }

    // With include roots (the grader's), a name is relative and stays below its folder.
    static void refuseEscapingName(const std::string& includer, int lineNo, const std::string& name) {
        if (!includeRoots().empty() && nameLeavesFolder(name))
            throw errorAt(includer, lineNo, "cannot include \"" + name + "\": name a file of your lab's folder or "
                                            "of the framework (e.g. \"common/shading_inputs.glsl\"), without an "
                                            "absolute path or \"..\"");
    }
    // ... and the file found (links followed) lies inside one of the roots.
    static void refuseOutsideRoots(const std::string& includer, int lineNo, const std::string& name,
                                   const std::string& canonical) {
        if (includeRoots().empty()) return;
        for (const std::string& root : includeRoots())
            if (relativeInside(canonical, root)) return;
        throw errorAt(includer, lineNo, "cannot include \"" + name + "\": that file is outside your files and the "
                                        "framework's shaders (a link out of them counts as outside)");
    }

    // Makes the driver number the next line `nextLine` of file `index`.
    void emitLineDirective(int nextLine, size_t index) {
        const long encoded = static_cast<long>(index) * kLinesPerFile + nextLine;
        const long argument = nextLineIsL_ ? encoded : encoded - 1;
        emit("#line " + std::to_string(argument) + " " + std::to_string(index));
    }

    void emit(const std::string& line) {
        out_.text += line;
        out_.text += '\n';
    }

    static ShaderError errorAt(const std::string& path, int lineNo, const std::string& message) {
        return ShaderError(displayPath(path) + ":" + std::to_string(lineNo) + ": " + message);
    }

    ShaderSource& out_;
    std::vector<OpenFile> open_;    // the include chain being pasted, for cycle detection
    std::set<std::string> pasted_;  // identities of files already pasted (once-only)
    bool sawInclude_ = false;
    bool nextLineIsL_ = kDefaultVersion >= kFirstVersionWithNewLineRule;
};

// A driver's log line: the file index, the line, the message; the severity where the message
// does not start with "error:"/"warning:" itself.
struct LogLine {
    std::string file, line, message, severity;
};

// Mesa: `0:12(5): error: ...`
std::optional<LogLine> mesaLine(std::string_view text) {
    LineReader r(text);
    auto file = r.digits();
    if (!file || !r.literal(":")) return std::nullopt;
    auto line = r.digits();
    if (!line || !r.literal("(") || !r.digits(std::string::npos) || !r.literal("): ")) return std::nullopt;
    return LogLine{*file, *line, r.rest(), ""};
}
// NVIDIA: `0(12) : error C0000: ...`
std::optional<LogLine> nvidiaLine(std::string_view text) {
    LineReader r(text);
    auto file = r.digits();
    if (!file || !r.literal("(")) return std::nullopt;
    auto line = r.digits();
    if (!line || !r.literal(") : ")) return std::nullopt;
    return LogLine{*file, *line, r.rest(), ""};
}
// AMD, Intel: `ERROR: 0:12: ...`
std::optional<LogLine> severityFirstLine(std::string_view text) {
    LineReader r(text);
    const std::string severity = r.literal("ERROR") ? "ERROR" : r.literal("WARNING") ? "WARNING" : "";
    if (severity.empty() || !r.literal(": ")) return std::nullopt;
    auto file = r.digits();
    if (!file || !r.literal(":")) return std::nullopt;
    auto line = r.digits();
    if (!line || !r.literal(":")) return std::nullopt;
    r.literal(" ");
    return LogLine{*file, *line, r.rest(), severity};
}

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::optional<std::string> mapLine(const std::string& text, const std::vector<std::string>& files) {
    for (auto parse : {mesaLine, nvidiaLine, severityFirstLine}) {
        const std::optional<LogLine> l = parse(text);
        if (!l) continue;
        size_t index = std::stoul(l->file);
        long lineNo = std::stol(l->line);
        if (lineNo > kLinesPerFile) {  // the file is in the line number, see kLinesPerFile
            index = static_cast<size_t>(lineNo / kLinesPerFile);
            lineNo %= kLinesPerFile;
        }
        if (index >= files.size()) return std::nullopt;
        const std::string message = l->severity.empty() ? l->message : lowercase(l->severity) + ": " + l->message;
        return displayPath(files[index]) + ":" + std::to_string(lineNo) + ": " + message;
    }
    return std::nullopt;
}

}  // namespace

void preprocessInto(const std::string& path, ShaderSource& out) {
    Preprocessor(out).run(absoluteNormal(resolveShaderPath(path)));
}

ShaderSource preprocess(const std::string& path) {
    ShaderSource source;
    preprocessInto(path, source);
    return source;
}

std::string mapLog(const std::string& driverLog, const std::vector<std::string>& files) {
    std::istringstream lines(driverLog);
    std::string line, mapped;
    while (std::getline(lines, line)) {
        line.erase(std::remove(line.begin(), line.end(), '\0'), line.end());
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
        if (line.empty()) continue;
        if (!mapped.empty()) mapped += '\n';
        mapped += mapLine(line, files).value_or(line);
    }
    return mapped;
}

std::string displayPath(const std::string& path) {
    const std::optional<fs::path> rel = relativeInside(path, sourceRoot());
    return rel ? rel->string() : path;
}

}  // namespace sandbox
