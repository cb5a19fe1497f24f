#version 330 core
// Lab 08, pass 1: no colour, the depth buffer is the shadow map.
void main() {}
