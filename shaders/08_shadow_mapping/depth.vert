#version 330 core
// Lab 08, pass 1 (阴影图生成阶段): object space -> world -> LIGHT CLIP space; only the depth
// is kept (Z-buffer, no shading).
layout(location = 0) in vec3 aPosition;  // object space

uniform mat4 uModel;           // object -> world
uniform mat4 uLightView;       // world -> light view
uniform mat4 uLightProjection; // light view -> light clip

void main() {
    gl_Position = uLightProjection * uLightView * uModel * vec4(aPosition, 1.0);
}
