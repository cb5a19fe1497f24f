// Lab 02 — the Phong specular term, for the view phong_vs_blinn (NOT a student file).
// The lecture: "为什么不直接计算观察角度与镜面反射角度的相似性？也可以，即 Phong 模型" —
// Phong compares the view direction v with the mirror direction R of the light directly.
// Every vector is a unit vector in WORLD space: n the normal, v towards the viewer, l towards
// the light.
//
// Exponent: the caller passes Blinn-Phong's p (times the lab's phong_p_scale, 1 by default).
// With the same p Phong's highlight is smaller: the angle between R and v is about twice the
// angle between n and h, so (R . v)^p falls off like (n . h)^(4p). phong_p_scale = 0.25
// makes the two highlights about the same size.

// Ls = ks (I / r^2) max(0, R . v)^p with R = reflect(-l, n), the mirror direction of l.
vec3 phongSpecular(vec3 ks, float I, float r2, vec3 n, vec3 v, vec3 l, float p) {
    vec3 R = reflect(-l, n);
    return ks * (I / r2) * pow(max(0.0, dot(R, v)), p);
}
