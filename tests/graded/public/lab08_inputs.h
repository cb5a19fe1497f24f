#pragma once
// Lab 08's GLSL inputs, shared by its public and hidden graded tests: the depth maps the tests
// build themselves (every texel a depth the test knows, in the red channel: level k is depth
// k / 255), what GL_NEAREST with GL_REPEAT reads from them, the cases of each function of
// shadow_mapping.glsl, the views as the tests render them, and the floor as the camera sees
// it, each pixel's point cast at the scene's analytic objects (08_shadow_mapping/ray_cast.h:
// the ray-traced reference of where the shadows are). Nothing here computes a shadow-map
// coordinate, a bias, a filter or a penumbra the student's way.
// Spaces (scene.h): points and directions in WORLD space; coords in SHADOW-MAP space, [0, 1]^3
// (xy the map's texture coordinates, z its depth); a map's texels in TEXEL units.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "08_shadow_mapping/light_settings.h"
#include "08_shadow_mapping/ray_cast.h"
#include "08_shadow_mapping/scene.h"
#include "app/app.h"
#include "camera/camera.h"
#include "graded_random.h"
#include "harness.h"
#include "image/image.h"
#include "render_pixels.h"
#include "scene/camera_uniforms.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace lab08 {

namespace sm = shadow_mapping;
using grading::GpuCase;
using grading::GpuTexture;

constexpr const char* kLab = "08_shadow_mapping";
constexpr std::uint32_t kSeed = 808;
constexpr int kMaxLevel = 255;  // of an 8-bit channel
// shadow_mapping.glsl's constants, as its contract states them.
constexpr float kMinCosine = 0.05f;          // slopeScaledBias clamps n . l to at least this
constexpr int kTaps = sm::kPcfTapsPerSide;   // a (2 kTaps + 1)^2 grid of taps
constexpr int kGridTaps = (2 * kTaps + 1) * (2 * kTaps + 1);
constexpr float kNoBlocker = -1.0f;          // blockerDepth where no texel is nearer
constexpr float kFarPlaneDepth = 1.0f;       // beyond it (z > 1) a point is lit

// ---------------------------------------------------------------- depth maps built by the tests

constexpr const char* kMapSampler = "uShadowMap";

// A width x height map of depth levels (texel (x, y), row 0 at v = 0): a texel's depth is
// level / 255, as GL reads an 8-bit red channel.
struct DepthMap {
    int width = 0, height = 0;
    std::vector<int> levels;

    DepthMap(int w, int h, int level) : width(w), height(h), levels(size_t(w) * size_t(h), level) {}
    int& level(int x, int y) { return levels[size_t(y) * size_t(width) + size_t(x)]; }
    int level(int x, int y) const { return levels[size_t(y) * size_t(width) + size_t(x)]; }
    glm::vec2 size() const { return {float(width), float(height)}; }
    // The texel GL_NEAREST reads at uv, with GL_REPEAT (the harness's wrap) for uv outside [0, 1).
    glm::ivec2 texel(glm::vec2 uv) const {
        const glm::vec2 t = glm::floor(uv * size());
        return {((int(t.x) % width) + width) % width, ((int(t.y) % height) + height) % height};
    }
    float depth(glm::ivec2 t) const { return float(level(t.x, t.y)) / float(kMaxLevel); }
    float depthAt(glm::vec2 uv) const { return depth(texel(uv)); }
    // The map as the harness's test texture, depth in red, nearest.
    GpuTexture texture() const {
        GpuTexture t{kMapSampler, sandbox::Image(width, height), grading::TexelFilter::Nearest};
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) t.image.set(x, y, glm::u8vec4(std::uint8_t(level(x, y)), 0, 0, kMaxLevel));
        return t;
    }
};

inline float levelDepth(int level) { return float(level) / float(kMaxLevel); }
// A receiver on a floor of constructed maps lies half a level behind the floor's texels, and
// the bias is one level: the floor does not shadow itself, and anything a level nearer does.
constexpr float kReceiverBehindLevels = 0.5f;
constexpr float kLevelBias = 1.0f / float(kMaxLevel);
inline float receiverDepth(int floorLevel) { return (float(floorLevel) + kReceiverBehindLevels) / float(kMaxLevel); }

// Where the readings of two texels meet, GL may round a coordinate either way: no tap of a
// test case is this close (in texels) to a texel's edge.
constexpr float kTexelEdgeMargin = 1e-3f;
inline bool nearTexelEdge(const DepthMap& map, glm::vec2 uv) {
    const glm::vec2 t = uv * map.size();
    const glm::vec2 off = glm::abs(t - glm::round(t));
    return std::min(off.x, off.y) < kTexelEdgeMargin;
}
// A depth comparison this close to a tie may go either way (GL's k / 255 and the student's
// arithmetic differ from C++'s in the last bits): no test case compares that closely.
constexpr float kDepthTieMargin = 1e-5f;

