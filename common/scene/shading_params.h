#pragma once
// The --set parameters of the Blinn-Phong labs. Each lab declares the terms it has reached,
// in lecture order: lab 01 the diffuse term (kd, I, light), lab 02 adds the specular term
// (ks, p), lab 03 the ambient term (ka, Ia).
#include "app/params.h"
#include "scene/lighting.h"

namespace sandbox::scene {

enum class ShadingStage { Diffuse = 1, Specular = 2, Ambient = 3 };

// The parameter names, as typed after --set.
namespace param {
inline constexpr const char* kKd = "kd";
inline constexpr const char* kKs = "ks";
inline constexpr const char* kKa = "ka";
inline constexpr const char* kP = "p";
inline constexpr const char* kIntensity = "I";
inline constexpr const char* kAmbientIntensity = "Ia";
inline constexpr const char* kLightPosition = "light";
}  // namespace param

// Declares the parameters of `stage` with the values of `defaults`.
void declareShadingParams(Params& params, ShadingStage stage, const Lighting& defaults);

// The lighting the parameters ask for; what `stage` does not declare keeps `defaults`.
Lighting shadingFromParams(const Params& params, ShadingStage stage, const Lighting& defaults);

}  // namespace sandbox::scene
