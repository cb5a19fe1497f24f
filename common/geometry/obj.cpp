#include "geometry/obj.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <tuple>
#include <vector>

#include <tiny_obj_loader.h>

#include "core/error.h"

namespace sandbox {

namespace {

constexpr size_t kMinFaceCorners = 3;
constexpr size_t kMaxFaceCorners = 255;  // tinyobjloader keeps a face's corner count in a byte
constexpr size_t kMaxCornerParts = 3;    // v/vt/vn
constexpr char kComment = '#';

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    size_t start = 0;
    for (size_t end; (end = text.find(separator, start)) != std::string_view::npos; start = end + 1) {
        parts.push_back(text.substr(start, end - start));
    }
    parts.push_back(text.substr(start));
    return parts;
}

// The line's whitespace-separated words, up to a comment. '\r' counts as space (CRLF files).
std::vector<std::string_view> words(std::string_view line) {
    line = line.substr(0, line.find(kComment));
    std::vector<std::string_view> result;
    const char* space = " \t\r";
    for (size_t start = line.find_first_not_of(space); start != std::string_view::npos;) {
        const size_t end = line.find_first_of(space, start);
        result.push_back(line.substr(start, end - start));
        start = line.find_first_not_of(space, end);
    }
    return result;
}

// A finite decimal number, read the same in every locale.
std::optional<double> parseNumber(std::string_view text) {
    // from_chars takes no leading '+'; OBJ writers sometimes do.
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (!text.empty() && text.front() == '-') return std::nullopt;
    }
    double value = 0.0;
#if defined(__cpp_lib_to_chars)
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
#else
    // A C++ library without from_chars for double (libc++ before 20): a stream in the
    // classic locale, which must read the whole text.
    std::istringstream in{std::string(text)};
    in.imbue(std::locale::classic());
    in >> value;
    if (in.fail() || !in.eof() || !std::isfinite(value)) return std::nullopt;
#endif
    return value;
}

// Checks an OBJ text line by line before tinyobjloader reads it: tinyobjloader reads a bad
// number as 0, skips short faces and reports bad indices without their line, so this pass is
// what gives a student "file:line: what is wrong". It throws on the first bad line.
class ObjChecker {
public:
    explicit ObjChecker(std::string path) : path_(std::move(path)) {}

    void checkLine(std::string_view line) {
        ++line_;
        const std::vector<std::string_view> tokens = words(line);
        if (tokens.empty()) return;
        const std::string_view keyword = tokens[0];
        if (keyword == "v") {
            numbers(tokens, 3, 6, "x y z, then optionally w or r g b");
            ++positions_;
        } else if (keyword == "vt") {
            numbers(tokens, 1, 3, "u, then optionally v and w");
            ++uvs_;
        } else if (keyword == "vn") {
            const std::vector<double> n = numbers(tokens, 3, 3, "x y z");
            if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0) fail("the normal has zero length");
            ++normals_;
        } else if (keyword == "f") {
            checkFace(tokens);
        }
        // Every other statement (o, g, s, usemtl, mtllib, l, ...) does not change the mesh.
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw FileError(path_ + ":" + std::to_string(line_) + ": " + message);
    }

    std::vector<double> numbers(const std::vector<std::string_view>& tokens, size_t minimum, size_t maximum,
                                const char* expected) const {
        const size_t count = tokens.size() - 1;
        if (count < minimum || count > maximum) {
            fail("'" + std::string(tokens[0]) + "' expects " + expected + ", got " + std::to_string(count) +
                 " value(s)");
        }
        std::vector<double> values;
        for (size_t i = 1; i < tokens.size(); ++i) {
            const std::optional<double> value = parseNumber(tokens[i]);
            if (!value) fail("'" + std::string(tokens[i]) + "' is not a number");
            values.push_back(*value);
        }
        return values;
    }

    void checkFace(const std::vector<std::string_view>& tokens) {
        const size_t corners = tokens.size() - 1;
        if (corners < kMinFaceCorners) {
            fail("a face needs at least " + std::to_string(kMinFaceCorners) + " vertices, got " +
                 std::to_string(corners));
        }
        if (corners > kMaxFaceCorners) {
            fail("a face may have at most " + std::to_string(kMaxFaceCorners) + " vertices, got " +
                 std::to_string(corners));
        }
        for (size_t i = 1; i < tokens.size(); ++i) checkCorner(tokens[i]);
    }

    // A corner is v, v/vt, v//vn or v/vt/vn; every corner of the file must use the same layout,
    // so that the mesh either has an attribute for every vertex or for none.
    void checkCorner(std::string_view corner) {
        const std::vector<std::string_view> parts = split(corner, '/');
        const bool hasUv = parts.size() >= 2 && !parts[1].empty();
        const bool hasNormal = parts.size() == kMaxCornerParts;
        const bool wellFormed = parts.size() <= kMaxCornerParts && !parts[0].empty() &&
                                (parts.size() != 2 || hasUv) && (!hasNormal || !parts[2].empty());
        if (!wellFormed) fail("'" + std::string(corner) + "' is not a face corner (v, v/vt, v//vn or v/vt/vn)");
        checkIndex(parts[0], positions_, "position");
        if (hasUv) checkIndex(parts[1], uvs_, "texture coordinate");
        if (hasNormal) checkIndex(parts[2], normals_, "normal");

        const std::string layout = hasUv ? (hasNormal ? "v/vt/vn" : "v/vt") : (hasNormal ? "v//vn" : "v");
        if (layout_.empty()) {
            layout_ = layout;
            layoutLine_ = line_;
        } else if (layout != layout_) {
            fail("face corner '" + std::string(corner) + "' is " + layout + " but line " + std::to_string(layoutLine_) +
                 " uses " + layout_ + "; all faces must use the same layout");
        }
    }

    // OBJ indices count from 1; negative ones count back from the last element defined so far.
    void checkIndex(std::string_view text, size_t defined, const std::string& what) const {
        long long index = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, index);
        if (error != std::errc() || stop != end) fail("'" + std::string(text) + "' is not a " + what + " index");
        if (index == 0) fail(what + " index 0 is invalid (OBJ counts from 1)");
        const auto count = static_cast<long long>(defined);
        if (index > count || index < -count) {
            fail(what + " index " + std::string(text) + " is out of range: " + std::to_string(defined) +
                 " defined before this line");
        }
    }

    std::string path_;
    size_t line_ = 0;
    size_t positions_ = 0, uvs_ = 0, normals_ = 0;  // defined so far
    std::string layout_;                            // the first corner's layout, e.g. "v/vt/vn"
    size_t layoutLine_ = 0;
};