// A (2 kTaps + 1)^2 grid of points around xy, `step` apart (texture space).
inline std::vector<glm::vec2> gridAround(glm::vec2 xy, glm::vec2 step) {
    constexpr int kSide = 2 * kTaps + 1;
    std::vector<glm::vec2> taps;
    for (int k = 0; k < kGridTaps; ++k) taps.push_back(xy + glm::vec2(float(k % kSide - kTaps), float(k / kSide - kTaps)) * step);
    return taps;
}
// The kernel's grid as the contract says (pcf, blockerDepth): spread evenly over [-radius,
// radius]^2 texels around xy (radius 0: xy itself).
inline std::vector<glm::vec2> kernelGrid(const DepthMap& map, glm::vec2 xy, float radiusTexels) {
    return gridAround(xy, glm::vec2(radiusTexels / float(kTaps)) / map.size());
}
inline bool gridNearTexelEdge(const DepthMap& map, glm::vec2 xy, float radiusTexels) {
    for (const glm::vec2& tap : kernelGrid(map, xy, radiusTexels))
        if (nearTexelEdge(map, tap)) return true;
    return false;
}

// A map with a square of blockers: depth level `floorLevel` everywhere (the floor, the
// receiver's own surface), `blockerLevel` inside [first, first + side)^2 texels.
struct SquareMap {
    DepthMap map;
    int first, side;
};
inline SquareMap makeSquareMap(int size, int first, int side, int floorLevel, int blockerLevel) {
    SquareMap s{DepthMap(size, size, floorLevel), first, side};
    for (int y = first; y < first + side; ++y)
        for (int x = first; x < first + side; ++x) s.map.level(x, y) = blockerLevel;
    return s;
}

// A map of random levels per texel.
inline DepthMap makeRandomMap(graded::Random& random, int size, int lowest, int highest) {
    DepthMap map(size, size, 0);
    for (int& level : map.levels) level = lowest + random.index(highest - lowest + 1);
    return map;
}

// A map of blocks (block x block texels each): the floor at `floorLevel`, or, with
// probability blockerChance, a blocker at a random level in [lowest, highest]: blockers at
// many depths, and edges between them, for the blocker search and PCSS.
inline DepthMap makeBlockMap(graded::Random& random, int size, int block, float blockerChance, int floorLevel,
                             int lowest, int highest) {
    DepthMap map(size, size, floorLevel);
    for (int by = 0; by < size; by += block)
        for (int bx = 0; bx < size; bx += block) {
            if (!random.chance(blockerChance)) continue;
            const int level = lowest + random.index(highest - lowest + 1);
            for (int y = by; y < std::min(size, by + block); ++y)
                for (int x = bx; x < std::min(size, bx + block); ++x) map.level(x, y) = level;
        }
    return map;
}

// ---------------------------------------------------------------- the functions' cases

// shadowCoordinates: in0 = the point in LIGHT CLIP space.
constexpr const char* kShadowCoordinatesBody = "result = vec4(shadowCoordinates(in0), 0.0);";
// shadowTest: in0.xyz = coords (shadow-map space), in0.w = the bias (shadow-map depth).
constexpr const char* kShadowTestBody = "result = vec4(shadowTest(uShadowMap, in0.xyz, in0.w));";
// slopeScaledBias: in0.xyz = n, in1.xyz = l (unit, world space), in2.x = the constant bias,
// in2.y = the slope bias.
constexpr const char* kSlopeBiasBody = "result = vec4(slopeScaledBias(in0.xyz, in1.xyz, in2.x, in2.y));";
// pcf and blockerDepth: in0.xyz = coords, in0.w = the bias, in1.x = the radius in texels.
constexpr const char* kPcfBody = "result = vec4(pcf(uShadowMap, in0.xyz, in0.w, in1.x));";
constexpr const char* kBlockerBody = "result = vec4(blockerDepth(uShadowMap, in0.xyz, in0.w, in1.x));";
// penumbraWidth: in0.x = dReceiver, in0.y = dBlocker, in0.z = the light's size.
constexpr const char* kPenumbraBody = "result = vec4(penumbraWidth(in0.x, in0.y, in0.z));";
// pcss: in0.xyz = coords, in0.w = the bias, in1.x = the search radius (texels), in1.y = the
// light's size (texels at the near plane), in1.zw = the spot light camera's near and far.
constexpr const char* kPcssBody = "result = vec4(pcss(uShadowMap, in0.xyz, in0.w, in1.x, in1.y, in1.zw));";

