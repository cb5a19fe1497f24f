#version 330 core
// Lab 08: no shadows (lit.glsl).
#define SHADOW_MODE 0
#include "08_shadow_mapping/lit.glsl"
