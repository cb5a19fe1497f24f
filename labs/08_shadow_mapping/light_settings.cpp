#include "light_settings.h"

#include "core/error.h"
#include "scene.h"

// The lab program links the student's light_camera.cpp; the grader links this lab without it.
// Weak, so that both link: where no definition is linked, the reference is used.
[[gnu::weak]] LightCamera directionalLightCamera(glm::vec3 towardsLight, glm::vec3 sceneMin, glm::vec3 sceneMax);
[[gnu::weak]] LightCamera spotLightCamera(glm::vec3 position, glm::vec3 sceneMin, glm::vec3 sceneMax);

namespace shadow_mapping {
namespace {

constexpr const char* kLightType = "light_type";
constexpr const char* kLightDir = "light_dir";
constexpr const char* kLightSize = "light_size";
constexpr const char* kMapSize = "map_size";
constexpr const char* kBiasMode = "bias_mode";
constexpr const char* kBias = "bias";
constexpr const char* kSlopeBias = "slope_bias";
constexpr const char* kPcf = "pcf";
// GL guarantees depth textures this large (GL 3.3: MAX_TEXTURE_SIZE >= 1024); llvmpipe has 16384.
constexpr int kMaxMapSize = 8192;

[[noreturn]] void invalid(const std::string& name, const std::string& rule) {
    throw sandbox::UsageError("--set " + name + ": " + rule);
}

const glm::vec3 kSceneCentre = 0.5f * (kSceneMin + kSceneMax);

}  // namespace

LightCameraFunctions lightCameraFunctions(bool solution) {
    if (solution || !directionalLightCamera || !spotLightCamera)
        return {referenceDirectionalLightCamera, referenceSpotLightCamera};
    return {directionalLightCamera, spotLightCamera};
}

void declareLightParams(sandbox::Params& params) {
    params.declare(kLightType, std::string("directional"), "directional (orthographic light camera) or spot (perspective)");
    params.declare(kLightDir, kLightDirection, "directional: the direction towards the light (world space)");
    params.setDrag(kLightDir, sandbox::Params::Drag::Direction);
    params.declare(kLightSize, kDefaultLightSize, "the area light's side (world units) for soft and ray_traced; 0: a point light");
    params.declare(kMapSize, kDefaultMapSize, "the shadow map's size in texels (square)",
                   sandbox::Params::Range{16.0f, 4096.0f});
    params.declare(kBiasMode, std::string("slope"), "none, constant (bias) or slope (bias + slope_bias tan(theta))");
    params.declare(kBias, kDefaultBias, "the constant bias, in shadow-map depth (0..1)",
                   sandbox::Params::Range{0.0f, 0.02f});
    params.declare(kSlopeBias, kDefaultSlopeBias, "the slope-scaled bias's factor on tan(theta)",
                   sandbox::Params::Range{0.0f, 0.02f});
    params.declare(kPcf, kDefaultPcfRadius, "PCF's kernel radius in texels (result view)",
                   sandbox::Params::Range{0.0f, 5.0f});
}

LightSettings lightSettings(const sandbox::Params& params) {
    LightSettings s;
    const std::string& type = params.getString(kLightType);
    if (type == "directional") s.type = LightType::Directional;
    else if (type == "spot") s.type = LightType::Spot;
    else invalid(kLightType, "must be directional or spot, got '" + type + "'");
    const glm::vec3 dir = params.getVec3(kLightDir);
    if (!(glm::length(dir) > 0.0f)) invalid(kLightDir, "must not be zero");
    if (dir.y <= 0.0f) invalid(kLightDir, "must point upwards (y > 0): the light shines on the floor from above");
    s.towardsLight = glm::normalize(dir);
    s.lightSize = params.getFloat(kLightSize);
    if (!(s.lightSize >= 0.0f)) invalid(kLightSize, "must be 0 or more");
    s.mapSize = params.getInt(kMapSize);
    if (s.mapSize < 1 || s.mapSize > kMaxMapSize) invalid(kMapSize, "must be 1.." + std::to_string(kMaxMapSize));
    const std::string& mode = params.getString(kBiasMode);
    if (mode == "none") s.biasMode = BiasMode::None;
    else if (mode == "constant") s.biasMode = BiasMode::Constant;
    else if (mode == "slope") s.biasMode = BiasMode::SlopeScaled;
    else invalid(kBiasMode, "must be none, constant or slope, got '" + mode + "'");
    s.bias = params.getFloat(kBias);
    s.slopeBias = params.getFloat(kSlopeBias);
    s.pcfRadius = params.getFloat(kPcf);
    if (!(s.bias >= 0.0f) || !(s.slopeBias >= 0.0f) || !(s.pcfRadius >= 0.0f))
        invalid(s.bias < 0.0f ? kBias : s.slopeBias < 0.0f ? kSlopeBias : kPcf, "must be 0 or more");
    return s;
}

sandbox::scene::Lighting placeLight(sandbox::scene::Lighting lighting, const LightSettings& settings) {
    if (settings.type == LightType::Directional) {
        lighting.light.position = kSceneCentre + kDirectionalDistance * settings.towardsLight;
        lighting.light.intensity = kDirectionalIrradiance * kDirectionalDistance * kDirectionalDistance;
    }
    return lighting;
}

LightCamera lightCamera(const LightCameraFunctions& functions, const LightSettings& settings,
                        const sandbox::scene::Lighting& placed) {
    if (settings.type == LightType::Directional) return functions.directional(settings.towardsLight, kSceneMin, kSceneMax);
    const float radius = 0.5f * glm::length(kSceneMax - kSceneMin);
    if (!(glm::distance(placed.light.position, kSceneCentre) > radius))
        invalid("light", "the spot light must be outside the scene's bounding sphere (farther than " +
                             std::to_string(radius) + " from its centre)");
    return functions.spot(placed.light.position, kSceneMin, kSceneMax);
}

AreaLight areaLight(const sandbox::scene::Lighting& placed, float size) {
    return {placed.light.position, kSceneCentre, size};
}

}  // namespace shadow_mapping
