#pragma once
// Lab 08's C++ task: the light's camera, the one pass 1 (阴影图生成阶段) renders the depth map
// with, fitted around the scene so that nothing is clipped and no texel is wasted. The spaces:
//     WORLD --view--> LIGHT VIEW (the light at the origin looking down -z, +y its up)
//           --projection--> LIGHT CLIP (then / w: NDC, every point the map sees in [-1, 1]^3)
// This file includes only glm and the standard library, so the grader builds yours alone.
#include <glm/glm.hpp>

struct LightCamera {
    glm::mat4 view;        // world -> light view
    glm::mat4 projection;  // light view -> light clip
};

// The up vector both light cameras use for their view: world -z, so that the floor's edges
// along z run up the map and it fills the map well; world +y where the light looks (nearly)
// along z, |forward . z| > kUpSwitch (forward: the unit direction it looks in).
inline constexpr float kUpSwitch = 0.99f;

// A directional light shining from `towardsLight` (a direction, any length, towards the light)
// on the axis-aligned box [sceneMin, sceneMax]:
//   view: glm::lookAt from eye = centre + towardsLight_unit * radius, looking at the box's
//         centre, with the up vector above (radius: half the box's diagonal);
//   projection: glm::ortho(left, right, bottom, top, near, far) with left..right and
//         bottom..top the smallest and largest light-view x and y of the box's 8 corners, and
//         near = -(largest z), far = -(smallest z) of them (light view looks down -z): every
//         corner inside the clip volume, and the box's outline touching all four sides.
LightCamera directionalLightCamera(glm::vec3 towardsLight, glm::vec3 sceneMin, glm::vec3 sceneMax);

// A spot light at `position`, outside the box's bounding sphere (so every corner is in front of
// it), looking at the box's centre:
//   view: glm::lookAt(position, centre, up);
//   projection: glm::perspective(fovY, 1, near, far), square: fovY = 2 atan(t), t the largest
//         of |x / z| and |y / z| over the 8 corners in light view (every corner inside the
//         frustum's sides); near = kSpotNearShare * (the corners' smallest -z), far = the
//         corners' largest -z.
inline constexpr float kSpotNearShare = 0.9f;
LightCamera spotLightCamera(glm::vec3 position, glm::vec3 sceneMin, glm::vec3 sceneMax);

// The reference solution (labs/solutions/08_shadow_mapping/light_camera.cpp, compiled under
// these names), for --solution and for the grader. Weak: a handout has no reference.
[[gnu::weak]] LightCamera referenceDirectionalLightCamera(glm::vec3 towardsLight, glm::vec3 sceneMin, glm::vec3 sceneMax);
[[gnu::weak]] LightCamera referenceSpotLightCamera(glm::vec3 position, glm::vec3 sceneMin, glm::vec3 sceneMax);
