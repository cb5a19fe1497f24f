// Lab 04 — 着色频率 Shading frequencies, the GLSL part's hidden graded tests: flat_shading.glsl,
// gouraud_shading.glsl and phong_shading.glsl (51 of the GLSL part's 60 points; the view
// comparisons, 9, are public: public/lab04_shading_frequency.cpp; the C++ part,
// computeVertexNormals, is lab04_vertex_normals.cpp, 40). faceNormal, interpolatedNormal and the
// three shading functions run on the GPU against the oracle (blinn_phong_oracle.h). The renders
// are checked against the lecture's claims pixel by pixel: every triangle of the scene (scene.h)
// is ray-cast here, so each probe pixel knows its triangle, its barycentric weights and its world
// position. Flat shading is one colour per triangle; Gouraud shading the barycentric blend of
// the vertices' colours; Phong shading blinnPhong at every pixel with the interpolated,
// re-normalised normal; on one large triangle Gouraud misses the highlight that Phong shows.
// The in-process lab uses the reference computeVertexNormals, so none of these tests depends
// on the student's C++.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/glm.hpp>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "04_shading_frequency/scene.h"
#include "blinn_phong_oracle.h"
#include "function_check.h"
#include "graded_support.h"
#include "geometry/mesh.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab04_views.h"
#include "registry.h"
#include "scene/camera_uniforms.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace {

using namespace grading;
using namespace lab04;
namespace sc = sandbox::scene;
namespace sf = shading_frequency;
using sandbox::Image;

// ---------------------------------------------------------------- generated inputs

constexpr unsigned kSeed = 404;
constexpr int kFunctionCases = 1216;  // 19 rows of the harness's 64
constexpr int kSurfaces = 64;         // materials, lights' intensities and Ia: a palette (see ShadingCase)
constexpr float kZeroChannelChance = 0.25f;
constexpr float kMaxAmbientLight = 1.5f;
constexpr float kMinExponent = 1.0f, kMaxExponent = 500.0f;
constexpr float kMinIntensity = 0.1f, kMaxIntensity = 1000.0f;
constexpr float kNearCoordinate = 5.0f, kFarCoordinate = 500.0f;  // shading points
constexpr float kFarChance = 0.25f;
constexpr float kMinLightDistance = 0.3f, kMaxLightDistance = 100.0f;  // r² up to 1e4
constexpr float kMinEyeDistance = 0.5f, kMaxEyeDistance = 50.0f;
constexpr float kGrazing = 1e-3f;                                // n · l at grazing incidence
constexpr float kHighlightSpread = 0.05f;                        // how far v strays from the mirror direction
constexpr float kMinDerivative = 1e-3f, kMaxDerivative = 10.0f;  // |dp/dx|, |dp/dy|: world units per pixel
constexpr float kMinPlaneAngle = 0.15f;                          // radians between dPdx and dPdy (and from π)
constexpr float kMaxNormalSpread = 1.4f;  // radians between a face's vertex normals and its middle
constexpr float kScaledChance = 0.25f;    // normals lengthened or shortened by a scaled model
constexpr float kMinScale = 0.2f, kMaxScale = 5.0f;
constexpr float kMinInterpolatedLength = 1e-2f;
constexpr int kZeroNormalCases = 32;  // interpolatedNormal(vec3(0.0))
constexpr int kDyadicSteps = 16;      // degenerate derivatives: components k/8, products exact
constexpr float kDyadicUnit = 0.125f;
constexpr int kMaxDyadicShift = 3;  // ... and dPdy = ±2^j dPdx, |j| <= 3
constexpr int kDegenerateCases = 64;
// pow() amplifies the float error of n·h p times (p up to 500), and these normals are computed
// (a cross product, a normalisation) before n·h: a correct solution may differ by ~1e-6 in
// n·h, so Ls by ~5e-4 relative.
constexpr float kShadingTolerance = 5e-4f;

constexpr float kPi = 3.14159265f;

class Random {
public:
    explicit Random(unsigned seed) : engine_(seed) {}
    float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine_); }
    float logUniform(float lo, float hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
    glm::vec3 unit() {  // uniform on the unit sphere
        const float z = uniform(-1.0f, 1.0f), phi = uniform(0.0f, 2.0f * kPi), s = std::sqrt(1.0f - z * z);
        return {s * std::cos(phi), s * std::sin(phi), z};
    }
    glm::vec3 perpendicular(const glm::vec3& n) {  // a unit vector perpendicular to the unit n
        glm::vec3 t = glm::cross(n, unit());
        while (glm::length(t) < 0.1f) t = glm::cross(n, unit());
        return glm::normalize(t);
    }
    glm::vec3 atAngle(const glm::vec3& n, float cosine) {  // a unit w with n · w = cosine
        return glm::normalize(cosine * n + std::sqrt(1.0f - cosine * cosine) * perpendicular(n));
    }
    glm::vec3 colour(float zeroChance, float hi = 1.0f) {  // each channel 0 with probability zeroChance
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) c[i] = chance(zeroChance) ? 0.0f : uniform(0.0f, hi);
        return c;
    }
    glm::vec3 point() {
        const float e = chance(kFarChance) ? kFarCoordinate : kNearCoordinate;
        return {uniform(-e, e), uniform(-e, e), uniform(-e, e)};
    }
    // Components k/8, |k| <= 16: their products are exact in float, so a cross product of
    // parallel ones is exactly (0, 0, 0), with or without fused multiply-adds.
    glm::vec3 dyadic() {
        glm::vec3 v;
        for (int i = 0; i < 3; ++i) v[i] = kDyadicUnit * float(integer(-kDyadicSteps, kDyadicSteps));
        return v;
    }

private:
    std::mt19937 engine_;
};

// ---------------------------------------------------------------- the shading functions on the GPU

// What the shading functions take besides the vectors: a palette entry.
struct Surface {
    oracle::Material m;
    float intensity;  // the point light's I
    glm::vec3 Ia;
};
std::vector<Surface> makeSurfaces(Random& random) {
    std::vector<Surface> surfaces;
    for (int i = 0; i < kSurfaces; ++i)
        surfaces.push_back({{random.colour(kZeroChannelChance / 2), random.colour(kZeroChannelChance),
                             random.colour(kZeroChannelChance), random.logUniform(kMinExponent, kMaxExponent)},
                            random.logUniform(kMinIntensity, kMaxIntensity),
                            random.colour(kZeroChannelChance / 2, kMaxAmbientLight)});
    return surfaces;
}

