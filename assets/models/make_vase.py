#!/usr/bin/env python3
"""Writes vase.obj: a lathed vase for lab 05's textured view (./make_vase.py > vase.obj).

A profile radius r(y) turned about +y. u runs once around the axis (0 at +z, growing towards +x,
the seam column written twice so that no triangle's uv wraps), v from the foot (0) to the lip
(1). Normals are the lathe's own (from the profile's slope), triangles counter-clockwise seen
from outside. Object space, +y up, open at the top.
"""
import math

SEGMENTS = 48  # around the axis
RINGS = 32     # foot to lip
HEIGHT = 2.0


def radius(t):
    """The profile: a foot, a round belly, a narrow neck and a flared lip (t from 0 to 1)."""
    return 0.35 + 0.35 * math.sin(math.pi * min(1.0, t * 1.25)) ** 1.5 + 0.18 * max(0.0, t - 0.8) ** 2 * 25


def main():
    print("# lathed vase: ./make_vase.py > vase.obj (assets/models/make_vase.py)")
    dt = 1e-4
    for ring in range(RINGS + 1):
        t = ring / RINGS
        r, y = radius(t), t * HEIGHT
        for seg in range(SEGMENTS + 1):
            a = 2 * math.pi * seg / SEGMENTS
            print(f"v {r * math.sin(a):.6f} {y:.6f} {r * math.cos(a):.6f}")
    for ring in range(RINGS + 1):
        for seg in range(SEGMENTS + 1):
            print(f"vt {seg / SEGMENTS:.6f} {ring / RINGS:.6f}")
    for ring in range(RINGS + 1):
        t = ring / RINGS
        lo, hi = max(0.0, t - dt), min(1.0, t + dt)
        slope = (radius(hi) - radius(lo)) / ((hi - lo) * HEIGHT)
        length = math.hypot(1.0, slope)
        for seg in range(SEGMENTS + 1):
            a = 2 * math.pi * seg / SEGMENTS
            print(f"vn {math.sin(a) / length:.6f} {-slope / length:.6f} {math.cos(a) / length:.6f}")
    row = SEGMENTS + 1
    for ring in range(RINGS):
        for seg in range(SEGMENTS):
            a = ring * row + seg + 1  # OBJ counts from 1
            b, c, d = a + 1, a + row + 1, a + row
            print(f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}")
            print(f"f {a}/{a}/{a} {c}/{c}/{c} {d}/{d}/{d}")


if __name__ == "__main__":
    main()
