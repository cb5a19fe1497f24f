#pragma once
// Lab 05's C++ part: the points and triangles its graded tests (public and hidden) ask
// barycentric() about, and the corner values they ask interpolate() about. Every point is
// built from weights chosen first (p = φ_i a + φ_j b + φ_k c, rounded to float), so a public
// test knows where a point lies without computing a weight; the only thing computed here from
// a triangle is its doubled area, for the tolerance and to check the grader's own cases.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "graded_random.h"

namespace lab05 {

using glm::dvec2;
using glm::dvec3;
using glm::vec2;
using glm::vec3;

constexpr std::uint32_t kBarycentricSeed = 20200318;  // the public tests'; the hidden ones have their own
// Texel coordinates of the largest texture the labs bake (a 4096 x 4096 texture).
constexpr float kLargestTexel = 4096.0f;
// A correct barycentric() in float is off from the exact weights by a few float epsilons
// times the case's condition (weightTolerance); this many allows any order of operations.
// Measured on these cases: signed areas in float (phi_k = 1 - phi_i - phi_j, or its own cross
// product; with or without FMA) reach 0.77 of them, the double reference 0.17.
constexpr double kFloatErrorFactor = 32.0;
constexpr double kFloatEpsilon = FLT_EPSILON;
// Inside and outside points are this far (in weight) from every edge, far above the
// rounding of a point to float, so that the sign of each weight is certain.
constexpr double kSideMargin = 0.05;

enum class Where { Corner, Inside, OnEdge, Outside, Degenerate };

struct PointCase {
    vec2 p, a, b, c;
    dvec3 built;         // the weights p was built from (before rounding to float); 0 when degenerate
    Where where;
    const char* triangle;  // what kind of triangle, in messages: "a triangle in a 4096² texture"
};

// Twice the signed area of (a, b, c) in double, exact for float corners: > 0 counter-clockwise.
inline double doubledArea(const PointCase& c) {
    const dvec2 u = dvec2(c.b) - dvec2(c.a), v = dvec2(c.c) - dvec2(c.a);
    return u.x * v.y - u.y * v.x;
}

// How far a correct float implementation's weights may be from the exact ones: rounding in
// the cross products of the corners seen from p (|corner − p|² at most) and in the whole
// area (the longest edge squared, times the weight it divides), over the doubled area.
inline double weightTolerance(const PointCase& c) {
    const dvec2 p(c.p), corners[] = {dvec2(c.a), dvec2(c.b), dvec2(c.c)};
    double reach = 0.0, edge = 0.0;
    for (int i = 0; i < 3; ++i) {
        reach = std::max(reach, glm::length(corners[i] - p));
        edge = std::max(edge, glm::length(corners[i] - corners[(i + 1) % 3]));
    }
    const double largestWeight = std::max({1.0, std::abs(c.built.x), std::abs(c.built.y), std::abs(c.built.z)});
    return kFloatErrorFactor * kFloatEpsilon * (reach * reach + largestWeight * edge * edge) / std::abs(doubledArea(c));
}

// The farthest corner from p: the scale of the case (a residual in p is measured against it).
inline double reachOf(const PointCase& c) {
    const dvec2 p(c.p);
    return std::max({glm::length(dvec2(c.a) - p), glm::length(dvec2(c.b) - p), glm::length(dvec2(c.c) - p)});
}

// The weights that `got` may be off from `built` by for a point built from them: the float
// implementation's tolerance, and the rounding of the corners and p to float (their largest
// coordinate, a float epsilon, along the longest edge, over the doubled area).
inline double builtTolerance(const PointCase& c) {
    const double largest = std::max({std::abs(c.p.x), std::abs(c.p.y), std::abs(c.a.x), std::abs(c.a.y),
                                     std::abs(c.b.x), std::abs(c.b.y), std::abs(c.c.x), std::abs(c.c.y)});
    return weightTolerance(c) + kFloatErrorFactor * kFloatEpsilon * largest * reachOf(c) / std::abs(doubledArea(c));
}

// The triangles of a kind: corner a in [originLo, originHi]², edges from a of length
// size·[kShortEdge, 1] (the second edge `needle` times shorter), the angle at a in
// [minAngle, π − minAngle], either winding, the corners' roles rotated at random; points
// outside up to `reach` edges away (near ones for thin triangles, whose far weights are large).
struct Shape {
    const char* name;
    float originLo, originHi, sizeLo, sizeHi, minAngle, needle, reach;
};
constexpr float kShortEdge = 0.5f;
constexpr float kPi = 3.14159265f;
// A triangle whose float corners changed its doubled area by more than this share (rounding
// to float, at large coordinates) is drawn again: its shape is not the one chosen.
constexpr double kAreaRoundingShare = 1e-2;

constexpr float kFar = 4.0f, kNear = 1.0f;
inline const Shape kTexture{"a triangle in a 4096² texture", 0.0f, kLargestTexel, 1.0f, 2048.0f, 0.05f, 1.0f, kFar};
inline const Shape kFewTexels{"a triangle of a few texels far from the origin", 2048.0f, kLargestTexel, 0.5f, 4.0f,
                              0.05f, 1.0f, kFar};
inline const Shape kUvSpace{"a small triangle in uv space", 0.0f, 1.0f, 1e-3f, 0.5f, 0.05f, 1.0f, kFar};
inline const Shape kTiny{"a tiny triangle near the origin (doubled area down to 1e-10)", -1e-3f, 1e-3f, 1e-4f, 1e-3f,
                         0.05f, 1.0f, kFar};
inline const Shape kThin{"a thin triangle (an angle of 0.001 to 0.01 radians)", 0.0f, 1024.0f, 16.0f, 1024.0f, 1e-3f,
                         1.0f, kNear};
inline const Shape kNeedle{"a needle (one edge 100 times shorter than the other)", 0.0f, 1024.0f, 16.0f, 1024.0f,
                           0.3f, 1e-2f, kNear};
// Well-shaped ones, whose points' sides are certain (kSideMargin) even at 4096.
inline const Shape kWellShaped{"a well-shaped triangle in a 4096² texture", 0.0f, kLargestTexel, 8.0f, 2048.0f, 0.3f,
                               1.0f, kFar};

class Cases {
public:
    explicit Cases(std::uint32_t seed = kBarycentricSeed) : random_(seed, graded::Random::Floats::Bits) {}

