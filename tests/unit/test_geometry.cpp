// Tests of the mesh generators, computeTangents and the OBJ loader (common/geometry).
// Expected counts come from each construction's own formula (documented in mesh.h), written
// out here independently of the code that builds the meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "geometry/mesh.h"
#include "geometry/obj.h"
#include "temp_dir.h"

namespace {

using sandbox::MeshData;
using sandbox::testing::TempDir;

constexpr float kUnitTolerance = 1e-5f;     // unit normals, sphere radii
constexpr float kTangentTolerance = 1e-4f;  // unit tangents, tangent . normal
constexpr float kUvTolerance = 1e-6f;       // uv spans of a triangle
constexpr float kRoundTripTolerance = 1e-5f;

bool isFinite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

glm::vec3 faceNormal(const MeshData& mesh, size_t triangle) {
    const glm::vec3& p0 = mesh.positions[mesh.indices[3 * triangle]];
    const glm::vec3& p1 = mesh.positions[mesh.indices[3 * triangle + 1]];
    const glm::vec3& p2 = mesh.positions[mesh.indices[3 * triangle + 2]];
    return glm::cross(p1 - p0, p2 - p0);
}

// What every generated mesh promises: the counts, a full set of attributes, no NaN, unit
// outward-facing frames, uvs in [0,1], indices in range and counter-clockwise triangles (the
// edges' cross product agrees with the vertex normals).
// Tangents: a unit frame per vertex, or none at all where `tangents` is Tangents::None.
enum class Tangents { Frame, None };
void expectWellFormed(const MeshData& mesh, size_t vertices, size_t triangles, Tangents tangents = Tangents::Frame) {
    ASSERT_EQ(mesh.vertexCount(), vertices);
    ASSERT_EQ(mesh.triangleCount(), triangles);
    ASSERT_EQ(mesh.indices.size(), 3 * triangles);
    ASSERT_EQ(mesh.normals.size(), vertices);
    ASSERT_EQ(mesh.uvs.size(), vertices);
    ASSERT_EQ(mesh.tangents.size(), tangents == Tangents::Frame ? vertices : 0);
    for (size_t i = 0; i < vertices; ++i) {
        SCOPED_TRACE("vertex " + std::to_string(i));
        const glm::vec3& n = mesh.normals[i];
        const glm::vec2& uv = mesh.uvs[i];
        ASSERT_TRUE(isFinite(glm::vec4(mesh.positions[i], 0)) && isFinite(glm::vec4(n, 0)) &&
                    isFinite(glm::vec4(uv, 0, 0)));
        ASSERT_NEAR(glm::length(n), 1.0f, kUnitTolerance);
        if (tangents == Tangents::Frame) {
            const glm::vec4& t = mesh.tangents[i];
            ASSERT_TRUE(isFinite(t));
            ASSERT_NEAR(glm::length(glm::vec3(t)), 1.0f, kTangentTolerance);
            ASSERT_NEAR(glm::dot(glm::vec3(t), n), 0.0f, kTangentTolerance);
            ASSERT_EQ(std::abs(t.w), 1.0f);
        }
        ASSERT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1) << uv.x << ", " << uv.y;
    }
    for (uint32_t index : mesh.indices) ASSERT_LT(index, vertices);
    for (size_t f = 0; f < triangles; ++f) {
        SCOPED_TRACE("triangle " + std::to_string(f));
        const glm::vec3 normal = faceNormal(mesh, f);
        ASSERT_GT(glm::length(normal), 0.0f);
        for (int k = 0; k < 3; ++k) ASSERT_GT(glm::dot(normal, mesh.normals[mesh.indices[3 * f + k]]), 0.0f);
    }
}

// No triangle spans more than one grid cell in uv: catches uvs that wrap around a seam.
void expectUvSpanAtMost(const MeshData& mesh, float maxU, float maxV) {
    for (size_t f = 0; f < mesh.triangleCount(); ++f) {
        glm::vec2 lo(1), hi(0);
        for (int k = 0; k < 3; ++k) {
            lo = glm::min(lo, mesh.uvs[mesh.indices[3 * f + k]]);
            hi = glm::max(hi, mesh.uvs[mesh.indices[3 * f + k]]);
        }
        ASSERT_LE(hi.x - lo.x, maxU + kUvTolerance) << "triangle " << f;
        ASSERT_LE(hi.y - lo.y, maxV + kUvTolerance) << "triangle " << f;
    }
}

