#pragma once
// Lab 04's scenes as its public and hidden graded tests both read them: every triangle of a
// view (scene.h) ray-cast here, so that each probe pixel knows its triangle, its barycentric
// weights and its world position; a render compared with the reference render at those pixels;
// and what a public test saw, for its hidden diagnosis (grading/diagnosis.h). Nothing here
// shades: no face normal, no Blinn-Phong (the reference render has the expected colours).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "04_shading_frequency/scene.h"
#include "geometry/mesh.h"
#include "harness.h"
#include "image/image.h"
#include "scene/camera_uniforms.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace lab04 {

namespace sc = sandbox::scene;
namespace sf = shading_frequency;
using sandbox::Image;

constexpr int kRounding = 2;                  // 8-bit levels between two colours of a pixel
constexpr int kFlatSpread = 2;                // a flat triangle's colours: ±1/255
constexpr size_t kLeastProbes = 200;          // the tests themselves must see enough pixels ...
constexpr size_t kLeastHighlightPixels = 50;  // ... and of the highlight
constexpr float kHighlightContrast = 0.2f;    // Phong above Gouraud, per channel, where the highlight is
constexpr int kMaxLevel = 255;
constexpr float kParallel = 1e-12f;           // |det| of a ray parallel to a triangle

// What a view draws, in world space (scene.h): the mesh, the camera and the light's position
// (every view has the default material, light intensity and ambient light).
struct Scene {
    sandbox::MeshData mesh;
    sandbox::OrbitCamera camera;
    glm::vec3 lightPosition;
};
// flat, gouraud, phong: the sphere of kSingleTessellation in one square panel.
inline Scene sphereScene() {
    return {sandbox::makeUVSphere(sc::kSphere.radius, sf::kSingleTessellation.segments, sf::kSingleTessellation.rings),
            sc::sphereCamera(), sc::kDefaultLightPosition};
}
// highlight: its triangle, in each of two square panels.
inline Scene highlightScene() {
    return {sf::highlightTriangle(), sandbox::OrbitCamera(sf::kHighlightEye, sf::kHighlightTarget, sc::kLens),
            sf::kHighlightLightPosition};
}

// Where the ray through the centre of a panel's pixel first meets a triangle.
struct Hit {
    int x = 0, y = 0;       // in the panel, row 0 at the bottom
    int triangle = -1;      // none
    glm::vec3 phi{0.0f};    // the triangle's barycentric weights there (perspective-correct)
    glm::vec3 point{0.0f};  // world space
    float distance = 0.0f;
};

// Möller–Trumbore: the distance along dir and the weights of (a, b, c), if the ray hits.
inline bool intersect(const glm::vec3& origin, const glm::vec3& dir, const glm::vec3& a, const glm::vec3& b,
                      const glm::vec3& c, float& distance, glm::vec3& phi) {
    const glm::vec3 e1 = b - a, e2 = c - a, q = glm::cross(dir, e2);
    const float det = glm::dot(e1, q);
    if (std::abs(det) < kParallel) return false;
    const glm::vec3 s = origin - a, r = glm::cross(s, e1);
    const float u = glm::dot(s, q) / det, v = glm::dot(dir, r) / det;
    if (u < 0.0f || v < 0.0f || u + v > 1.0f) return false;
    distance = glm::dot(e2, r) / det;
    phi = {1.0f - u - v, u, v};
    return distance > 0.0f;
}

// Every pixel of a width x height panel, the nearest triangle (the scenes are a closed sphere
// seen from outside and one triangle facing the camera: the nearest is the one GL shows); each
// triangle is tried on the pixels of its screen bounding box only.
inline std::vector<Hit> rayCast(const Scene& scene, int width, int height) {
    const glm::mat4 viewProjection =
        sc::fittedProjection(scene.camera.lens(), float(width) / float(height)) * scene.camera.view();
    const glm::mat4 toWorld = glm::inverse(viewProjection);
    const glm::vec3 eye = scene.camera.eye();
    std::vector<Hit> hits(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) hits[size_t(y * width + x)].x = x, hits[size_t(y * width + x)].y = y;
    const auto& P = scene.mesh.positions;
    const auto& I = scene.mesh.indices;
    for (size_t t = 0; t < I.size() / 3; ++t) {
        const glm::vec3 a = P[I[3 * t]], b = P[I[3 * t + 1]], c = P[I[3 * t + 2]];
        glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
        for (const glm::vec3& v : {a, b, c}) {
            const glm::vec4 clip = viewProjection * glm::vec4(v, 1.0f);
            const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(width, height);
            lo = glm::min(lo, pixel), hi = glm::max(hi, pixel);
        }
        for (int y = std::max(0, int(lo.y) - 1); y <= std::min(height - 1, int(hi.y) + 1); ++y)
            for (int x = std::max(0, int(lo.x) - 1); x <= std::min(width - 1, int(hi.x) + 1); ++x) {
                const glm::vec2 ndc{2.0f * (float(x) + 0.5f) / float(width) - 1.0f,
                                    2.0f * (float(y) + 0.5f) / float(height) - 1.0f};
                const glm::vec4 far = toWorld * glm::vec4(ndc, 1.0f, 1.0f);
                const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - eye);
                float distance;
                glm::vec3 phi;
                Hit& h = hits[size_t(y * width + x)];
                if (!intersect(eye, dir, a, b, c, distance, phi) || (h.triangle >= 0 && distance >= h.distance))
                    continue;
                h.triangle = int(t), h.phi = phi, h.point = eye + distance * dir, h.distance = distance;
            }
    }
    return hits;
}

// The pixels whose whole 3x3 neighbourhood lies in one triangle: away from the edges, where
// GL and this ray-caster may disagree by a pixel.
inline std::vector<Hit> interiorPixels(const Scene& scene, int width, int height) {
    const std::vector<Hit> hits = rayCast(scene, width, height);
    std::vector<Hit> inside;
    for (const Hit& h : hits) {
        if (h.triangle < 0 || h.x == 0 || h.y == 0 || h.x == width - 1 || h.y == height - 1) continue;
        bool same = true;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                same = same && hits[size_t((h.y + dy) * width + h.x + dx)].triangle == h.triangle;
        if (same) inside.push_back(h);
    }
    return inside;
}

// The lower-left corner of a panel of the highlight view.
inline glm::ivec2 panelOrigin(int index, const sandbox::RenderSettings& highlightView) {
    const sc::Panel p = sc::panelAt(sf::kHighlightLayout, highlightView.width, highlightView.height, index);
    return {p.x, p.y};
}

// ---- 8-bit colours

inline glm::ivec3 rgb(const Image& image, int x, int y) { return glm::ivec3(glm::vec3(image.at(x, y))); }
inline glm::ivec3 rgb(const Image& image, const glm::ivec2& origin, const Hit& h) {
    return rgb(image, origin.x + h.x, origin.y + h.y);
}
inline bool within(const glm::ivec3& a, const glm::ivec3& b, int tolerance) {
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::ivec3(tolerance)));
}
inline std::string levels(const glm::ivec3& c) {
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

// What a public test of a render saw: the scene, the student's render (or one panel of it, at
// `origin`) and the probe pixels where it differs from the reference, for its hidden diagnosis.
struct RenderSeen {
    const Scene& scene;
    const Image& image;
    glm::ivec2 origin;
    const std::vector<const Hit*>& wrong;
};

// What a public test of a GLSL function saw: the cases and the student's results.
struct FunctionSeen {
    const std::vector<grading::GpuCase>& cases;
    const std::vector<glm::vec4>& got;
};

}  // namespace lab04
