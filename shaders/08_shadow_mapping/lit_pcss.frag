#version 330 core
// Lab 08: PCSS (lit.glsl).
#define SHADOW_MODE 3
#include "08_shadow_mapping/lit.glsl"