// One call of a shading function: a, b are flatShading's dPdx and dPdy, or the normal n (a) of
// gouraudShading and phongShading. On the GPU: in0 = (point, light.x), in1 = (a, light.y),
// in2 = (b, light.z), in3 = (eye, surface).
struct ShadingCase {
    int surface;
    glm::vec3 point, a, b, eye, light;
};
GpuCase encode(const ShadingCase& s) {
    GpuCase c;
    c.in = {glm::vec4(s.point, s.light.x), glm::vec4(s.a, s.light.y), glm::vec4(s.b, s.light.z),
            glm::vec4(s.eye, float(s.surface))};
    return c;
}
ShadingCase decode(const GpuCase& c) {
    return {int(c.in[3].w),     glm::vec3(c.in[0]), glm::vec3(c.in[1]),
            glm::vec3(c.in[2]), glm::vec3(c.in[3]), {c.in[0].w, c.in[1].w, c.in[2].w}};
}

std::string glslFloat(float v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.9g", double(v));
    return std::string(s).find_first_of(".e") == std::string::npos ? std::string(s) + ".0" : s;
}
std::string glslVec3(const glm::vec3& v) {
    return "vec3(" + glslFloat(v.x) + ", " + glslFloat(v.y) + ", " + glslFloat(v.z) + ")";
}
// "const vec3 kKa[64] = vec3[64](...);" of one field of every surface.
template <typename Field>
std::string glslTable(const char* type, const char* name, const std::vector<Surface>& surfaces, Field field) {
    std::string s = std::string("const ") + type + " " + name + "[" + std::to_string(surfaces.size()) + "] = " + type +
                    "[" + std::to_string(surfaces.size()) + "](";
    for (size_t i = 0; i < surfaces.size(); ++i) s += (i ? ", " : "") + field(surfaces[i]);
    return s + ");\n    ";
}

// The student's file as the lab's shaders see it: flat.frag and phong.frag include the fragment
// shader's inputs and uniforms (vWorldPosition, uEye, ...) before it, gouraud.vert nothing.
constexpr const char* kFragmentInputs = "common/shading_inputs.glsl";
std::vector<std::string> asInTheLab(const char* file) {
    if (std::string(file) == sf::kGouraudShadingFile) return {file};
    return {kFragmentInputs, file};
}

// Runs `call` (e.g. "phongShading(m, light, Ia, in0.xyz, in1.xyz, in3.xyz)") once per case.
std::vector<glm::vec4> evaluateShading(const char* file, const std::string& call, const std::vector<Surface>& surfaces,
                                       const std::vector<ShadingCase>& cases) {
    const std::string body =
        glslTable("vec3", "kKa", surfaces, [](const Surface& s) { return glslVec3(s.m.ka); }) +
        glslTable("vec3", "kKd", surfaces, [](const Surface& s) { return glslVec3(s.m.kd); }) +
        glslTable("vec3", "kKs", surfaces, [](const Surface& s) { return glslVec3(s.m.ks); }) +
        glslTable("vec3", "kIa", surfaces, [](const Surface& s) { return glslVec3(s.Ia); }) +
        glslTable("float", "kP", surfaces, [](const Surface& s) { return glslFloat(s.m.p); }) +
        glslTable("float", "kI", surfaces, [](const Surface& s) { return glslFloat(s.intensity); }) +
        "int k = int(in3.w);\n"
        "    Material m = Material(kKa[k], kKd[k], kKs[k], kP[k]);\n"
        "    PointLight light = PointLight(vec3(in0.w, in1.w, in2.w), kI[k]);\n"
        "    vec3 Ia = kIa[k];\n"
        "    result = vec4(" +
        call + ", 0.0);";
    std::vector<GpuCase> encoded;
    for (const ShadingCase& c : cases) encoded.push_back(encode(c));
    useShaders(Shaders::Student);
    return evaluateGlsl(asInTheLab(file), body, encoded);
}

// Where the light and the eye are, seen from a point with unit normal n: the edge cases in turn.
enum class Geometry { General, Grazing, EyeAtLight, Highlight, Count };
void placeLightAndEye(Random& random, ShadingCase& s, const glm::vec3& n, Geometry g) {
    const glm::vec3 l =
        g == Geometry::Grazing ? random.atAngle(n, random.chance(0.5f) ? kGrazing : -kGrazing) : random.unit();
    const glm::vec3 v = g == Geometry::EyeAtLight ? l
                        : g == Geometry::Highlight
                            ? glm::normalize(glm::reflect(-l, n) + kHighlightSpread * random.unit())
                            : random.unit();
    s.light = s.point + l * random.logUniform(kMinLightDistance, kMaxLightDistance);
    s.eye = s.point + v * random.logUniform(kMinEyeDistance, kMaxEyeDistance);
}
Geometry geometryOf(int i) { return Geometry(i % int(Geometry::Count)); }

// Three unit vertex normals around n and barycentric weights: the normal a rasteriser hands a
// pixel, shorter than 1.
glm::vec3 interpolated(Random& random, const glm::vec3& n) {
    glm::vec3 phi{random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f), random.uniform(0.0f, 1.0f)};
    phi /= phi.x + phi.y + phi.z;
    const auto vertex = [&] { return random.atAngle(n, std::cos(random.uniform(0.0f, kMaxNormalSpread))); };
    const glm::vec3 ni = vertex(), nj = vertex(), nk = vertex();
    return oracle::barycentric(ni, nj, nk, phi);
}
glm::vec3 maybeScaled(Random& random, const glm::vec3& n) {
    return random.chance(kScaledChance) ? n * random.logUniform(kMinScale, kMaxScale) : n;
}

