#version 330 core
// Lab 06: the metal objects through GL's samplerCube at the rough mip level (metal.glsl).
#define ENV_LOOKUP 4
#include "06_environment_mapping/metal.glsl"