// Every position lies at `radius` from the origin, and its normal points away from it.
void expectOnSphere(const MeshData& mesh, float radius) {
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
        ASSERT_NEAR(glm::length(mesh.positions[i]), radius, kUnitTolerance * radius) << "vertex " << i;
        ASSERT_GT(glm::dot(mesh.normals[i], mesh.positions[i]), 0.0f) << "vertex " << i;
    }
}

void expectInvalidArgument(const std::function<void()>& make, const std::string& name, const std::string& value) {
    try {
        make();
        FAIL() << "no exception for " << name << " = " << value;
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(name), std::string::npos) << message;
        EXPECT_NE(message.find(value), std::string::npos) << message;
    }
}

// ---- UV sphere ---------------------------------------------------------------------------

struct Grid {
    int columns, rows;
};
void PrintTo(const Grid& g, std::ostream* out) { *out << g.columns << "x" << g.rows; }

class GeometryUVSphere : public ::testing::TestWithParam<Grid> {};

TEST_P(GeometryUVSphere, IsWellFormedOnTheSphere) {
    const auto [segments, rings] = GetParam();
    const float radius = 1.5f;
    const MeshData mesh = sandbox::makeUVSphere(radius, segments, rings);
    // Inner rings: segments + 1 vertices (the seam doubled); each pole: one per segment.
    const size_t vertices = size_t(segments + 1) * (rings - 1) + 2 * size_t(segments);
    // Two triangles per cell, except one per cell in the two pole rings.
    const size_t triangles = 2 * size_t(segments) * (rings - 1);
    expectWellFormed(mesh, vertices, triangles);
    expectOnSphere(mesh, radius);
    expectUvSpanAtMost(mesh, 1.0f / segments, 1.0f / rings);
}

INSTANTIATE_TEST_SUITE_P(Tessellations, GeometryUVSphere,
                         ::testing::Values(Grid{3, 2}, Grid{4, 3}, Grid{7, 5}, Grid{32, 16}, Grid{64, 3}));

TEST(GeometryUVSphereParams, InvalidParametersThrow) {
    expectInvalidArgument([] { sandbox::makeUVSphere(1, 2, 4); }, "segments", "2");
    expectInvalidArgument([] { sandbox::makeUVSphere(1, 8, 1); }, "rings", "1");
    expectInvalidArgument([] { sandbox::makeUVSphere(-1, 8, 4); }, "radius", "-1");
    expectInvalidArgument([] { sandbox::makeUVSphere(0, 8, 4); }, "radius", "0");
    expectInvalidArgument([] { sandbox::makeUVSphere(NAN, 8, 4); }, "radius", "nan");
    // Too many vertices for 32-bit indices is refused before anything is allocated.
    expectInvalidArgument([] { sandbox::makeUVSphere(1, 1 << 20, 1 << 20); }, "makeUVSphere", "vertices");
}

// ---- icosphere ---------------------------------------------------------------------------

class GeometryIcosphere : public ::testing::TestWithParam<int> {};

TEST_P(GeometryIcosphere, IsWellFormedOnTheSphere) {
    const int n = GetParam();
    const float radius = 2.0f;
    const MeshData mesh = sandbox::makeIcosphere(radius, n);
    // The icosahedron's net has 22 vertices, 20 triangles and 22 boundary edges; each
    // subdivision quadruples the triangles and doubles the boundary edges, and the net stays a
    // disc, so V - E + F = 1 with 3F = 2E - B gives V = 1 + (F + B) / 2.
    const size_t triangles = 20 * (size_t(1) << (2 * n));
    const size_t boundaryEdges = 22 * (size_t(1) << n);
    const size_t vertices = 1 + (triangles + boundaryEdges) / 2;
    expectWellFormed(mesh, vertices, triangles, Tangents::None);
    expectOnSphere(mesh, radius);
    // A net triangle spans one column (1/5.5) and one row (1/3) of uv; subdivision halves that.
    const float shrink = float(1 << n);
    expectUvSpanAtMost(mesh, 1.0f / 5.5f / shrink, 1.0f / 3.0f / shrink);
}

