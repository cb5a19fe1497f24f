#version 330 core
// Lab 07: the surface where it is (bump and normal mapping leave the geometry alone).
#include "07_bump_mapping/surface.glsl"
