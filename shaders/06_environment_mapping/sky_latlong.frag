#version 330 core
// Lab 06: the skybox through the lat-long map at your latLongUv() (sky.glsl).
#define ENV_LOOKUP 1
#include "06_environment_mapping/sky.glsl"
