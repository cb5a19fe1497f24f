// Lab 08 — 阴影贴图 Shadow mapping: the light's camera.
// YOUR FILE: fill in the two TODOs (the exact rules: light_camera.h).
//
// Pass 1 renders the scene's depth from the light. Its camera must see everything that can
// cast a shadow into the picture (or a shadow goes missing), and no more (each texel of the
// map covers more of the floor, and the shadow's edge gets blockier: the resolution problem).
//
// Run:   ./sandbox run 08_shadow_mapping --view light_depth   (the map: the whole scene, edge to edge)
// Check: ./sandbox check 8
#include "light_camera.h"

#include <glm/gtc/matrix_transform.hpp>

LightCamera directionalLightCamera(glm::vec3 towardsLight, glm::vec3 sceneMin, glm::vec3 sceneMax) {
    // TODO: lookAt from the centre + towardsLight * radius; ortho fitted to the 8 corners in light view.
    //
    // The starter looks straight down from far above, through a box much too small.
    (void)towardsLight, (void)sceneMin, (void)sceneMax;
    return {glm::lookAt(glm::vec3(0, 50, 0), glm::vec3(0), glm::vec3(0, 0, -1)), glm::ortho(-1.f, 1.f, -1.f, 1.f, 1.f, 2.f)};
}

LightCamera spotLightCamera(glm::vec3 position, glm::vec3 sceneMin, glm::vec3 sceneMax) {
    // TODO: lookAt the box's centre; perspective fitted to the 8 corners.
    (void)position, (void)sceneMin, (void)sceneMax;
    return {glm::lookAt(glm::vec3(0, 50, 0), glm::vec3(0), glm::vec3(0, 0, -1)),
            glm::perspective(glm::radians(10.0f), 1.0f, 1.0f, 2.0f)};
}
