#version 330 core
// Lab 08: one shadow test per pixel (lit.glsl).
#define SHADOW_MODE 1
#include "08_shadow_mapping/lit.glsl"
