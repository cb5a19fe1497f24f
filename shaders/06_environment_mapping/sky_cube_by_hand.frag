#version 330 core
// Lab 06: the skybox through your cubeLookup() (sky.glsl).
#define ENV_LOOKUP 0
#include "06_environment_mapping/sky.glsl"