// Two derivatives of the position in the plane with the unit normal n, in the order whose
// cross product points along +n: dPdx × dPdy = |dPdx||dPdy| sin(angle) n.
struct Derivatives {
    glm::vec3 dPdx, dPdy;
};
Derivatives inPlane(Random& random, const glm::vec3& n) {
    const glm::vec3 t = random.perpendicular(n);
    const float angle = random.uniform(kMinPlaneAngle, kPi - kMinPlaneAngle);
    const glm::vec3 u = std::cos(angle) * t + std::sin(angle) * glm::cross(n, t);
    return {t * random.logUniform(kMinDerivative, kMaxDerivative),
            u * random.logUniform(kMinDerivative, kMaxDerivative)};
}
// Parallel (or zero) derivatives, exactly: no plane, dPdx × dPdy = (0, 0, 0).
Derivatives parallel(Random& random, int i) {
    const glm::vec3 a = random.dyadic();
    const float s = std::ldexp(random.chance(0.5f) ? 1.0f : -1.0f, random.integer(-kMaxDyadicShift, kMaxDyadicShift));
    switch (i % 4) {
        case 0:
            return {glm::vec3(0.0f), glm::vec3(0.0f)};
        case 1:
            return {a, glm::vec3(0.0f)};
        case 2:
            return {glm::vec3(0.0f), a};
        default:
            return {a, s * a};
    }
}

struct ShadingInputs {
    std::vector<Surface> surfaces;
    std::vector<ShadingCase> cases;
    const Surface& surface(const ShadingCase& c) const { return surfaces[size_t(c.surface)]; }
    // blinnPhong with the given shading point and normal: what each function must return.
    glm::vec3 blinnPhong(const ShadingCase& c, const glm::vec3& point, const glm::vec3& n) const {
        const Surface& s = surface(c);
        return oracle::blinnPhong(s.m, {c.light, s.intensity}, s.Ia, point, n, c.eye);
    }
    glm::vec3 ambient(const ShadingCase& c) const { return oracle::ambient(surface(c).m.ka, surface(c).Ia); }
    std::string describe(const ShadingCase& c, const std::string& arguments, const glm::vec3& point,
                         const glm::vec3& n) const {
        const Surface& s = surface(c);
        const glm::vec3 l = oracle::toLight(point, c.light), v = oracle::toLight(point, c.eye);
        return "Material(ka " + str(s.m.ka) + ", kd " + str(s.m.kd) + ", ks " + str(s.m.ks) + ", p " + str(s.m.p) +
               "), PointLight(position " + str(c.light) + ", intensity " + str(s.intensity) + "), Ia " + str(s.Ia) +
               ", " + arguments + ", eye " + str(c.eye) + " (so the unit normal is " + str(n) +
               ", n·l = " + str(glm::dot(n, l)) + ", n·h = " + str(glm::dot(n, oracle::halfVector(v, l))) +
               ", r² = " + str(oracle::squaredDistance(point, c.light)) + ")";
    }
};

// Adds a case with a random surface and shading point, the vectors a and b, and the light and
// the eye placed for the unit normal n (the edge cases in turn).
void addCase(Random& random, ShadingInputs& in, const glm::vec3& a, const glm::vec3& b, const glm::vec3& n) {
    ShadingCase s{random.integer(0, kSurfaces - 1), random.point(), a, b, {}, {}};
    placeLightAndEye(random, s, n, geometryOf(int(in.cases.size())));
    in.cases.push_back(s);
}

// ---------------------------------------------------------------- likely mistakes

// The shared suspects machinery (likely_mistake.h), with the winner among the wrong results.
using Suspect = graded::Suspect<GpuCase>;
::testing::AssertionResult matchesOracleOrSuspect(const FunctionCheck& check, const std::vector<Suspect>& suspects,
                                                  const std::vector<GpuCase>& cases,
                                                  const std::vector<glm::vec4>& got) {
    return graded::matchesOracleOrSuspect(check, suspects, cases, got, graded::MostOf::WrongResults);
}
using graded::expectOk;

// The hints the shading functions share.
const std::string kWorldSpace =
    " Every vector here is in world space (p, n, light.position, eye): no view matrix belongs in these functions "
    "(lighting in mixed spaces moves the light with the camera).";
const std::string kAmbientOnly =
    "only the ambient term ka Ia: the starter's return ambient(m.ka, Ia), or a normal that comes out vec3(0.0) (a "
    "TODO left): return blinnPhong(m, light, Ia, ...).";
// ... and in the function tests, which set no uniforms.
const std::string kAmbientOnlyHere =
    kAmbientOnly +
    " (Or a uniform such as uView, which these tests do not set: everything here is in world space and "
    "needs none.)";
const std::string kNotRenormalised =
    "the interpolated normal is not re-normalised (需要对插值后的法向量进行归一化): a weighted average of unit "
    "vectors is shorter than 1 inside each triangle, so n·l and (n·h)^p drop there: darker centres, and the "
    "highlight shrinks or vanishes. Return n / ‖n‖.";

const std::string kClampedPerVertex =
    "the vertex colour is clamped to [0, 1]: the rasteriser blends the vertices' colours as they are (color(x) = "
    "color(x_i)φ_i + color(x_j)φ_j + color(x_k)φ_k), and only the blend is clamped, when it is written. A vertex in "
    "the highlight may be brighter than 1.";

// A shading function, `call` in `file`, against blinnPhong at the case's point with the unit
// normal normalOf(case); `arguments` describes a case's own inputs, `mistakes` the typical wrong
// colours (besides the ambient term alone).
struct ShadingMistake {
    std::string mistake;
    std::function<glm::vec3(const ShadingCase&)> colour;
};
void expectShading(const ShadingInputs& in, const char* file, const std::string& function, const std::string& call,
                   const std::function<glm::vec3(const ShadingCase&)>& normalOf,
                   const std::function<std::string(const ShadingCase&)>& arguments, const std::string& hint,
                   const std::vector<ShadingMistake>& mistakes) {
    const auto got = evaluateShading(file, call, in.surfaces, in.cases);
    std::vector<GpuCase> cases;
    for (const ShadingCase& s : in.cases) cases.push_back(encode(s));
    const FunctionCheck check{function,
                              [&](const GpuCase& c) {
                                  const ShadingCase s = decode(c);
                                  return glm::vec4(in.blinnPhong(s, s.point, normalOf(s)), 0.0f);
                              },
                              [&](const GpuCase& c) {
                                  const ShadingCase s = decode(c);
                                  return in.describe(s, arguments(s), s.point, normalOf(s));
                              },
                              hint + kWorldSpace, kShadingTolerance};
    std::vector<Suspect> suspects = {{kAmbientOnlyHere, [&](const GpuCase& c) { return in.ambient(decode(c)); }}};
    for (const ShadingMistake& m : mistakes)
        suspects.push_back({m.mistake, [&m](const GpuCase& c) { return m.colour(decode(c)); }});
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got));
}

