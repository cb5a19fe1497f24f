#version 330 core
// Lab 08: the ray-traced visibility (lit.glsl).
#define SHADOW_MODE 4
#include "08_shadow_mapping/lit.glsl"
