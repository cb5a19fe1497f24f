// Lab 04 — 着色频率 Shading frequencies, the GLSL part's hidden graded tests: flatShading,
// gouraudShading and phongShading (flat_shading.glsl, gouraud_shading.glsl, phong_shading.glsl)
// run on the GPU against the oracle (blinn_phong_oracle.h): 14 of the GLSL part's 60 points.
// faceNormal and interpolatedNormal, the renders checked against the lecture's claims pixel by
// pixel, and every view against the reference render are public tests
// (public/lab04_shading_frequency.cpp, 46 points); this file names the likely mistake behind
// their failures (their diagnoses, grading/diagnosis.h): the typical wrong formulas, and every
// frequency's colour computed here at each probe pixel of the ray-cast scene
// (public/lab04_scenes.h). The C++ part, computeVertexNormals, is lab04_vertex_normals.cpp and
// public/lab04_vertex_normals.cpp (40).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "04_shading_frequency/scene.h"
#include "blinn_phong_oracle.h"
#include "diagnosis.h"
#include "function_check.h"
#include "graded_support.h"
#include "harness.h"
#include "likely_mistake.h"
#include "public/lab04_inputs.h"
#include "public/lab04_scenes.h"
#include "registry.h"
#include "scene/sphere_scene.h"

// Each file has a namespace of its own: the grader compiles its files in batches (a unity
// build, tests/CMakeLists.txt), where file-local names would meet.
namespace hidden_lab04_shading_frequency {

namespace {

using namespace grading;
using namespace lab04;

// pow() amplifies the float error of n·h p times (p up to 500), and these normals are computed
// (a cross product, a normalisation) before n·h: a correct solution may differ by ~1e-6 in
// n·h, so Ls by ~5e-4 relative.
constexpr float kShadingTolerance = 5e-4f;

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

// ---------------------------------------------------------------- what each frequency shades a pixel with

// The oracle's colours at a probe pixel of the public tests' scenes (scene.h, Frequency).
glm::vec3 vertexOf(const Scene& s, const Hit& h, int k) {
    return s.mesh.positions[s.mesh.indices[size_t(3 * h.triangle + k)]];
}
glm::vec3 vertexNormal(const Scene& s, const Hit& h, int k) {
    return s.mesh.normals[s.mesh.indices[size_t(3 * h.triangle + k)]];
}
// Every view's material, light intensity and ambient light are the defaults (scene.h).
const sc::Lighting& kLighting = sc::kDefaultLighting;
const oracle::Material kMaterial{kLighting.material.ka, kLighting.material.kd, kLighting.material.ks,
                                 kLighting.material.p};
oracle::PointLight lightOf(const Scene& s) { return {s.lightPosition, kLighting.light.intensity}; }
glm::vec3 shade(const Scene& s, const glm::vec3& point, const glm::vec3& n) {
    return oracle::blinnPhong(kMaterial, lightOf(s), kLighting.ambientIntensity, point, n, s.camera.eye());
}
// The face normal of the hit triangle: (b−a)×(c−a), counter-clockwise seen from the camera.
glm::vec3 faceNormalAt(const Scene& s, const Hit& h) {
    return oracle::faceNormal(vertexOf(s, h, 1) - vertexOf(s, h, 0), vertexOf(s, h, 2) - vertexOf(s, h, 0));
}
glm::vec3 interpolatedNormalAt(const Scene& s, const Hit& h) {
    return oracle::barycentric(vertexNormal(s, h, 0), vertexNormal(s, h, 1), vertexNormal(s, h, 2), h.phi);
}
// 高德洛着色: blinnPhong at the three vertices, blended with the barycentric weights.
glm::vec3 vertexColour(const Scene& s, const Hit& h, int k) {
    return shade(s, vertexOf(s, h, k), oracle::renormalised(vertexNormal(s, h, k)));
}
glm::vec3 gouraudColour(const Scene& s, const Hit& h) {
    return oracle::barycentric(vertexColour(s, h, 0), vertexColour(s, h, 1), vertexColour(s, h, 2), h.phi);
}

glm::ivec3 level(const glm::vec3& L) { return glm::ivec3(glm::round(glm::clamp(L, 0.0f, 1.0f) * float(kMaxLevel))); }

using PixelShading = std::function<glm::vec3(const Scene&, const Hit&)>;
struct RenderSuspect {
    std::string mistake;
    PixelShading shading;
};
// Of the suspects that explain at least kExplainedShare of the probe pixels where a render
// differs from the reference, the one that explains the most; "" when none does.
std::string likelyRenderMistake(const RenderSeen& seen, const std::vector<RenderSuspect>& suspects) {
    size_t best = 0;
    std::string likely;
    for (const RenderSuspect& s : suspects) {
        size_t explained = 0;
        for (const Hit* h : seen.wrong)
            explained += within(rgb(seen.image, seen.origin, *h), level(s.shading(seen.scene, *h)), kRounding);
        if (explained > best && explained >= graded::kExplainedShare * float(seen.wrong.size()))
            best = explained, likely = s.mistake;
    }
    return likely;
}

// ---- the suspects of the renders
const RenderSuspect kAmbientOnlySuspect{
    kAmbientOnly, [](const Scene&, const Hit&) { return oracle::ambient(kMaterial.ka, kLighting.ambientIntensity); }};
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
        return oracle::blinnPhong(kMaterial, lightOf(s), kLighting.ambientIntensity, p, n, glm::vec3(0.0f));
    }};