    // A point of a triangle of `shape`, at `where` (Corner, Inside or Outside).
    PointCase point(const Shape& shape, Where where) {
        if (where == Where::Inside) return at(shape, where, inside());
        if (where == Where::Outside) return at(shape, where, outside(shape.reach));
        dvec3 corner(0.0);
        corner[int(random_.uniform(0.0f, 3.0f)) % 3] = 1.0;
        return at(shape, Where::Corner, corner);
    }

    // A point of a well-shaped triangle (kWellShaped) whose side is certain: the rounding of
    // its coordinates to float moves its weights by far less than kSideMargin.
    PointCase sided(Where where) {
        for (;;) {
            const PointCase c = point(kWellShaped, where);
            if (builtTolerance(c) < kSideMargin / 2.0) return c;
        }
    }

    // A point exactly on an edge of a triangle with integer corners (texels), at an eighth
    // along it: the opposite corner's weight is exactly 0.
    PointCase onEdge() {
        for (;;) {
            PointCase c = withCorners(kIntegerTriangle, integerCorner(), integerCorner(), integerCorner());
            if (doubledArea(c) == 0.0) continue;
            const int k = int(random_.uniform(0.0f, 3.0f)) % 3;  // the corner opposite the edge
            const vec2 corners[] = {c.a, c.b, c.c};
            const vec2 from = corners[(k + 1) % 3], to = corners[(k + 2) % 3];
            const int eighths = int(random_.uniform(0.0f, float(kEighths + 1))) % (kEighths + 1);
            const vec2 step = (to - from) / float(kEighths);  // the corners differ by multiples of kEighths
            c.p = from + float(eighths) * step;
            c.built = dvec3(0.0);
            c.built[(k + 1) % 3] = 1.0 - double(eighths) / kEighths;
            c.built[(k + 2) % 3] = double(eighths) / kEighths;
            c.where = Where::OnEdge;
            return c;
        }
    }

    // A triangle of zero area, exactly in float whatever the order of operations: two or three
    // corners at one place, or three corners on a line at integer steps (the products of the
    // cross product are small integers), at texel or uv scale; p anywhere near it.
    PointCase degenerate() {
        const float kind = random_.uniform(0.0f, 4.0f);
        const vec2 a = anywhere();
        vec2 b = anywhere(), c = anywhere();
        const char* name = "a triangle with two corners at one place (zero area)";
        if (kind < 1.0f) c = random_.chance(0.5f) ? a : b;
        else if (kind < 2.0f) b = a;
        else if (kind < 3.0f) b = c = a, name = "a triangle with its three corners at one place (zero area)";
        else {
            const vec2 origin = integerCorner(), direction(step(), step());
            b = origin + float(step()) * direction;
            c = origin + float(step()) * direction;
            PointCase line = withCorners("a triangle with three corners on a line (zero area)", origin, b, c);
            line.p = anywhere();
            return line;
        }
        PointCase d = withCorners(name, a, b, c);
        d.p = random_.chance(0.5f) ? a : anywhere();
        return d;
    }

