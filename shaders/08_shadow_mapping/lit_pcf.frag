#version 330 core
// Lab 08: PCF (lit.glsl).
#define SHADOW_MODE 2
#include "08_shadow_mapping/lit.glsl"
