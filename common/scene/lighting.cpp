#include "scene/lighting.h"

#include "scene/optional_uniform.h"
#include "scene/uniform_names.h"

namespace sandbox::scene {

void setLighting(const Program& program, const Lighting& lighting) {
    const Material& m = lighting.material;
    setIfUsed(program, uniform::kMaterialKa, m.ka);
    setIfUsed(program, uniform::kMaterialKd, m.kd);
    setIfUsed(program, uniform::kMaterialKs, m.ks);
    setIfUsed(program, uniform::kMaterialP, m.p);
    setIfUsed(program, uniform::kLightPosition, lighting.light.position);
    setIfUsed(program, uniform::kLightIntensity, lighting.light.intensity);
    setIfUsed(program, uniform::kAmbientIntensity, lighting.ambientIntensity);
}

}  // namespace sandbox::scene