const std::vector<RenderSuspect> kPhongSuspects = {kNotRenormalisedSuspect, kGouraudSuspect, kFaceNormalSuspect,
                                                   kMixedSpacesSuspect, kAmbientOnlySuspect};

}  // namespace

// ---------------------------------------------------------------- the public tests' likely mistakes

GRADED_DIAGNOSIS(Lab04, FaceNormal, FunctionSeen, seen) {
    const auto a = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const auto b = [](const GpuCase& c) { return glm::vec3(c.in[1]); };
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
    return graded::likelyMistake(
        suspects, seen.cases, seen.got,
        [&](const GpuCase& c) { return glm::vec4(oracle::faceNormal(a(c), b(c)), 0.0f); }, kRelativeTolerance,
        graded::MostOf::WrongResults);
}

GRADED_DIAGNOSIS(Lab04, InterpolatedNormalIsRenormalised, FunctionSeen, seen) {
    const auto n = [](const GpuCase& c) { return glm::vec3(c.in[0]); };
    const std::vector<Suspect> suspects = {
        {"interpolatedNormal returns vec3(0.0), the starter's TODO: return n / ‖n‖.",
         [](const GpuCase&) { return glm::vec3(0.0f); }},
        {"interpolatedNormal returns n itself: " + kNotRenormalised, n},
    };
    return graded::likelyMistake(
        suspects, seen.cases, seen.got, [&](const GpuCase& c) { return glm::vec4(oracle::renormalised(n(c)), 0.0f); },
        kRelativeTolerance, graded::MostOf::WrongResults);
}

GRADED_DIAGNOSIS(Lab04, FlatIsConstantPerTriangle, RenderSeen, seen) {
    return likelyRenderMistake(
        seen, {kAmbientOnlySuspect,
               {"the face normal points inward (cross(dPdy, dPdx)): the side facing the light gets only the "
                "ambient term.",
                [](const Scene& s, const Hit& h) { return shade(s, vertexOf(s, h, 2), -faceNormalAt(s, h)); }}});
}
GRADED_DIAGNOSIS(Lab04, GouraudIsBarycentricBlend, RenderSeen, seen) {
    return likelyRenderMistake(seen, {kAmbientOnlySuspect, kClampedPerVertexSuspect});
}
GRADED_DIAGNOSIS(Lab04, PhongShadingPerPixel, RenderSeen, seen) { return likelyRenderMistake(seen, kPhongSuspects); }
GRADED_DIAGNOSIS(Lab04, GouraudMissesTheHighlight, RenderSeen, seen) {
    return likelyRenderMistake(seen, {kAmbientOnlySuspect});
}
GRADED_DIAGNOSIS(Lab04, PhongShowsTheHighlight, RenderSeen, seen) { return likelyRenderMistake(seen, kPhongSuspects); }

// ---------------------------------------------------------------- 平面着色 Flat shading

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

// ---------------------------------------------------------------- Phong 着色法 Phong shading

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

}  // namespace hidden_lab04_shading_frequency
