#version 330 core
// Lab 06: the mirrors through the lat-long map at your latLongUv() (mirror.glsl).
#define ENV_LOOKUP 1
#include "06_environment_mapping/mirror.glsl"
