#version 330 core
// Lab 08: the difference between PCSS and the ray-traced visibility (lit.glsl).
#define SHADOW_MODE 5
#include "08_shadow_mapping/lit.glsl"
