#version 330 core
// Lab 04, view normals: the normal each shading frequency shades with, as a colour
// n * 0.5 + 0.5 (WORLD space: +x red, +y green, +z blue; (0, 0, 0) is grey).
#include "common/shading_inputs.glsl"
#include "04_shading_frequency/flat_shading.glsl"
#include "04_shading_frequency/phong_shading.glsl"

// The C++ side (labs/04_shading_frequency/scene.h, NormalSource) uses the same numbers.
const int kFaceNormal = 0;          // flat: faceNormal(dFdx(p), dFdy(p))
const int kInterpolatedNormal = 1;  // Gouraud: the vertex normals' colours interpolated = the
                                    // interpolated normal, NOT re-normalised
const int kRenormalisedNormal = 2;  // Phong: interpolatedNormal(interpolated normal)
uniform int uNormalSource;

out vec4 fragColour;

void main() {
    vec3 n;
    if (uNormalSource == kFaceNormal) n = faceNormal(dFdx(vWorldPosition), dFdy(vWorldPosition));
    else if (uNormalSource == kInterpolatedNormal) n = vWorldNormal;
    else n = interpolatedNormal(vWorldNormal);
    fragColour = vec4(n * 0.5 + 0.5, 1.0);
}