    // Values at the corners for interpolate(): colours, unit normals, texel or world positions.
    vec3 cornerValue() {
        const float kind = random_.uniform(0.0f, 3.0f);
        if (kind < 1.0f) return random_.colour(0.1f);
        if (kind < 2.0f) return random_.unit();
        return random_.point(kLargestTexel);
    }
    // Weights for interpolate(): inside a triangle (all >= 0), outside (one or two < 0), or a corner.
    dvec3 weights() {
        const float kind = random_.uniform(0.0f, 3.0f);
        if (kind < 1.0f) return inside();
        if (kind < 2.0f) return outside(kFar);
        dvec3 corner(0.0);
        corner[int(random_.uniform(0.0f, 3.0f)) % 3] = 1.0;
        return corner;
    }

    graded::Random& random() { return random_; }

private:
    static constexpr int kEighths = 8;
    static constexpr const char* kIntegerTriangle = "a triangle with integer corners (texel corners)";

    // Weights of a point inside with kSideMargin to every edge.
    dvec3 inside() {
        for (;;) {
            const double s = random_.uniform(0.0f, 1.0f), t = random_.uniform(0.0f, 1.0f);
            const dvec3 w(1.0 - s - t, s, t);
            if (std::min({w.x, w.y, w.z}) >= kSideMargin) return w;
        }
    }
    // Weights of a point outside, kSideMargin beyond an edge, up to `reach` edges away.
    dvec3 outside(float reach) {
        for (;;) {
            const double s = random_.uniform(-reach, reach), t = random_.uniform(-reach, reach);
            const dvec3 w(1.0 - s - t, s, t);
            if (std::min({w.x, w.y, w.z}) <= -kSideMargin) return w;
        }
    }

    PointCase at(const Shape& shape, Where where, const dvec3& w) {
        PointCase c = triangle(shape);
        c.p = vec2(w.x * dvec2(c.a) + w.y * dvec2(c.b) + w.z * dvec2(c.c));
        c.built = w;
        c.where = where;
        if (where != Where::Corner && std::abs(c.p.x) < kRoundingFloor && std::abs(c.p.y) < kRoundingFloor)
            return at(shape, where, w);  // keeps the rounding of p relative
        return c;
    }

    PointCase triangle(const Shape& shape) {
        for (;;) {
            const vec2 a(random_.uniform(shape.originLo, shape.originHi), random_.uniform(shape.originLo, shape.originHi));
            const float l1 = random_.logUniform(shape.sizeLo, shape.sizeHi) * random_.uniform(kShortEdge, 1.0f);
            const float l2 = l1 * shape.needle * random_.uniform(kShortEdge, 1.0f);
            const float angle = random_.uniform(shape.minAngle, kPi - shape.minAngle);
            const float winding = random_.chance(0.5f) ? 1.0f : -1.0f;
            const float first = random_.uniform(0.0f, 2.0f * kPi), second = first + winding * angle;
            const vec2 b = a + l1 * vec2(std::cos(first), std::sin(first));
            const vec2 c = a + l2 * vec2(std::cos(second), std::sin(second));
            PointCase t = withCorners(shape.name, a, b, c);
            const double chosen = double(winding) * double(l1) * double(l2) * std::sin(double(angle));
            if (std::abs(doubledArea(t) - chosen) > kAreaRoundingShare * std::abs(chosen)) continue;
            const int roles = int(random_.uniform(0.0f, 3.0f)) % 3;  // a cyclic turn keeps the winding
            for (int i = 0; i < roles; ++i) t = withCorners(shape.name, t.b, t.c, t.a);
            return t;
        }
    }

    static PointCase withCorners(const char* name, vec2 a, vec2 b, vec2 c) {
        return PointCase{vec2(0.0f), a, b, c, dvec3(0.0), Where::Degenerate, name};
    }
    // A texel corner of the largest texture, on a grid of kEighths texels (so kEighths divides
    // every difference of two, and a point at an eighth of an edge is exact).
    vec2 integerCorner() {
        constexpr float kCells = kLargestTexel / kEighths;
        return float(kEighths) * vec2(std::floor(random_.uniform(0.0f, kCells)), std::floor(random_.uniform(0.0f, kCells)));
    }
    vec2 anywhere() {
        const float extent = random_.chance(0.5f) ? kLargestTexel : 1.0f;
        return {random_.uniform(0.0f, extent), random_.uniform(0.0f, extent)};
    }
    // A small non-zero integer step of a line of corners.
    float step() {
        constexpr float kLargestStep = 12.0f;
        const float s = std::floor(random_.uniform(1.0f, kLargestStep + 1.0f));
        return random_.chance(0.5f) ? s : -s;
    }

    // Below this a point's coordinates are drawn again (a point at the origin of a tiny triangle
    // would round only absolutely).
    static constexpr float kRoundingFloor = 1e-12f;

    graded::Random random_;
};

}  // namespace lab05
