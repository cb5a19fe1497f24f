#include "scene/shading_params.h"

namespace sandbox::scene {

void declareShadingParams(Params& params, ShadingStage stage, const Lighting& defaults) {
    params.declare(param::kKd, defaults.material.kd, "k_d, the diffuse coefficient per RGB channel");
    if (stage >= ShadingStage::Specular) {
        params.declare(param::kKs, defaults.material.ks, "k_s, the specular coefficient per RGB channel");
        params.declare(param::kP, defaults.material.p, "p, the exponent of max(0, n.h)^p (100-200 in Blinn-Phong)",
                       Params::Range{1.0f, 500.0f});
    }
    if (stage >= ShadingStage::Ambient) {
        params.declare(param::kKa, defaults.material.ka, "k_a, the ambient coefficient per RGB channel");
        params.declare(param::kAmbientIntensity, defaults.ambientIntensity, "I_a, the ambient light per RGB channel");
    }
    params.declare(param::kIntensity, defaults.light.intensity,
                   "I, the point light's intensity (a surface at distance r receives I / r^2)");
    params.declare(param::kLightPosition, defaults.light.position,
                   "the light's position in world space (except in views that say they place their own light)");
    params.setDrag(param::kLightPosition, Params::Drag::Point);
}

Lighting shadingFromParams(const Params& params, ShadingStage stage, const Lighting& defaults) {
    Lighting lighting = defaults;
    lighting.material.kd = params.getVec3(param::kKd);
    lighting.light.intensity = params.getFloat(param::kIntensity);
    lighting.light.position = params.getVec3(param::kLightPosition);
    if (stage >= ShadingStage::Specular) {
        lighting.material.ks = params.getVec3(param::kKs);
        lighting.material.p = params.getFloat(param::kP);
    }
    if (stage >= ShadingStage::Ambient) {
        lighting.material.ka = params.getVec3(param::kKa);
        lighting.ambientIntensity = params.getVec3(param::kAmbientIntensity);
    }
    return lighting;
}

}  // namespace sandbox::scene
