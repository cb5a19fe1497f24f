#version 330 core
// Lab 07: each vertex moved along its normal by the height map (displacement mapping), drawn as
// one point that keeps where it moved to (surface.glsl).
#define DISPLACED
#include "07_bump_mapping/surface.glsl"
