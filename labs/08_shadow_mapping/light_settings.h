#pragma once
// Lab 08's --set parameters beyond the lighting ones, read and checked once per frame: which
// light, its size, the shadow map's size, the bias and the PCF kernel (scene.h has the defaults).
#include <string>

#include <glm/glm.hpp>

#include "app/params.h"
#include "light_camera.h"
#include "ray_cast.h"
#include "scene/lighting.h"

namespace shadow_mapping {

enum class LightType { Directional, Spot };
enum class BiasMode { None, Constant, SlopeScaled };

struct LightSettings {
    LightType type = LightType::Directional;
    glm::vec3 towardsLight{0.0f};  // directional: world space, unit
    float lightSize = 0.0f;        // world units; 0: a point light
    int mapSize = 0;
    BiasMode biasMode = BiasMode::SlopeScaled;
    float bias = 0.0f, slopeBias = 0.0f, pcfRadius = 0.0f;
};

void declareLightParams(sandbox::Params& params);
// Throws sandbox::UsageError naming the parameter and what it may be.
LightSettings lightSettings(const sandbox::Params& params);

// The lighting with the light where `settings` puts it: a directional light becomes a point
// light kDirectionalDistance away (scene.h), the spot light stays at the parameters' position.
sandbox::scene::Lighting placeLight(sandbox::scene::Lighting lighting, const LightSettings& settings);

// The light's camera fitted around the scene: the student's functions, or the reference ones.
struct LightCameraFunctions {
    LightCamera (*directional)(glm::vec3, glm::vec3, glm::vec3);
    LightCamera (*spot)(glm::vec3, glm::vec3, glm::vec3);
};
// The student's (light_camera.cpp), or with `solution` or where they are not linked (the
// grader builds the student's C++ on its own) the reference ones.
LightCameraFunctions lightCameraFunctions(bool solution);
LightCamera lightCamera(const LightCameraFunctions& functions, const LightSettings& settings,
                        const sandbox::scene::Lighting& placed);

// The area light of the soft shadows: the spot light's square, facing the scene's centre.
AreaLight areaLight(const sandbox::scene::Lighting& placed, float size);

}  // namespace shadow_mapping
