// What the lit fragment shaders of the Blinn-Phong labs read: the shading point from
// common/world.vert and the light, material and camera uniforms that common/scene/ sets.
// Every position and vector here is in WORLD space.
#include "common/blinn_phong_types.glsl"

in vec3 vWorldPosition;  // the shading point p
in vec3 vWorldNormal;    // the interpolated normal (not unit length)

uniform Material uMaterial;
uniform PointLight uLight;
uniform vec3 uAmbientIntensity;  // I_a, the ambient light (lab 03)
uniform vec3 uEye;               // the camera's position (labs 02 and later)

// The unit surface normal n (表面法向量): interpolated normals must be re-normalised.
vec3 surfaceNormal() {
    return normalize(vWorldNormal);
}
