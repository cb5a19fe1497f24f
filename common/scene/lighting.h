#pragma once
// The point light and the material of the Blinn-Phong labs on the C++ side: the mirror of
// shaders/common/blinn_phong_types.glsl, and the setter of the uniforms that hold them
// (declared in shaders/common/shading_inputs.glsl). Every position is in WORLD space.
#include <glm/glm.hpp>

namespace sandbox {
class Program;
}

namespace sandbox::scene {

// A point light of intensity I: a surface at distance r receives I / r^2.
struct PointLight {
    glm::vec3 position;  // world space
    float intensity;     // I
};

// The lecture's surface parameters, per RGB channel, and the exponent p.
struct Material {
    glm::vec3 ka;  // ambient coefficient
    glm::vec3 kd;  // diffuse coefficient
    glm::vec3 ks;  // specular coefficient
    float p;       // shininess exponent (100-200 in Blinn-Phong)
};

// Everything a lit draw depends on besides the geometry and the camera.
struct Lighting {
    Material material;
    PointLight light;
    glm::vec3 ambientIntensity;  // I_a
};

// Sets uMaterial, uLight and uAmbientIntensity (scene/uniform_names.h); the ones the program does not read are
// skipped silently (scene/optional_uniform.h).
void setLighting(const Program& program, const Lighting& lighting);

}  // namespace sandbox::scene