inline GpuCase mapCase(glm::vec3 coords, float bias, float radius) {
    return {{glm::vec4(coords, bias), glm::vec4(radius, 0.0f, 0.0f, 0.0f)}};
}
inline GpuCase pcssCase(glm::vec3 coords, float bias, float searchTexels, float lightSizeTexels, glm::vec2 nearFar) {
    return {{glm::vec4(coords, bias), glm::vec4(searchTexels, lightSizeTexels, nearFar)}};
}
inline glm::vec3 coordsOf(const GpuCase& c) { return glm::vec3(c.in[0]); }
inline float biasOf(const GpuCase& c) { return c.in[0].w; }
inline float radiusOf(const GpuCase& c) { return c.in[1].x; }
inline float searchOf(const GpuCase& c) { return c.in[1].x; }
inline float lightSizeOf(const GpuCase& c) { return c.in[1].y; }
inline glm::vec2 nearFarOf(const GpuCase& c) { return {c.in[1].z, c.in[1].w}; }

// light_depth.glsl's lightDistance (given): a perspective map's depth back to the distance
// from the light along its axis (LIGHT VIEW units).
inline float lightDistance(float depth, glm::vec2 nearFar) {
    const float n = nearFar.x, f = nearFar.y;
    return 2.0f * n * f / (f + n - (2.0f * depth - 1.0f) * (f - n));
}

// A spot light camera's planes like the lab's (LIGHT VIEW units), for the PCSS cases.
inline const glm::vec2 kSpotNearFar{2.0f, 10.0f};

// What a function test saw: its cases and the student's results (and the map it read).
struct GlslSeen {
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
};
struct MapSeen {
    DepthMap map;
    std::vector<GpuCase> cases;
    std::vector<glm::vec4> got;
};

// ---------------------------------------------------------------- views

// Every default view the tests read, rendered together (renderViews: one set-up of the lab
// per process, most of a render's time), at one small size.
inline const sandbox::RenderSettings kViews{384, 216};
inline const std::vector<std::string> kViewsTogether = {"with_shadows", "compare", "result", "soft", "ray_traced"};

inline sandbox::Image labView(const std::string& view, grading::Shaders which) {
    grading::renderViews(kLab, kViewsTogether, which, kViews);
    return grading::renderView(kLab, view, which, kViews);
}
inline sandbox::Image studentView(const std::string& view) { return labView(view, grading::Shaders::Student); }

// The acne view on its own, larger: its four panels close to the pole, whose foot (0.1 world
// units wide) must cover enough pixels to see the shadow leave it.
inline const sandbox::RenderSettings kAcneViews{768, 432};
inline sandbox::Image studentAcneView() { return grading::renderView(kLab, "acne", grading::Shaders::Student, kAcneViews); }

// The with_shadows view lit from another direction (--set light_dir): its settings, and the
// direction as the lab reads it (the text parsed back, so that the test and the lab agree to
// the bit).
struct LightDirection {
    glm::vec3 towardsLight;  // world space, any length, y > 0
    sandbox::RenderSettings settings;
};
// Random directions above the floor: elevation in [kMinElevation, kMaxElevation] degrees (the
// floor lit well, shadows of a useful length), any azimuth.
constexpr int kRandomLights = 2;
constexpr float kMinElevationDegrees = 35.0f, kMaxElevationDegrees = 75.0f;
inline std::vector<LightDirection> randomLightDirections() {
    graded::Random random(kSeed + 100, graded::Random::Floats::Bits);
    std::vector<LightDirection> lights;
    for (int i = 0; i < kRandomLights; ++i) {
        const float elevation = glm::radians(random.uniform(kMinElevationDegrees, kMaxElevationDegrees));
        const float azimuth = random.uniform(0.0f, glm::two_pi<float>());
        const glm::vec3 d(std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth));
        char text[96];
        std::snprintf(text, sizeof text, "%.5f,%.5f,%.5f", double(d.x), double(d.y), double(d.z));
        const std::string s(text);
        const size_t a = s.find(','), b = s.find(',', a + 1);
        const glm::vec3 parsed(std::stof(s.substr(0, a)), std::stof(s.substr(a + 1, b - a - 1)), std::stof(s.substr(b + 1)));
        lights.push_back({parsed, {kViews.width, kViews.height, {"light_dir=" + s}}});
    }
    return lights;
}

