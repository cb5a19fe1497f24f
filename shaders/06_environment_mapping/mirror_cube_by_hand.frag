#version 330 core
// Lab 06: the mirrors through your cubeLookup() (mirror.glsl).
#define ENV_LOOKUP 0
#include "06_environment_mapping/mirror.glsl"
