#version 330 core
// Lab 06: the mirrors through the mirror-ball probe at your mirrorBallUv() (mirror.glsl).
#define ENV_LOOKUP 2
#include "06_environment_mapping/mirror.glsl"