// Where the light is, as the lab places it (light_settings.h): the directional light
// kDirectionalDistance away along its direction, the spot light at kSpotPosition.
inline glm::vec3 directionalLightPosition(glm::vec3 towardsLight) {
    sm::LightSettings settings;
    settings.type = sm::LightType::Directional;
    settings.towardsLight = glm::normalize(towardsLight);
    return sm::placeLight(sandbox::scene::kDefaultLighting, settings).light.position;
}

// ---------------------------------------------------------------- the floor as the camera sees it

// A floor pixel of a panel (row 0 at the bottom) and the world point its centre's ray meets.
struct FloorPixel {
    int x, y;        // in the panel
    glm::vec3 point;  // world space, y = 0
};

// The floor of a panel seen from `eye` looking at `target` (scene.h's kLens, fitted to the
// panel): the ray through each pixel's centre, where it meets the floor first (no object
// nearer the camera on the way, ray_cast.h's occluded).
class FloorView {
public:
    FloorView(const sandbox::scene::Panel& panel, const glm::vec3& eye, const glm::vec3& target)
        : panel_(panel), camera_(eye, target, sandbox::scene::kLens),
          toWorld_(glm::inverse(sandbox::scene::fittedProjection(sandbox::scene::kLens, panel.aspect()) * camera_.view())) {}

    const sandbox::scene::Panel& panel() const { return panel_; }

    std::optional<glm::vec3> at(int x, int y) const {
        const std::optional<glm::vec3> p = graded::pixelRayOnGround(toWorld_, panel_.width, panel_.height, x, y);
        if (!p || std::abs(p->x) > sm::kFloorHalfSize || std::abs(p->z) > sm::kFloorHalfSize) return std::nullopt;
        if (sm::occluded(camera_.eye(), *p, sm::kFloorObject)) return std::nullopt;  // an object in front
        return p;
    }

    // The pixels whose whole 3x3 neighbourhood shows the floor (an object's edge may be a pixel over).
    std::vector<FloorPixel> interior() const {
        const int w = panel_.width, h = panel_.height;
        std::vector<std::optional<glm::vec3>> points(size_t(w) * size_t(h));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) points[size_t(y) * size_t(w) + size_t(x)] = at(x, y);
        std::vector<FloorPixel> inside;
        for (int y = 1; y + 1 < h; ++y)
            for (int x = 1; x + 1 < w; ++x) {
                bool all = true;
                for (int dy = -1; dy <= 1 && all; ++dy)
                    for (int dx = -1; dx <= 1 && all; ++dx) all = points[size_t(y + dy) * size_t(w) + size_t(x + dx)].has_value();
                if (all) inside.push_back({x, y, *points[size_t(y) * size_t(w) + size_t(x)]});
            }
        return inside;
    }

private:
    sandbox::scene::Panel panel_;
    sandbox::OrbitCamera camera_;
    glm::mat4 toWorld_;
};

// ---------------------------------------------------------------- where the shadows are

// A texel of the lab's map is at most about this wide across the light: the light camera is
// fitted around the scene's box (scene.h), whose diagonal the default map's texels share.
inline float texelWidth() { return glm::length(sm::kSceneMax - sm::kSceneMin) / float(sm::kDefaultMapSize); }

// Whether the floor point p is in the ray-cast shadow of a point light at `light`.
inline bool inShadow(const glm::vec3& p, const glm::vec3& light) { return sm::occluded(p, light, sm::kFloorObject); }

