#version 330 core
// Lab 06: the skybox through GL's samplerCube at the rough mip level (sky.glsl).
#define ENV_LOOKUP 4
#include "06_environment_mapping/sky.glsl"
