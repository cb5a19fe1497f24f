#version 330 core
// Lab 07: the surface moved along its normal by the height map (displacement mapping).
#define DISPLACED
#include "07_bump_mapping/surface.glsl"