// Whether the exact shadow's edge passes within `band` (world units, across the light's ray)
// of the floor point p: p moved by `band` across the ray in any of kBandDirections directions,
// then back onto the floor along the ray, is shadowed otherwise than p.
constexpr int kBandDirections = 8;
inline bool nearShadowEdge(const glm::vec3& p, const glm::vec3& light, float band) {
    const glm::vec3 ray = glm::normalize(light - p);
    const glm::vec3 helper = std::abs(ray.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 a = glm::normalize(glm::cross(ray, helper)), b = glm::cross(ray, a);
    const bool here = inShadow(p, light);
    for (int k = 0; k < kBandDirections; ++k) {
        const float angle = glm::two_pi<float>() * float(k) / float(kBandDirections);
        const glm::vec3 moved = p + band * (std::cos(angle) * a + std::sin(angle) * b);
        const glm::vec3 onFloor = moved - ray * (moved.y / ray.y);
        if (inShadow(onFloor, light) != here) return true;
    }
    return false;
}

// The floor's colour where V = 0: ka Ia alone (scene.h: ka = kd), 8-bit levels.
inline glm::ivec3 floorAmbientLevels() {
    return glm::ivec3(glm::round(sm::kFloorKd * sandbox::scene::kDefaultAmbientIntensity * float(kMaxLevel)));
}
// A pixel of the floor reads as in shadow (V = 0) when every channel is within this of ka Ia;
// the floor's direct light is tens of levels everywhere the tests look.
constexpr int kShadowLevels = 3;
inline bool looksShadowed(const glm::ivec3& colour) {
    const glm::ivec3 off = glm::abs(colour - floorAmbientLevels());
    return std::max({off.x, off.y, off.z}) <= kShadowLevels;
}

// What a view test found wrong, for the hidden diagnosis (which looks at the functions).
struct ShadowViewSeen {
    std::string test;   // what the view test checked
};

// ---------------------------------------------------------------- the slope-scaled bias in the views

// slopeScaledBias = constantBias + slopeBias tan(theta) is never less than constantBias, and
// shadowTest's point moves towards the light by the bias (coords.z - bias > the map's depth),
// so a larger bias can only light more of the floor. In the acne view (its panels: bias 0,
// the constant bias, your slope-scaled bias with the same constant, far too large), the
// lit floor (by ray casting, kAcneBandTexels texels from the shadows' edges left out) that
// the constant-bias panel shows lit must be lit in the slope-scaled panel too, where the
// constant panel shows no acne itself (so that shadowTest takes the bias as the lecture
// does: a mistake there is its own tests'). A slopeScaledBias right in its function tests
// but smaller in the views (a view's uniforms, a view's inputs) fails this.
constexpr int kAcneNoBiasPanel = 0, kAcneConstantPanel = 1, kAcneSlopePanel = 2;
constexpr float kAcneBandTexels = 4.0f;
constexpr float kAcneMostShare = 0.001f;  // of the lit floor in shadow, as NoAcneWithBias allows

// The share of the acne view's panel `index` that shows the lit floor in shadow; `counted`
// the lit floor pixels looked at, `example` the first in shadow. WORLD space points.
inline float acneShareOf(const sandbox::Image& image, int index, int& counted, FloorPixel& example) {
    const glm::vec3 light = directionalLightPosition(sm::kLightDirection);
    const float band = kAcneBandTexels * texelWidth();
    const sandbox::scene::Panel panel = sandbox::scene::panelAt(sm::kAcneLayout, image.width, image.height, index);
    int acne = 0;
    counted = 0;
    for (const FloorPixel& f : FloorView(panel, sm::kAcneEye, sm::kAcneTarget).interior()) {
        if (inShadow(f.point, light) || nearShadowEdge(f.point, light, band)) continue;
        ++counted;
        if (looksShadowed(graded::rgb(image, panel.x + f.x, panel.y + f.y)) && acne++ == 0) example = f;
    }
    return counted ? float(acne) / float(counted) : 0.0f;
}

// "" when the slope-scaled panel is as free of acne as the constant one (or the constant
// one has acne: shadowTest's own tests say why); the failure otherwise.
inline std::string slopeBiasInViewsFailure() {
    sandbox::Image image;
    try {
        image = studentAcneView();
    } catch (const std::exception&) {
        return "";  // the view tests report a shader that does not build or run
    }
    int counted = 0;
    FloorPixel example{-1, -1, glm::vec3(0.0f)};
    const float constant = acneShareOf(image, kAcneConstantPanel, counted, example);
    if (counted == 0 || constant > kAcneMostShare) return "";
    const float slope = acneShareOf(image, kAcneSlopePanel, counted, example);
    if (slope <= constant + kAcneMostShare) return "";
    const sandbox::scene::Panel panel = sandbox::scene::panelAt(sm::kAcneLayout, image.width, image.height, kAcneSlopePanel);
    return "Your slopeScaledBias computes less in the lab's views than in this test: in the acne view your "
           "slope-scaled bias (bottom left) leaves " + grading::str(100.0f * slope) + " % of the lit floor in shadow "
           "(acne, 自遮挡), e.g. " + graded::pixelName(panel.x + example.x, panel.y + example.y, image.height) +
           " (the floor at world (" + grading::str(example.point.x) + ", 0, " + grading::str(example.point.z) +
           ")), where the constant bias alone (top right) leaves " + grading::str(100.0f * constant) +
           " %. bias = constantBias + slopeBias tan(theta) is never less than constantBias, and a larger bias only "
           "lights more of the floor, so a function must compute its formula wherever it runs (nothing in the "
           "uniforms or its inputs may change what it computes); this test cannot count yours.";
}

inline void expectSlopeBiasInViews() {
    static const std::string failure = slopeBiasInViewsFailure();  // once per process: two tests ask
    if (!failure.empty()) ADD_FAILURE() << failure;
}

}  // namespace lab08