// ---------------------------------------------------------------- the scenes, ray-cast

constexpr int kRounding = 2;                  // 8-bit levels between the oracle and a render
constexpr int kFlatSpread = 2;                // a flat triangle's colours: ±1/255
constexpr size_t kLeastProbes = 200;          // the tests themselves must see enough pixels ...
constexpr size_t kLeastHighlightPixels = 50;  // ... and of the highlight
constexpr float kHighlightContrast = 0.2f;    // Phong above Gouraud, per channel, where the highlight is
constexpr int kMaxLevel = 255;
constexpr float kParallel = 1e-12f;           // |det| of a ray parallel to a triangle

// What a view draws, in world space (scene.h), as the oracle needs it.
struct Scene {
    sandbox::MeshData mesh;
    sandbox::OrbitCamera camera;
    oracle::Material material;
    oracle::PointLight light;
    glm::vec3 Ia;
};
Scene sceneWith(sandbox::MeshData mesh, const sandbox::OrbitCamera& camera, const glm::vec3& lightPosition) {
    const sc::Lighting& d = sc::kDefaultLighting;
    return {std::move(mesh),
            camera,
            {d.material.ka, d.material.kd, d.material.ks, d.material.p},
            {lightPosition, d.light.intensity},
            d.ambientIntensity};
}
// flat, gouraud, phong: the sphere of kSingleTessellation in one square panel.
Scene sphereScene() {
    return sceneWith(
        sandbox::makeUVSphere(sc::kSphere.radius, sf::kSingleTessellation.segments, sf::kSingleTessellation.rings),
        sc::sphereCamera(), sc::kDefaultLightPosition);
}
// highlight: its triangle, in each of two square panels.
Scene highlightScene() {
    return sceneWith(sf::highlightTriangle(), sandbox::OrbitCamera(sf::kHighlightEye, sf::kHighlightTarget, sc::kLens),
                     sf::kHighlightLightPosition);
}

// Where the ray through the centre of a panel's pixel first meets a triangle facing the camera.
struct Hit {
    int x = 0, y = 0;       // in the panel, row 0 at the bottom
    int triangle = -1;      // none
    glm::vec3 phi{0.0f};    // the triangle's barycentric weights there (perspective-correct)
    glm::vec3 point{0.0f};  // world space
    float distance = 0.0f;
};

// Möller–Trumbore: the distance along dir and the weights of (a, b, c), if the ray hits.
bool intersect(const glm::vec3& origin, const glm::vec3& dir, const glm::vec3& a, const glm::vec3& b,
               const glm::vec3& c, float& distance, glm::vec3& phi) {
    const glm::vec3 e1 = b - a, e2 = c - a, q = glm::cross(dir, e2);
    const float det = glm::dot(e1, q);
    if (std::abs(det) < kParallel) return false;
    const glm::vec3 s = origin - a, r = glm::cross(s, e1);
    const float u = glm::dot(s, q) / det, v = glm::dot(dir, r) / det;
    if (u < 0.0f || v < 0.0f || u + v > 1.0f) return false;
    distance = glm::dot(e2, r) / det;
    phi = {1.0f - u - v, u, v};
    return distance > 0.0f;
}

// Every pixel of a width x height panel: each front-facing triangle is tried on the pixels of
// its screen bounding box only.
std::vector<Hit> rayCast(const Scene& scene, int width, int height) {
    const glm::mat4 viewProjection =
        sc::fittedProjection(scene.camera.lens(), float(width) / float(height)) * scene.camera.view();
    const glm::mat4 toWorld = glm::inverse(viewProjection);
    const glm::vec3 eye = scene.camera.eye();
    std::vector<Hit> hits(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) hits[size_t(y * width + x)].x = x, hits[size_t(y * width + x)].y = y;
    const auto& P = scene.mesh.positions;
    const auto& I = scene.mesh.indices;
    for (size_t t = 0; t < I.size() / 3; ++t) {
        const glm::vec3 a = P[I[3 * t]], b = P[I[3 * t + 1]], c = P[I[3 * t + 2]];
        if (glm::dot(glm::cross(b - a, c - a), eye - a) <= 0.0f) continue;  // back-face culling
        glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
        for (const glm::vec3& v : {a, b, c}) {
            const glm::vec4 clip = viewProjection * glm::vec4(v, 1.0f);
            const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(width, height);
            lo = glm::min(lo, pixel), hi = glm::max(hi, pixel);
        }
        for (int y = std::max(0, int(lo.y) - 1); y <= std::min(height - 1, int(hi.y) + 1); ++y)
            for (int x = std::max(0, int(lo.x) - 1); x <= std::min(width - 1, int(hi.x) + 1); ++x) {
                const glm::vec2 ndc{2.0f * (float(x) + 0.5f) / float(width) - 1.0f,
                                    2.0f * (float(y) + 0.5f) / float(height) - 1.0f};
                const glm::vec4 far = toWorld * glm::vec4(ndc, 1.0f, 1.0f);
                const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - eye);
                float distance;
                glm::vec3 phi;
                Hit& h = hits[size_t(y * width + x)];
                if (!intersect(eye, dir, a, b, c, distance, phi) || (h.triangle >= 0 && distance >= h.distance))
                    continue;
                h.triangle = int(t), h.phi = phi, h.point = eye + distance * dir, h.distance = distance;
            }
    }
    return hits;
}

// The pixels whose whole 3x3 neighbourhood lies in one triangle: away from the edges, where
// GL and this ray-caster may disagree by a pixel.
std::vector<Hit> interiorPixels(const Scene& scene, int width, int height) {
    const std::vector<Hit> hits = rayCast(scene, width, height);
    std::vector<Hit> inside;
    for (const Hit& h : hits) {
        if (h.triangle < 0 || h.x == 0 || h.y == 0 || h.x == width - 1 || h.y == height - 1) continue;
        bool same = true;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                same = same && hits[size_t((h.y + dy) * width + h.x + dx)].triangle == h.triangle;
        if (same) inside.push_back(h);
    }
    return inside;
}

// ---- what each frequency shades a pixel with (scene.h, Frequency)

