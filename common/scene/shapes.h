#pragma once
// The shapes of the lab scenes, in WORLD space, with the model matrices that put the
// project's object-space meshes (geometry/mesh.h) there. A grader's oracle can intersect
// rays with these shapes directly; scene/shape_meshes.h draws them.
#include <glm/glm.hpp>

namespace sandbox::scene {

// The finest tessellation of a sphere (geometry::makeUVSphere): segments around world +y,
// rings pole to pole half as many. A sphere small on the screen gets fewer
// (scene/tessellation.h); this many keeps the drawn sphere within 0.1 % of its radius.
inline constexpr int kSphereSegments = 128;

struct Sphere {
    glm::vec3 centre;  // world space
    float radius;

    glm::mat4 model() const;  // translate(centre) * scale(radius)
};

// A flat rectangle. Made in the x-z plane facing +y (width size.x along x, depth size.y
// along z), turned about world +x by tiltDegrees (positive turns the normal from +y towards
// +z, i.e. towards a camera on +z), then moved so that its centre is `centre`.
struct Quad {
    glm::vec3 centre;  // world space
    glm::vec2 size;    // width (x) and depth (z) before the tilt
    float tiltDegrees = 0.0f;

    glm::mat4 model() const;   // translate(centre) * rotateX(tilt) * scale(size.x, 1, size.y)
    glm::vec3 normal() const;  // world space, unit: (0, cos tilt, sin tilt)
};

// The matrix that takes object-space normals to world space: transpose(inverse(mat3(model))).
glm::mat3 normalMatrix(const glm::mat4& model);

}  // namespace sandbox::scene