INSTANTIATE_TEST_SUITE_P(Subdivisions, GeometryIcosphere, ::testing::Values(0, 1, 2, 3, 5));

TEST(GeometryIcosphereParams, InvalidParametersThrow) {
    expectInvalidArgument([] { sandbox::makeIcosphere(1, -1); }, "subdivisions", "-1");
    expectInvalidArgument([] { sandbox::makeIcosphere(1, 15); }, "subdivisions", "15");
    expectInvalidArgument([] { sandbox::makeIcosphere(-2, 1); }, "radius", "-2");
}

// ---- cube --------------------------------------------------------------------------------

class GeometryCube : public ::testing::TestWithParam<float> {};

TEST_P(GeometryCube, HasHardFaces) {
    const float size = GetParam();
    const float half = size / 2;
    const MeshData mesh = sandbox::makeCube(size);
    expectWellFormed(mesh, 24, 12);
    std::map<std::tuple<float, float, float>, int> copies;
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const glm::vec3& n = mesh.normals[i];
        // The normal is one of the six axis directions and the vertex lies on that face.
        EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "vertex " << i;
        EXPECT_FLOAT_EQ(glm::dot(n, p), half) << "vertex " << i;
        for (int axis = 0; axis < 3; ++axis) EXPECT_FLOAT_EQ(std::abs(p[axis]), half) << "vertex " << i;
        ++copies[{p.x, p.y, p.z}];
    }
    // 8 corners, each shared by 3 faces with its own normal.
    EXPECT_EQ(copies.size(), 8u);
    for (const auto& [corner, count] : copies) EXPECT_EQ(count, 3);
}

INSTANTIATE_TEST_SUITE_P(Sizes, GeometryCube, ::testing::Values(1.0f, 2.5f, 0.01f));

TEST(GeometryCubeParams, InvalidParametersThrow) {
    expectInvalidArgument([] { sandbox::makeCube(-1); }, "size", "-1");
    expectInvalidArgument([] { sandbox::makeCube(INFINITY); }, "size", "inf");
}

// ---- plane -------------------------------------------------------------------------------

class GeometryPlane : public ::testing::TestWithParam<Grid> {};

TEST_P(GeometryPlane, LiesInYZeroFacingUp) {
    const auto [divisionsX, divisionsZ] = GetParam();
    const float width = 3.0f, depth = 2.0f;
    const MeshData mesh = sandbox::makePlane(width, depth, divisionsX, divisionsZ);
    expectWellFormed(mesh, size_t(divisionsX + 1) * (divisionsZ + 1), 2 * size_t(divisionsX) * divisionsZ);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
        EXPECT_EQ(mesh.normals[i], glm::vec3(0, 1, 0));
        lo = glm::min(lo, mesh.positions[i]);
        hi = glm::max(hi, mesh.positions[i]);
    }
    EXPECT_EQ(lo, glm::vec3(-width / 2, 0, -depth / 2));
    EXPECT_EQ(hi, glm::vec3(width / 2, 0, depth / 2));
    expectUvSpanAtMost(mesh, 1.0f / divisionsX, 1.0f / divisionsZ);
}

INSTANTIATE_TEST_SUITE_P(Tessellations, GeometryPlane,
                         ::testing::Values(Grid{1, 1}, Grid{2, 3}, Grid{10, 1}, Grid{16, 16}));

TEST(GeometryPlaneParams, InvalidParametersThrow) {
    expectInvalidArgument([] { sandbox::makePlane(0, 1, 1, 1); }, "width", "0");
    expectInvalidArgument([] { sandbox::makePlane(1, -3, 1, 1); }, "depth", "-3");
    expectInvalidArgument([] { sandbox::makePlane(1, 1, 0, 1); }, "divisionsX", "0");
    expectInvalidArgument([] { sandbox::makePlane(1, 1, 1, -4); }, "divisionsZ", "-4");
}

// ---- torus -------------------------------------------------------------------------------

class GeometryTorus : public ::testing::TestWithParam<Grid> {};

