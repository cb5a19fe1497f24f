// Lab 08: a shadow map's depth back to a distance (given, not a student file). A perspective
// (spot) light's map stores NDC depth mapped to [0, 1], which is not linear in distance: this
// undoes the projection. nearFar: the light camera's near and far planes (LIGHT VIEW units).
// Returns the distance from the light along its axis (-z in LIGHT VIEW space).
float lightDistance(float depth, vec2 nearFar) {
    float n = nearFar.x, f = nearFar.y;
    return 2.0 * n * f / (f + n - (2.0 * depth - 1.0) * (f - n));
}
