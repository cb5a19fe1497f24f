#version 330 core
// Lab 06: the skybox through GL's samplerCube (sky.glsl).
#define ENV_LOOKUP 3
#include "06_environment_mapping/sky.glsl"
