#pragma once
// Lab 05's views as its public and hidden graded tests render them (their sizes and --set
// values), and the perspective view's floor ray-cast: the world point, so the uv, that the
// ray through a pixel's centre meets (scene.h's camera, panels and floorUv).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "05_texture_mapping/scene.h"
#include "app/app.h"
#include "harness.h"
#include "image/image.h"
#include "public/lab05_inputs.h"
#include "render_pixels.h"
#include "scene/camera_uniforms.h"

namespace lab05 {

// Every view rendered together at one size (renderViews: one set-up of the lab per process,
// most of a render's time). Portrait panels, so that the perspective view's floor has its near
// edge in the picture: llvmpipe (both back-ends) interpolates `noperspective` outputs wrongly in
// a triangle it clips at the bottom edge (square panels show it: the near triangle black). uv as
// colours in the perspective view (the other views have no such parameter), and no specular
// term (ks = 0): what is left does not depend on the view, so the baked sphere must look as the
// live one. The bake view's texture panel is kBakeMinification times smaller than the texture.
inline constexpr int kBakeMinification = 4;
inline const sandbox::RenderSettings kViews{tmap::kBakeLayout.columns * tmap::kBakeWidth / kBakeMinification, 260,
                                            {"uv_colours=true", "ks=0"}};
inline const std::vector<std::string> kViewsTogether = {"spaces", "textured", "perspective", "filtering", "bake"};
inline constexpr int kAffinePanel = 0, kYourPanel = 1;

// A view as every lab 05 test sees it (rendered with all the others).
inline sandbox::Image labView(const std::string& view, grading::Shaders which) {
    grading::renderViews(kLab, kViewsTogether, which, kViews);
    return grading::renderView(kLab, view, which, kViews);
}
inline sandbox::Image studentView(const std::string& view) { return labView(view, grading::Shaders::Student); }

// A pixel of a panel (row 0 at the bottom) whose centre's ray meets the floor at `point`.
struct FloorPixel {
    int x, y;
    glm::vec3 point;  // world space, y = 0
};

// The floor as one panel of the perspective view shows it: the ray through each pixel centre.
class FloorView {
public:
    explicit FloorView(const sandbox::scene::Panel& panel)
        : panel_(panel),
          toWorld_(glm::inverse(sandbox::scene::fittedProjection(sandbox::scene::kLens, panel.aspect()) *
                                sandbox::OrbitCamera(tmap::kFloorEye, tmap::kFloorTarget, sandbox::scene::kLens).view())) {}

    // Where the ray through the centre of panel pixel (x, y) meets the floor, if it does.
    std::optional<glm::vec3> at(int x, int y) const {
        const std::optional<glm::vec3> p = graded::pixelRayOnGround(toWorld_, panel_.width, panel_.height, x, y);
        const bool onFloor = p && std::abs(p->x) < tmap::kFloorHalfWidth && p->z < tmap::kFloorNear && p->z > tmap::kFloorFar;
        if (!onFloor) return std::nullopt;
        return p;
    }

    // Every `step`-th pixel whose whole 3x3 neighbourhood shows the floor (an edge may be a pixel over).
    std::vector<FloorPixel> interior(int step) const {
        std::vector<FloorPixel> inside;
        for (int y = 1; y + 1 < panel_.height; y += step)
            for (int x = 1; x + 1 < panel_.width; x += step) {
                bool all = true;
                for (int dy = -1; dy <= 1 && all; ++dy)
                    for (int dx = -1; dx <= 1 && all; ++dx) all = at(x + dx, y + dy).has_value();
                if (all) inside.push_back({x, y, *at(x, y)});
            }
        return inside;
    }

private:
    sandbox::scene::Panel panel_;
    glm::mat4 toWorld_;
};

// The colour the uv_colours view gives the floor point p: uv / kFloorTiles (red u, green v, blue 0).
inline glm::ivec3 uvColourLevels(const glm::vec3& p) {
    const glm::vec2 c = glm::clamp(tmap::floorUv(p) / tmap::kFloorTiles, 0.0f, 1.0f);
    return glm::ivec3(glm::round(glm::vec3(c, 0.0f) * float(kMaxLevel)));
}

// What the perspective view test saw, for the hidden diagnosis: the student's panel's pixels
// at the probes, and the affine panel's.
struct FloorSeen {
    std::vector<FloorPixel> wrong;
    std::vector<glm::ivec3> yours, affine;  // at each of `wrong`
};

}  // namespace lab05