TEST_P(GeometryTorus, IsWellFormedAroundItsTube) {
    const auto [majorSegments, minorSegments] = GetParam();
    const float major = 1.0f, minor = 0.3f;
    const MeshData mesh = sandbox::makeTorus(major, minor, majorSegments, minorSegments);
    expectWellFormed(mesh, size_t(majorSegments + 1) * (minorSegments + 1),
                     2 * size_t(majorSegments) * minorSegments);
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        // The nearest point of the tube's centre circle.
        const glm::vec3 centre = major * glm::normalize(glm::vec3(p.x, 0, p.z));
        EXPECT_NEAR(glm::length(p - centre), minor, kUnitTolerance) << "vertex " << i;
        EXPECT_GT(glm::dot(mesh.normals[i], p - centre), 0.0f) << "vertex " << i;
    }
    expectUvSpanAtMost(mesh, 1.0f / majorSegments, 1.0f / minorSegments);
}

INSTANTIATE_TEST_SUITE_P(Tessellations, GeometryTorus,
                         ::testing::Values(Grid{3, 3}, Grid{4, 7}, Grid{48, 24}));

TEST(GeometryTorusParams, InvalidParametersThrow) {
    expectInvalidArgument([] { sandbox::makeTorus(1, 0.5f, 2, 8); }, "majorSegments", "2");
    expectInvalidArgument([] { sandbox::makeTorus(1, 0.5f, 8, 2); }, "minorSegments", "2");
    expectInvalidArgument([] { sandbox::makeTorus(1, -0.5f, 8, 8); }, "minorRadius", "-0.5");
    expectInvalidArgument([] { sandbox::makeTorus(0.5f, 1, 8, 8); }, "majorRadius", "0.5");
}

// ---- closed surfaces ----------------------------------------------------------------------

// Every edge, by its end points' positions (seams and poles repeat a position), is used by
// exactly two triangles, once in each direction: a closed surface with consistent winding,
// whose back faces a camera outside never sees.
bool isClosed(const MeshData& mesh) {
    constexpr float kPositionGrid = 1e4f;  // positions equal to 1e-4 are one point
    std::map<std::tuple<long, long, long>, int> points;
    std::vector<int> point(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 q = glm::round(mesh.positions[i] * kPositionGrid);
        point[i] = points.emplace(std::tuple<long, long, long>(long(q.x), long(q.y), long(q.z)), int(points.size()))
                       .first->second;
    }
    std::map<std::pair<int, int>, int> directed;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const int a = point[mesh.indices[t + k]], b = point[mesh.indices[t + (k + 1) % 3]];
            if (a != b) ++directed[{a, b}];  // a pole's degenerate edge joins copies of one point
        }
    for (const auto& [edge, count] : directed) {
        const auto back = directed.find({edge.second, edge.first});
        if (count != 1 || back == directed.end() || back->second != 1) return false;
    }
    return true;
}

TEST(GeometryClosed, SolidsAreClosedAndSaySo) {
    for (const MeshData& solid : {sandbox::makeUVSphere(1, 16, 8), sandbox::makeIcosphere(1, 2), sandbox::makeCube(1),
                                  sandbox::makeTorus(1, 0.4f, 16, 8)}) {
        EXPECT_TRUE(solid.closed);
        EXPECT_TRUE(isClosed(solid));
    }
}

TEST(GeometryClosed, APlaneIsNot) {
    const MeshData plane = sandbox::makePlane(1, 1, 2, 2);
    EXPECT_FALSE(plane.closed);
    EXPECT_FALSE(isClosed(plane));
}

// ---- validateMesh ------------------------------------------------------------------------

TEST(GeometryValidate, RejectsInconsistentMeshes) {
    EXPECT_NO_THROW(sandbox::validateMesh(sandbox::makeCube(1)));
    MeshData shortNormals = sandbox::makeCube(1);
    shortNormals.normals.pop_back();
    EXPECT_THROW(sandbox::validateMesh(shortNormals), std::invalid_argument);
    MeshData badIndex = sandbox::makeCube(1);
    badIndex.indices.back() = 24;
    EXPECT_THROW(sandbox::validateMesh(badIndex), std::invalid_argument);
    MeshData partialTriangle = sandbox::makeCube(1);
    partialTriangle.indices.pop_back();
    EXPECT_THROW(sandbox::validateMesh(partialTriangle), std::invalid_argument);
}

