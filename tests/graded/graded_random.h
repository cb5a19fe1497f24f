#pragma once
// One deterministic input generator for every lab's graded tests, so that they draw their inputs alike.
#include <cmath>
#include <cstdint>
#include <random>

#include <glm/glm.hpp>

namespace graded {

// Inputs from a fixed seed (std::mt19937 is specified exactly). How its numbers become floats
// and unit vectors is chosen per lab: each choice gives other values, and a lab's inputs (and
// so its scores) are those of the choice it was written with.
class Random {
public:
    enum class Floats {
        Library,  // std::uniform_real_distribution
        Bits,     // the top 24 bits of a number: the same with every C++ library
    };
    enum class Units {  // both uniform on the unit sphere
        Ball,    // a point of the unit ball, not too near its centre, pushed out to the sphere
        Angles,  // a height z and an angle around the z axis
    };
    explicit Random(std::uint32_t seed, Floats floats = Floats::Library, Units units = Units::Ball)
        : engine_(seed), floats_(floats), units_(units) {}

    float uniform(float lo, float hi) {
        if (floats_ == Floats::Bits) return lo + (hi - lo) * float(engine_() >> 8) / float(1u << 24);
        return std::uniform_real_distribution<float>(lo, hi)(engine_);
    }
    float logUniform(float lo, float hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
    int index(int count) { return std::uniform_int_distribution<int>(0, count - 1)(engine_); }
    glm::vec3 point(float extent) {
        return {uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent)};
    }
    glm::vec3 unit() {
        if (units_ == Units::Angles) {
            const float z = uniform(-1.0f, 1.0f), phi = uniform(0.0f, 2.0f * kPi), s = std::sqrt(1.0f - z * z);
            return {s * std::cos(phi), s * std::sin(phi), z};
        }
        for (;;) {
            const glm::vec3 d = point(1.0f);
            const float len = glm::length(d);
            if (len > 0.1f && len <= 1.0f) return d / len;
        }
    }
    // A unit vector perpendicular to the unit vector `axis`, in a random direction.
    glm::vec3 perpendicular(const glm::vec3& axis) {
        glm::vec3 t = glm::cross(axis, unit());
        while (glm::length(t) < 0.1f) t = glm::cross(axis, unit());
        return glm::normalize(t);
    }
    // A colour per RGB channel in [0, hi], each channel 0 with probability zeroChance.
    glm::vec3 colour(float zeroChance, float hi = 1.0f) {
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) c[i] = chance(zeroChance) ? 0.0f : uniform(0.0f, hi);
        return c;
    }

private:
    static constexpr float kPi = 3.14159265f;
    std::mt19937 engine_;
    Floats floats_;
    Units units_;
};

}  // namespace graded
