#version 330 core
// Lab 06: the metal objects through GL's samplerCube (metal.glsl).
#define ENV_LOOKUP 3
#include "06_environment_mapping/metal.glsl"