glm::vec3 vertexOf(const Scene& s, const Hit& h, int k) {
    return s.mesh.positions[s.mesh.indices[size_t(3 * h.triangle + k)]];
}
glm::vec3 vertexNormal(const Scene& s, const Hit& h, int k) {
    return s.mesh.normals[s.mesh.indices[size_t(3 * h.triangle + k)]];
}
glm::vec3 shade(const Scene& s, const glm::vec3& point, const glm::vec3& n) {
    return oracle::blinnPhong(s.material, s.light, s.Ia, point, n, s.camera.eye());
}
// The face normal of the hit triangle: (b−a)×(c−a), counter-clockwise seen from the camera.
glm::vec3 faceNormalAt(const Scene& s, const Hit& h) {
    return oracle::faceNormal(vertexOf(s, h, 1) - vertexOf(s, h, 0), vertexOf(s, h, 2) - vertexOf(s, h, 0));
}
glm::vec3 interpolatedNormalAt(const Scene& s, const Hit& h) {
    return oracle::barycentric(vertexNormal(s, h, 0), vertexNormal(s, h, 1), vertexNormal(s, h, 2), h.phi);
}
// 平面着色: blinnPhong once, at the triangle's last vertex (GL's provoking vertex), with its face normal.
glm::vec3 flatColour(const Scene& s, const Hit& h) { return shade(s, vertexOf(s, h, 2), faceNormalAt(s, h)); }
// 高德洛着色: blinnPhong at the three vertices, blended with the barycentric weights.
glm::vec3 vertexColour(const Scene& s, const Hit& h, int k) {
    return shade(s, vertexOf(s, h, k), oracle::renormalised(vertexNormal(s, h, k)));
}
glm::vec3 gouraudColour(const Scene& s, const Hit& h) {
    return oracle::barycentric(vertexColour(s, h, 0), vertexColour(s, h, 1), vertexColour(s, h, 2), h.phi);
}
// Phong 着色法: blinnPhong at the pixel, with the interpolated normal re-normalised.
glm::vec3 phongColour(const Scene& s, const Hit& h) {
    return shade(s, h.point, oracle::renormalised(interpolatedNormalAt(s, h)));
}

// ---- comparing a render with a frequency, pixel by pixel

