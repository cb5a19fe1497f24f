#pragma once
// The uniform names of the lit shaders, as the GLSL spells them, in one place:
// shaders/common/world.vert (model, normal matrix, view, projection),
// shaders/common/shading_inputs.glsl (material, light, ambient light, eye) and
// shaders/common/unlit.frag (colour). Every position is in WORLD space.
namespace sandbox::scene::uniform {

inline constexpr const char* kModel = "uModel";                // mat4, object -> world
inline constexpr const char* kNormalMatrix = "uNormalMatrix";  // mat3, normals object -> world
inline constexpr const char* kView = "uView";                  // mat4, world -> view
inline constexpr const char* kProjection = "uProjection";      // mat4, view -> clip
inline constexpr const char* kEye = "uEye";                    // vec3, the camera's position

inline constexpr const char* kMaterialKa = "uMaterial.ka";  // vec3
inline constexpr const char* kMaterialKd = "uMaterial.kd";  // vec3
inline constexpr const char* kMaterialKs = "uMaterial.ks";  // vec3
inline constexpr const char* kMaterialP = "uMaterial.p";    // float
inline constexpr const char* kLightPosition = "uLight.position";    // vec3
inline constexpr const char* kLightIntensity = "uLight.intensity";  // float, I
inline constexpr const char* kAmbientIntensity = "uAmbientIntensity";  // vec3, I_a

inline constexpr const char* kColour = "uColour";  // vec3, unlit.frag

}  // namespace sandbox::scene::uniform