// ---- OBJ ---------------------------------------------------------------------------------

std::string dataPath(const std::string& name) { return std::string(SANDBOX_TEST_DATA) + "/" + name; }

// A minimal OBJ writer: every vertex gets v, vt and vn lines with the same number.
std::string toObj(const MeshData& mesh) {
    std::ostringstream out;
    out.precision(9);  // enough digits to give back the same float
    for (const glm::vec3& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::vec2& t : mesh.uvs) out << "vt " << t.x << ' ' << t.y << '\n';
    for (const glm::vec3& n : mesh.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
        out << 'f';
        for (size_t k = 0; k < 3; ++k) {
            const uint32_t number = mesh.indices[i + k] + 1;  // OBJ counts from 1
            out << ' ' << number << '/' << number << '/' << number;
        }
        out << '\n';
    }
    return out.str();
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// Triangles wind counter-clockwise seen from outside a shape around the origin.
void expectWoundOutward(const MeshData& mesh) {
    for (size_t f = 0; f < mesh.triangleCount(); ++f) {
        const glm::vec3 centroid = (mesh.positions[mesh.indices[3 * f]] + mesh.positions[mesh.indices[3 * f + 1]] +
                                    mesh.positions[mesh.indices[3 * f + 2]]) / 3.0f;
        EXPECT_GT(glm::dot(faceNormal(mesh, f), centroid), 0.0f) << "triangle " << f;
    }
}

TEST(ObjLoader, LoadsTheTetrahedronAsWritten) {
    const MeshData mesh = sandbox::loadObj(dataPath("tetra.obj"));
    // 4 faces of 3 corners; the distinct v/vt/vn triples in tetra.obj are
    // 1/1/1 2/2/2 3/3/3 4/2/4 2/3/2 3/2/3 4/3/4 2/1/2.
    ASSERT_EQ(mesh.vertexCount(), 8u);
    ASSERT_EQ(mesh.triangleCount(), 4u);
    ASSERT_EQ(mesh.normals.size(), 8u);
    ASSERT_EQ(mesh.uvs.size(), 8u);
    EXPECT_TRUE(mesh.tangents.empty());  // lab 07's to compute
    // The first face, "f 1/1/1 2/2/2 3/3/3", gives the first three vertices.
    EXPECT_EQ(mesh.positions[0], glm::vec3(1, 1, 1));
    EXPECT_EQ(mesh.positions[1], glm::vec3(1, -1, -1));
    EXPECT_EQ(mesh.positions[2], glm::vec3(-1, 1, -1));
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0, 0));
    EXPECT_EQ(mesh.uvs[1], glm::vec2(1, 0));
    EXPECT_EQ(mesh.uvs[2], glm::vec2(0.5f, 1));
    // "vn 1 1 1" is normalised.
    expectNear(mesh.normals[0], glm::vec3(1 / std::sqrt(3.0f)), kUnitTolerance);
    EXPECT_EQ((std::vector<uint32_t>{mesh.indices.begin(), mesh.indices.begin() + 3}), (std::vector<uint32_t>{0, 1, 2}));
    expectWoundOutward(mesh);
}

TEST(ObjLoader, TriangulatesQuadsAndLeavesMissingAttributesEmpty) {
    const MeshData mesh = sandbox::loadObj(dataPath("quad_cube.obj"));
    EXPECT_EQ(mesh.vertexCount(), 8u);
    EXPECT_EQ(mesh.triangleCount(), 12u);  // 6 quads
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.uvs.empty());
    EXPECT_TRUE(mesh.tangents.empty());
    expectWoundOutward(mesh);
}