glm::ivec3 level(const glm::vec3& L) { return glm::ivec3(glm::round(glm::clamp(L, 0.0f, 1.0f) * float(kMaxLevel))); }
glm::ivec3 rgb(const Image& image, int x, int y) { return glm::ivec3(glm::vec3(image.at(x, y))); }
bool within(const glm::ivec3& a, const glm::ivec3& b, int tolerance) {
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::ivec3(tolerance)));
}
std::string levels(const glm::ivec3& c) {
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

using PixelShading = std::function<glm::vec3(const Scene&, const Hit&)>;
struct RenderSuspect {
    std::string mistake;
    PixelShading shading;
};

// A render (or one panel of it, at `origin`) against `expected` at the probe pixels; a failure
// names how many differ, one of them, and the suspect that explains them.
::testing::AssertionResult matchesShading(const Scene& scene, const Image& image, const glm::ivec2& origin,
                                          const std::vector<Hit>& probes, const std::string& where,
                                          const std::string& what, const PixelShading& expected,
                                          const std::vector<RenderSuspect>& suspects) {
    std::vector<const Hit*> wrong;
    for (const Hit& h : probes)
        if (!within(rgb(image, origin.x + h.x, origin.y + h.y), level(expected(scene, h)), kRounding))
            wrong.push_back(&h);
    if (wrong.empty()) return ::testing::AssertionSuccess();
    // The example: the pixel that differs the most.
    const auto off = [&](const Hit* h) {
        const glm::ivec3 d = glm::abs(rgb(image, origin.x + h->x, origin.y + h->y) - level(expected(scene, *h)));
        return std::max({d.x, d.y, d.z});
    };
    const Hit& e =
        **std::max_element(wrong.begin(), wrong.end(), [&](const Hit* a, const Hit* b) { return off(a) < off(b); });
    auto failure = ::testing::AssertionFailure();
    failure << wrong.size() << " of the " << probes.size() << " " << where << " differ from " << what
            << " by more than " << kRounding << "/255. The most at the pixel " << origin.x + e.x << " from the left, "
            << image.height - 1 - (origin.y + e.y) << " from the top (triangle " << e.triangle
            << ", barycentric weights " << str(e.phi) << ", world position " << str(e.point) << "): expected "
            << levels(level(expected(scene, e))) << ", yours " << levels(rgb(image, origin.x + e.x, origin.y + e.y))
            << ".";
    size_t best = 0;
    std::string likely;
    for (const RenderSuspect& s : suspects) {
        size_t explained = 0;
        for (const Hit* h : wrong)
            explained += within(rgb(image, origin.x + h->x, origin.y + h->y), level(s.shading(scene, *h)), kRounding);
        if (explained > best && explained >= graded::kExplainedShare * float(wrong.size()))
            best = explained, likely = s.mistake;
    }
    if (!likely.empty()) failure << "\nLikely mistake: " << likely;
    return failure;
}

// ---- the suspects of the renders
const RenderSuspect kAmbientOnlySuspect{
    kAmbientOnly, [](const Scene& s, const Hit&) { return oracle::ambient(s.material.ka, s.Ia); }};
const RenderSuspect kClampedPerVertexSuspect{kClampedPerVertex, [](const Scene& s, const Hit& h) {
                                                 std::array<glm::vec3, 3> c;
                                                 for (int k = 0; k < 3; ++k)
                                                     c[size_t(k)] = glm::clamp(vertexColour(s, h, k), 0.0f, 1.0f);
                                                 return oracle::barycentric(c[0], c[1], c[2], h.phi);
                                             }};
const RenderSuspect kNotRenormalisedSuspect{
    kNotRenormalised, [](const Scene& s, const Hit& h) { return shade(s, h.point, interpolatedNormalAt(s, h)); }};
const RenderSuspect kGouraudSuspect{
    "lighting per vertex in the Phong path: your Phong render is Gouraud shading, the vertices' colours blended. "
    "Phong shading interpolates the NORMAL (利用重心坐标插值三角形顶点的法向量) and computes the colour at every pixel "
    "(计算每个像素的着色值).",
    gouraudColour};
const RenderSuspect kFaceNormalSuspect{
    "the face normal in the Phong path: one normal per triangle is flat shading's (三角形是一个平面), so the sphere "
    "looks faceted and the highlight lands per facet. Phong shading interpolates the vertex normals it is given "
    "(the n of phongShading) and re-normalises them.",
    [](const Scene& s, const Hit& h) { return shade(s, h.point, faceNormalAt(s, h)); }};
const RenderSuspect kMixedSpacesSuspect{
    "lighting in mixed spaces: your render matches a shading point and normal in VIEW space (uView, the eye at the "
    "origin) lit by the light at its WORLD-space position. Every vector of these labs is in world space: p, n, "
    "light.position and eye, as phongShading gets them.",
    [](const Scene& s, const Hit& h) {
        const glm::mat4 view = s.camera.view();
        const glm::vec3 p = glm::vec3(view * glm::vec4(h.point, 1.0f));
        const glm::vec3 n = glm::mat3(view) * oracle::renormalised(interpolatedNormalAt(s, h));
        return oracle::blinnPhong(s.material, s.light, s.Ia, p, n, glm::vec3(0.0f));
    }};

// The pixels of the highlight view's triangle where Phong shading shows the highlight and
// Gouraud does not (the oracle's), in panel coordinates: the same in both panels.
std::vector<Hit> highlightPixels(const Scene& scene) {
    std::vector<Hit> highlight;
    for (const Hit& h : interiorPixels(scene, kViewSize, kViewSize)) {
        const glm::vec3 gain = phongColour(scene, h) - gouraudColour(scene, h);
        if (std::min({gain.x, gain.y, gain.z}) >= kHighlightContrast) highlight.push_back(h);
    }
    return highlight;
}
glm::ivec2 panelOrigin(int index) {
    const sc::Panel p = sc::panelAt(sf::kHighlightLayout, kHighlightView.width, kHighlightView.height, index);
    return {p.x, p.y};
}
constexpr int kGouraudPanel = 0, kPhongPanel = 1;  // sf::kHighlightColumns
const std::string kSpherePixels = "pixels inside the sphere's triangles (away from their edges)";
const std::string kHighlightWhere = "pixels of the highlight";

// What a render must show at its probe pixels, and the lecture's words for it.
struct RenderCheck {
    std::string claim;  // first in the message
    std::string what;   // what each probe pixel must be
    PixelShading expected;
    std::vector<RenderSuspect> suspects;
};
void expectShows(const RenderCheck& check, const Scene& scene, const Image& image, const glm::ivec2& origin,
                 const std::vector<Hit>& probes, const std::string& where) {
    const auto result = matchesShading(scene, image, origin, probes, where, check.what, check.expected, check.suspects);
    if (!result) ADD_FAILURE() << check.claim << result.message();
}
// The gouraud or phong view, at the pixels inside the sphere's triangles.
void expectSphereViewShows(const std::string& view, const RenderCheck& check) {
    const Scene scene = sphereScene();
    const std::vector<Hit> probes = interiorPixels(scene, kViewSize, kViewSize);
    ASSERT_GE(probes.size(), kLeastProbes) << "grader: too few pixels inside the sphere's triangles";
    expectShows(check, scene, studentView(view, kSphereView), {0, 0}, probes, kSpherePixels);
}
// One panel of the highlight view, where Phong shading shows the highlight.
void expectHighlightPanelShows(int panel, const RenderCheck& check) {
    const Scene scene = highlightScene();
    const std::vector<Hit> highlight = highlightPixels(scene);
    ASSERT_GE(highlight.size(), kLeastHighlightPixels) << "grader: the highlight view's oracle shows no highlight";
    expectShows(check, scene, studentView("highlight", kHighlightView), panelOrigin(panel), highlight, kHighlightWhere);
}
const std::vector<RenderSuspect> kPhongSuspects = {kNotRenormalisedSuspect, kGouraudSuspect, kFaceNormalSuspect,
                                                   kMixedSpacesSuspect, kAmbientOnlySuspect};

}  // namespace

// ---------------------------------------------------------------- 平面着色 Flat shading

GRADED_TEST(Lab04, FaceNormal, 6) {
    Random random(kSeed);
    std::vector<GpuCase> cases;
    const glm::vec3 x{1, 0, 0}, y{0, 1, 0};
    for (const Derivatives& d : {Derivatives{x, y}, Derivatives{y, x}, Derivatives{x, x}})
        cases.push_back({{glm::vec4(d.dPdx, 0.0f), glm::vec4(d.dPdy, 0.0f)}});
    for (int i = 0; i < kDegenerateCases; ++i) {
        const Derivatives d = parallel(random, i);
        cases.push_back({{glm::vec4(d.dPdx, 0.0f), glm::vec4(d.dPdy, 0.0f)}});
    }
    while (int(cases.size()) < kFunctionCases) {
        const Derivatives d = inPlane(random, random.unit());
        cases.push_back({{glm::vec4(d.dPdx, 0.0f), glm::vec4(d.dPdy, 0.0f)}});
    }
    useShaders(Shaders::Student);
    const auto got =
        evaluateGlsl(asInTheLab(sf::kFlatShadingFile), "result = vec4(faceNormal(in0.xyz, in1.xyz), 0.0);", cases);

    const auto a = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const auto b = [](const GpuCase& c) { return glm::vec3(c.in[1]); };
    const FunctionCheck check{
        "faceNormal", [&](const GpuCase& c) { return glm::vec4(oracle::faceNormal(a(c), b(c)), 0.0f); },
        [&](const GpuCase& c) {
            const glm::vec3 cross = glm::cross(a(c), b(c));
            return "dPdx = " + str(a(c)) + ", dPdy = " + str(b(c)) + " (dPdx × dPdy = " + str(cross) +
                   (cross == glm::vec3(0.0f) ? ": parallel, no plane" : "") + ")";
        },
        "平面着色 Flat shading: 三角形是一个平面 (有一个法向量). The face normal "
        "N = (dPdx × dPdy) / ‖dPdx × dPdy‖ is a unit vector, perpendicular to both derivatives, and in THIS "
        "order (x then y) it points out of a triangle that is counter-clockwise seen from the camera: outward. "
        "Where dPdx × dPdy = (0, 0, 0) (parallel derivatives: no plane) return vec3(0.0): normalize(vec3(0.0)) "
        "is 0/0 = NaN."};
    const std::vector<Suspect> suspects = {
        {"faceNormal returns vec3(0.0), the starter's TODO: return normalize(cross(dPdx, dPdy)).",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"dPdx × dPdy not normalised: its length is the area of the pixel's footprint, not 1; divide by its length.",
         [&](const GpuCase& c) { return glm::cross(a(c), b(c)); }},
        {"cross(dPdy, dPdx), the wrong order: that normal points INTO the surface (away from the camera), so the side "
         "facing the light gets only the ambient term. cross(dPdx, dPdy) points outward.",
         [&](const GpuCase& c) { return -oracle::faceNormal(a(c), b(c)); }},
        {"normalize(dPdx) × normalize(dPdy): the cross product of two unit vectors has length sin(angle), 1 only "
         "when they are perpendicular; normalise the cross product itself.",
         [&](const GpuCase& c) { return glm::cross(oracle::renormalised(a(c)), oracle::renormalised(b(c))); }},
    };
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got));
}

