#version 330 core
// The cube map unfolded as a cross of 4 x 3 cells (scene.h, kCrossCells): each cell shows a
// face as seen from inside, looking along its axis, through GL's samplerCube.
in vec2 vUv;
uniform samplerCube uEnvCube;
uniform vec3 uClearColour;
out vec4 fragColour;

// For each cell (column, row from the top): the view's forward and up, world space; right is
// cross(forward, up). A zero forward: no face there.
vec3 cellForward(ivec2 cell, out vec3 up) {
    up = vec3(0.0, 1.0, 0.0);
    if (cell == ivec2(1, 0)) { up = vec3(0.0, 0.0, 1.0); return vec3(0.0, 1.0, 0.0); }   // +Y, looking up
    if (cell == ivec2(1, 2)) { up = vec3(0.0, 0.0, -1.0); return vec3(0.0, -1.0, 0.0); } // -Y, looking down
    if (cell.y != 1) return vec3(0.0);
    if (cell.x == 0) return vec3(-1.0, 0.0, 0.0);
    if (cell.x == 1) return vec3(0.0, 0.0, -1.0);
    if (cell.x == 2) return vec3(1.0, 0.0, 0.0);
    return vec3(0.0, 0.0, 1.0);
}

void main() {
    vec2 grid = vec2(vUv.x * 4.0, (1.0 - vUv.y) * 3.0);
    ivec2 cell = ivec2(min(floor(grid), vec2(3.0, 2.0)));
    vec3 up;
    vec3 forward = cellForward(cell, up);
    if (forward == vec3(0.0)) { fragColour = vec4(uClearColour, 1.0); return; }
    vec2 across = (grid - vec2(cell)) * 2.0 - 1.0;  // -1..1, y down
    vec3 d = forward + across.x * cross(forward, up) - across.y * up;
    fragColour = vec4(texture(uEnvCube, d).rgb, 1.0);
}
