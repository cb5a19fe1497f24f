// Lab 05 — 纹理映射 Texture mapping. YOUR FILE: fill in the four TODOs.
//
// Every point of a surface has a point of a 2D image, the texture, given by its texture
// coordinates uv (纹理坐标): (0, 0) is the image's bottom-left corner, (1, 1) its top-right,
// texture space. Inside a triangle, uv comes from the three corners' uv with barycentric
// weights (重心坐标), like every other attribute, so the surface can look up its own colour:
// kd = texture(uv).
//
// Run:   ./sandbox run 05_texture_mapping --view textured       (and --view perspective, filtering)
// Check: ./sandbox check 5

// kd (漫反射系数) of the shading point: the texture's colour at its interpolated uv.
vec3 textureKd(sampler2D albedo, vec2 uv) {
    // TODO: look the colour up in the texture at uv: texture(albedo, uv).rgb
    //       (GL's filtering and wrapping apply; uv needs no flipping: v = 0 is the image's
    //       bottom row, as the texture was uploaded).
    //       The starter shows uv itself as a colour (u red, v green): the coordinates are
    //       there, the texture is not looked up yet.
    return vec3(uv, 0.0);
}

// Bilinear interpolation (双线性插值) BY HAND, from the four nearest texels (texelFetch), with
// the wrap of GL_REPEAT; what GL_LINEAR does. For a size W x H texture:
//   - texel (i, j) is the square [i, i+1] x [j, j+1] of st = uv * (W, H): its CENTRE is at
//     st = (i + 0.5, j + 0.5), so measure from the centres: st' = uv * (W, H) - 0.5;
//   - the four neighbours are i0 = floor(st'), i0 + (1, 0), i0 + (0, 1), i0 + (1, 1), and the
//     weights are the fraction f = st' - i0 (fract): f.x towards +x, f.y towards +y:
//       lerp(lerp(t00, t10, f.x), lerp(t01, t11, f.x), f.y)      (mix(a, b, t) = a + t (b - a));
//   - GL_REPEAT wraps a texel index i into 0..W-1: i mod W, positive even for negative i
//     (use the float mod(), not %, which GLSL leaves undefined for negative numbers).
vec4 bilinear(sampler2D image, vec2 uv) {
    ivec2 size = textureSize(image, 0);
    // TODO: the four texels around uv, weighted as above.
    //       The starter returns the ONE texel that contains uv (nearest, GL_NEAREST): blocky.
    ivec2 texel = ivec2(mod(floor(uv * vec2(size)), vec2(size)));
    return texelFetch(image, texel, 0);
}

// Perspective-correct interpolation (透视校正插值), by hand. The rasteriser's barycentric
// weights (alpha, beta, gamma) are measured on the SCREEN; a projected triangle's screen
// weights are not its weights in the world, so interpolating uv with them bends a texture
// (affine mapping). What IS linear on the screen is uv / w and 1 / w, where w is the clip-space
// w of a vertex (its distance in front of the camera, -z in view space). So:
//   vertex shader:   pass uv / w and 1 / w, interpolated with `noperspective` (screen weights);
//   fragment shader: uv = (uv / w)_interpolated / (1 / w)_interpolated
//                       = sum(phi_i uv_i / w_i) / sum(phi_i / w_i).

// In the vertex shader: what to interpolate linearly on the screen, from the vertex's uv and its
// clip-space w (gl_Position.w).
vec3 perspectiveVarying(vec2 uv, float w) {
    // TODO: vec3(uv / w, 1 / w)
    //       The starter passes uv itself (and 1): uv is then interpolated on the screen, affine.
    return vec3(uv, 1.0);
}

// In the fragment shader: the perspective-correct uv from the interpolated perspectiveVarying().
vec2 perspectiveCorrect(vec3 interpolated) {
    // TODO: divide the interpolated uv / w by the interpolated 1 / w.
    //       The starter takes the first two components as they are.
    return interpolated.xy;
}