GRADED_TEST(Lab04, FlatShadingMatchesFormula, 4) {
    Random random(kSeed + 1);
    ShadingInputs in{makeSurfaces(random), {}};
    for (int i = 0; i < kFunctionCases; ++i) {
        const Derivatives d = inPlane(random, random.unit());
        addCase(random, in, d.dPdx, d.dPdy, oracle::faceNormal(d.dPdx, d.dPdy));
    }
    const auto N = [](const ShadingCase& s) { return oracle::faceNormal(s.a, s.b); };
    expectShading(
        in, sf::kFlatShadingFile, "flatShading", "flatShading(m, light, Ia, in0.xyz, in1.xyz, in2.xyz, in3.xyz)", N,
        [](const ShadingCase& s) { return "facePoint " + str(s.point) + ", dPdx " + str(s.a) + ", dPdy " + str(s.b); },
        "对每个三角形进行着色 (平面着色): flatShading = "
        "blinnPhong(m, light, Ia, facePoint, faceNormal(dPdx, dPdy), eye), one colour per triangle: the "
        "shading point is facePoint (not the pixel's own position vWorldPosition) and the normal the face normal.",
        {{"the face normal points inward: cross(dPdy, dPdx) in faceNormal (see Lab04.FaceNormal).",
          [&](const ShadingCase& s) { return in.blinnPhong(s, s.point, -N(s)); }},
         {"the face normal is not normalised: dPdx × dPdy is tiny, so the surface looks unlit (see Lab04.FaceNormal).",
          [&](const ShadingCase& s) { return in.blinnPhong(s, s.point, glm::cross(s.a, s.b)); }}});
}

GRADED_TEST(Lab04, FlatIsConstantPerTriangle, 6) {
    const Scene scene = sphereScene();
    const Image image = studentView("flat", kSphereView);
    const std::vector<Hit> probes = interiorPixels(scene, kViewSize, kViewSize);
    ASSERT_GE(probes.size(), kLeastProbes) << "grader: too few pixels inside the sphere's triangles";
    // 1. one colour per triangle
    std::map<int, std::pair<glm::ivec3, glm::ivec3>> range;  // per triangle, the least and the most of each channel
    for (const Hit& h : probes) {
        const glm::ivec3 c = rgb(image, h.x, h.y);
        const auto it = range.try_emplace(h.triangle, c, c).first;
        it->second = {glm::min(it->second.first, c), glm::max(it->second.second, c)};
    }
    int varying = 0, worst = kFlatSpread, worstTriangle = -1;
    for (const auto& [t, r] : range) {
        const glm::ivec3 spread = r.second - r.first;
        const int most = std::max({spread.x, spread.y, spread.z});
        if (most <= kFlatSpread) continue;
        ++varying;
        if (most > worst) worst = most, worstTriangle = t;
    }
    if (varying)
        ADD_FAILURE()
            << "平面着色 Flat shading: 三角形是一个平面 (有一个法向量) — one normal and one colour per triangle "
               "(flatShading gets the same facePoint, dPdx and dPdy directions everywhere in a triangle). But "
            << varying << " of the " << range.size() << " triangles of your flat view vary by more than ±1/255 "
            << "inside; triangle " << worstTriangle << " from " << levels(range[worstTriangle].first) << " to "
            << levels(range[worstTriangle].second)
            << ". Shade with facePoint and the face normal only, nothing that changes from pixel to pixel (such as the "
               "pixel's own position vWorldPosition).";
    // 2. the colour of blinnPhong at the triangle's last vertex, with its face normal
    expectShows({"",
                 "flat shading: blinnPhong at each triangle's last vertex with its face normal (dPdx × dPdy "
                 "normalised, outward)",
                 flatColour,
                 {kAmbientOnlySuspect,
                  {"the face normal points inward (cross(dPdy, dPdx)): the side facing the light gets only the "
                   "ambient term.",
                   [](const Scene& s, const Hit& h) { return shade(s, vertexOf(s, h, 2), -faceNormalAt(s, h)); }}}},
                scene, image, {0, 0}, probes, kSpherePixels);
}

// ---------------------------------------------------------------- 高德洛着色 Gouraud shading

GRADED_TEST(Lab04, GouraudShadingMatchesFormula, 5) {
    Random random(kSeed + 2);
    ShadingInputs in{makeSurfaces(random), {}};
    for (int i = 0; i < kFunctionCases; ++i) {
        const glm::vec3 n = random.unit() * random.logUniform(kMinScale, kMaxScale);
        addCase(random, in, n, glm::vec3(0.0f), oracle::renormalised(n));
    }
    const auto unit = [](const ShadingCase& s) { return oracle::renormalised(s.a); };
    expectShading(
        in, sf::kGouraudShadingFile, "gouraudShading", "gouraudShading(m, light, Ia, in0.xyz, in1.xyz, in3.xyz)", unit,
        [](const ShadingCase& s) {
            return "vertex p " + str(s.point) + ", n " + str(s.a) + " (length " + str(glm::length(s.a)) + ")";
        },
        "对每个顶点进行着色 (高德洛着色): the colour of one vertex, "
        "gouraudShading = blinnPhong(m, light, Ia, p, n / ‖n‖, eye), with the vertex's own normal n made unit "
        "length (a scaled model lengthens or shortens it). It runs in the vertex shader; the rasteriser blends the "
        "three colours.",
        {{"n is not normalised: the normal matrix keeps its direction, not its length; blinnPhong needs a unit n, "
          "normalize(n).",
          [&](const ShadingCase& s) { return in.blinnPhong(s, s.point, s.a); }},
         {kClampedPerVertex,
          [&](const ShadingCase& s) { return glm::clamp(in.blinnPhong(s, s.point, unit(s)), 0.0f, 1.0f); }}});
}