TEST(ObjLoader, RoundTripsAGeneratedSphere) {
    const MeshData sphere = sandbox::makeUVSphere(1.25f, 12, 7);
    const TempDir folder;
    const MeshData loaded = sandbox::loadObj(folder.write("geometry_round_trip.obj", toObj(sphere)));
    ASSERT_EQ(loaded.vertexCount(), sphere.vertexCount());
    ASSERT_EQ(loaded.triangleCount(), sphere.triangleCount());
    ASSERT_EQ(loaded.normals.size(), loaded.vertexCount());
    ASSERT_EQ(loaded.uvs.size(), loaded.vertexCount());
    // The loader numbers vertices in order of first use, so compare corner by corner.
    for (size_t i = 0; i < sphere.indices.size(); ++i) {
        SCOPED_TRACE("corner " + std::to_string(i));
        const uint32_t a = sphere.indices[i], b = loaded.indices[i];
        expectNear(loaded.positions[b], sphere.positions[a], kRoundTripTolerance);
        expectNear(loaded.normals[b], sphere.normals[a], kRoundTripTolerance);
        EXPECT_NEAR(loaded.uvs[b].x, sphere.uvs[a].x, kRoundTripTolerance);
        EXPECT_NEAR(loaded.uvs[b].y, sphere.uvs[a].y, kRoundTripTolerance);
    }
}

TEST(ObjLoader, AcceptsNegativeIndicesAndCrlf) {
    const TempDir folder;
    const std::string path = folder.write("geometry_relative.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf -3 -2 -1\r\n");
    const MeshData mesh = sandbox::loadObj(path);
    EXPECT_EQ(mesh.vertexCount(), 3u);
    EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0));
}

TEST(ObjLoader, MissingFileNamesThePath) {
    const std::string path = dataPath("does_not_exist.obj");
    try {
        sandbox::loadObj(path);
        FAIL() << "no exception";
    } catch (const sandbox::FileError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": cannot open file");
    }
}

TEST(ObjLoader, FileWithoutFacesIsAnError) {
    const TempDir folder;
    const std::string path = folder.write("geometry_no_faces.obj", "v 0 0 0\nv 1 0 0\n");
    EXPECT_THROW(sandbox::loadObj(path), sandbox::FileError);
}

// A malformed file throws FileError "PATH:LINE: message" for the first bad line.
struct Malformed {
    std::string name;  // a file in tests/data, or one written from `text`
    std::string text;
    int line;
    std::string fragment;  // part of the message
};
void PrintTo(const Malformed& m, std::ostream* out) { *out << m.name; }

class ObjMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(ObjMalformed, NamesFileAndLine) {
    const Malformed& bad = GetParam();
    const TempDir folder;
    const std::string path = bad.text.empty() ? dataPath(bad.name) : folder.write(bad.name, bad.text);
    try {
        sandbox::loadObj(path);
        FAIL() << "no exception";
    } catch (const sandbox::FileError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ":" + std::to_string(bad.line) + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(bad.fragment), std::string::npos) << message;
    }
}

const std::string kTriangleVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

INSTANTIATE_TEST_SUITE_P(
    Files, ObjMalformed,
    ::testing::Values(Malformed{"bad_index.obj", "", 7, "out of range"},
                      Malformed{"bad_number.obj", "", 4, "'one' is not a number"},
                      Malformed{"short_face.obj", "", 6, "at least 3 vertices"},
                      Malformed{"geometry_zero_index.obj", kTriangleVertices + "f 0 1 2\n", 4, "index 0"},
                      Malformed{"geometry_bad_uv.obj", kTriangleVertices + "vt 0 0\nf 1/1 2/2 3/1\n", 5,
                                "texture coordinate index 2"},
                      Malformed{"geometry_mixed.obj", kTriangleVertices + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 3\n",
                                6, "same layout"},
                      Malformed{"geometry_few_coords.obj", "v 0 0\n", 1, "got 2"},
                      Malformed{"geometry_trailing_junk.obj", "v 0 0 0.5x\n", 1, "'0.5x'"},
                      Malformed{"geometry_bad_corner.obj", kTriangleVertices + "f 1/ 2 3\n", 4, "'1/'"},
                      Malformed{"geometry_zero_normal.obj", "vn 0 0 0\n", 1, "zero length"}),
    [](const ::testing::TestParamInfo<Malformed>& info) {
        const std::string& name = info.param.name;
        std::string id = name.substr(0, name.find('.'));
        return id;
    });

}  // namespace