std::string readFile(const std::string& path) {
    std::error_code ignored;
    std::ifstream in(path, std::ios::binary);
    if (!std::filesystem::is_regular_file(path, ignored) || !in) throw FileError(path + ": cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Turns tinyobjloader's per-corner index triples into one vertex per distinct triple and
// its polygons into a triangle fan each.
MeshData buildMesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes) {
    MeshData mesh;
    std::map<std::tuple<int, int, int>, uint32_t> vertexOf;
    const auto vertexFor = [&](const tinyobj::index_t& corner) {
        const auto [it, isNew] = vertexOf.try_emplace(
            {corner.vertex_index, corner.texcoord_index, corner.normal_index},
            static_cast<uint32_t>(mesh.positions.size()));
        if (isNew) {
            const auto at = [](const std::vector<tinyobj::real_t>& values, int index, int components) {
                return &values[size_t(index) * components];
            };
            const tinyobj::real_t* p = at(attrib.vertices, corner.vertex_index, 3);
            mesh.positions.push_back(glm::vec3(p[0], p[1], p[2]));
            if (corner.texcoord_index >= 0) {
                const tinyobj::real_t* t = at(attrib.texcoords, corner.texcoord_index, 2);
                mesh.uvs.push_back(glm::vec2(t[0], t[1]));
            }
            if (corner.normal_index >= 0) {
                const tinyobj::real_t* n = at(attrib.normals, corner.normal_index, 3);
                mesh.normals.push_back(glm::normalize(glm::vec3(n[0], n[1], n[2])));
            }
        }
        return it->second;
    };
    for (const tinyobj::shape_t& shape : shapes) {
        const std::vector<tinyobj::index_t>& corners = shape.mesh.indices;
        size_t first = 0;
        for (const unsigned char count : shape.mesh.num_face_vertices) {
            // A fan around the first corner keeps the polygon's winding.
            for (size_t k = 1; k + 1 < count; ++k) {
                for (size_t corner : {first, first + k, first + k + 1}) mesh.indices.push_back(vertexFor(corners[corner]));
            }
            first += count;
        }
    }
    return mesh;
}

}  // namespace

MeshData loadObj(const std::string& path) {
    const std::string text = readFile(path);

    ObjChecker checker(path);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) checker.checkLine(line);

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings, errors;
    std::istringstream stream(text);
    // No material reader: mtllib lines are ignored. We triangulate ourselves (see buildMesh).
    const bool triangulate = false;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &stream, nullptr, triangulate)) {
        throw FileError(path + ": " + errors);
    }

    MeshData mesh = buildMesh(attrib, shapes);
    if (mesh.indices.empty()) throw FileError(path + ": contains no faces");
    return mesh;
}

}  // namespace sandbox