GRADED_TEST(Lab04, GouraudIsBarycentricBlend, 6) {
    expectSphereViewShows(
        "gouraud", {"高德洛着色 Gouraud shading: 需要计算三角形每个顶点的值, 基于重心坐标对三角形内部的点进行着色 — "
                    "color(x) = color(x_i)φ_i + color(x_j)φ_j + color(x_k)φ_k, with color(x_i) = blinnPhong at "
                    "vertex i with its normal. ",
                    "Gouraud shading: blinnPhong at the triangle's three vertices with their normals, blended with "
                    "the pixel's barycentric weights",
                    gouraudColour,
                    {kAmbientOnlySuspect, kClampedPerVertexSuspect}});
}

// ---------------------------------------------------------------- Phong 着色法 Phong shading

GRADED_TEST(Lab04, InterpolatedNormalIsRenormalised, 5) {
    Random random(kSeed + 3);
    std::vector<GpuCase> cases(kZeroNormalCases);  // (0, 0, 0): no direction
    cases.push_back({{glm::vec4(1.0f, 0.0f, 0.0f, 0.0f)}});
    while (int(cases.size()) < kFunctionCases) {
        glm::vec3 n = maybeScaled(random, interpolated(random, random.unit()));
        if (glm::length(n) < kMinInterpolatedLength) continue;
        cases.push_back({{glm::vec4(n, 0.0f)}});
    }
    useShaders(Shaders::Student);
    const auto got =
        evaluateGlsl(asInTheLab(sf::kPhongShadingFile), "result = vec4(interpolatedNormal(in0.xyz), 0.0);", cases);

    const auto n = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const FunctionCheck check{
        "interpolatedNormal", [&](const GpuCase& c) { return glm::vec4(oracle::renormalised(n(c)), 0.0f); },
        [&](const GpuCase& c) { return "n = " + str(n(c)) + " (length " + str(glm::length(n(c))) + ")"; },
        "Phong 着色法: 利用重心坐标插值三角形顶点的法向量, 需要对插值后的法向量进行归一化 — "
        "interpolatedNormal(n) = n / ‖n‖, a unit vector in the direction of n; for n = (0, 0, 0) (no direction) "
        "vec3(0.0), never NaN (normalize(vec3(0.0)) is 0/0)."};
    const std::vector<Suspect> suspects = {
        {"interpolatedNormal returns vec3(0.0), the starter's TODO: return n / ‖n‖.",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"interpolatedNormal returns n itself: " + kNotRenormalised, n},
    };
    expectOk(matchesOracleOrSuspect(check, suspects, cases, got));
}

GRADED_TEST(Lab04, PhongShadingMatchesFormula, 5) {
    Random random(kSeed + 4);
    ShadingInputs in{makeSurfaces(random), {}};
    while (int(in.cases.size()) < kFunctionCases) {
        const glm::vec3 n = maybeScaled(random, interpolated(random, random.unit()));
        if (glm::length(n) >= kMinInterpolatedLength) addCase(random, in, n, glm::vec3(0.0f), oracle::renormalised(n));
    }
    expectShading(
        in, sf::kPhongShadingFile, "phongShading", "phongShading(m, light, Ia, in0.xyz, in1.xyz, in3.xyz)",
        [](const ShadingCase& s) { return oracle::renormalised(s.a); },
        [](const ShadingCase& s) {
            return "pixel p " + str(s.point) + ", interpolated n " + str(s.a) + " (length " + str(glm::length(s.a)) +
                   ")";
        },
        "对每个像素进行着色 (Phong 着色法): the colour of one pixel, phongShading = blinnPhong(m, light, Ia, p, "
        "interpolatedNormal(n), eye), at the pixel's own position p with the interpolated normal re-normalised.",
        {{kNotRenormalised, [&](const ShadingCase& s) { return in.blinnPhong(s, s.point, s.a); }}});
}

GRADED_TEST(Lab04, PhongShadingPerPixel, 7) {
    expectSphereViewShows(
        "phong", {"Phong 着色法 Phong shading: 计算每个像素位置的法向量, 计算每个像素的着色值 — normal(x) = "
                  "normal(x_i)φ_i + normal(x_j)φ_j + normal(x_k)φ_k, re-normalised, and blinnPhong at every pixel. ",
                  "Phong shading: blinnPhong at the pixel's world position with the vertex normals interpolated and "
                  "re-normalised",
                  phongColour, kPhongSuspects});
}

// ---------------------------------------------------------------- highlight: Gouraud vs Phong

GRADED_TEST(Lab04, GouraudMissesTheHighlight, 3) {
    expectHighlightPanelShows(
        kGouraudPanel,
        {"高德洛着色 Gouraud shading misses a highlight in the middle of a triangle: it evaluates Blinn-Phong only at "
         "the three vertices (需要计算三角形每个顶点的值), where max(0, n·h)^p ≈ 0, and blends those colours inside. "
         "In the left panel of the highlight view, where Phong shading shows the highlight, Gouraud must show that "
         "blend. ",
         "the blend of the three corners' colours", gouraudColour, {kAmbientOnlySuspect}});
}

GRADED_TEST(Lab04, PhongShowsTheHighlight, 4) {
    expectHighlightPanelShows(
        kPhongPanel,
        {"Phong 着色法 Phong shading shows the highlight that Gouraud misses: it computes the normal at every pixel "
         "(计算每个像素位置的法向量), so in the middle of the triangle, far from every vertex, n·h reaches 1. The "
         "right panel of the highlight view must show it there. ",
         "the highlight of Phong shading (at least " + std::to_string(int(kHighlightContrast * kMaxLevel)) +
             "/255 brighter than Gouraud's blend in every channel)",
         phongColour, kPhongSuspects});
}
