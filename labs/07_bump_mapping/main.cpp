// Lab 07: 凹凸贴图 Bump mapping — a texture stores each point's height above the surface; the
// normal is tilted as if the height were there and used for shading only: height -> normal ->
// shading, no more triangles. The student writes heightDifferences, tangentSpaceNormal,
// tangentFrame, bumpNormal, decodeNormal and displacedPosition in
// shaders/07_bump_mapping/bump_mapping.glsl, and computeTangents in tangents.cpp. The scenes
// are in scene.h (world space; normals perturbed in tangent space).
#include <memory>

#include "app/lab_registry.h"
#include "bump_draw.h"
#include "bump_inputs.h"
#include "scene.h"
#include "scene/shading_lab.h"

namespace {

using namespace sandbox::scene;
using namespace bump_mapping;

class BumpMappingLab : public ShadingLab {
public:
    BumpMappingLab() : ShadingLab(ShadingStage::Ambient, "07_bump_mapping/bumped.frag", "07_bump_mapping/surface.vert") {}

    std::string name() const override { return "07_bump_mapping"; }
    std::string summary() const override {
        return "bump mapping: height -> normal -> shading, tangent frames, normal maps, displacement beside it";
    }
    std::vector<sandbox::View> views() const override {
        return {{"height", "the height map (left) and the wall with no bump: flat Blinn-Phong (right)"},
                {"bump", "the bricks bump-mapped on the wall (its right half's texture mirrored) and the sphere"},
                {"normals", "the sphere's normals as colours: interpolated (left), perturbed (right)"},
                {"normal_map", "the normal map made from the heights | bump-mapped | normal-mapped (--set model)"},
                {"displacement", "bump-mapped (left) and displaced: the vertices really moved (right)"},
                {"silhouette", "the same at the limb: the bump's outline is smooth, the displaced one is not"},
                {"strength", "the bump at kh kn times 0, 0.5, 1, 2 and 4"},
                {"tangent_frame", "your tangents: T red, B green, N blue at every vertex (--set model)"}};
    }

protected:
    sandbox::OrbitCamera defaultCamera(const std::string& view) const override {
        if (view == "height" || view == "bump" || view == "tangent_frame") return {kWallEye, kTarget, kLens};
        if (view == "silhouette") return {kLimbEye, kLimbTarget, kLimbLens};
        return {kSphereEye, kTarget, kLens};
    }
    void declareLabParams(sandbox::Params& params) override { declareInputParams(params); }
    void setupLab(sandbox::App& app) override {
        draw_ = std::make_unique<BumpDraw>(app, litProgram(), meshes());
        inputs_ = std::make_unique<BumpInputs>(app.params(), tangentsFunction(app.options().solution),
                                               [&](const sandbox::Texture2D& h) { return draw_->bakeNormalMap(h); });
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const int w = app.width(), h = app.height();
        if (!inputs_->userNormalMap) draw_->refreshNormalMap(inputs_->normalMap, inputs_->height);
        const BumpDraw& d = *draw_;
        const BumpInputs& in = *inputs_;
        const glm::mat4 identity(1.0f);
        const Look flat{Surface::Flat, nullptr, nullptr, &in.white};
        const Look bumped{Surface::Bumped, &in.height, nullptr, &in.white};
        forEachPanel(viewLayout(view.name), w, h, kClearColour, [&](int i, const Panel& p) {
            if (view.name == "height") {
                if (i == 0) return d.picture(in.height, p);
                d.surface(in.wall, identity, flat, camera, p, lighting);
            } else if (view.name == "bump") {
                d.surface(i == 0 ? in.wall : in.sphereFor(camera, p), identity, bumped, camera, p, lighting);
            } else if (view.name == "normals") {
                Look look = i == 0 ? flat : bumped;
                look.showNormals = true;
                d.surface(in.sphereFor(camera, p), identity, look, camera, p, lighting);
            } else if (view.name == "normal_map") {
                drawNormalMapPanel(i, camera, p, lighting);
            } else if (view.name == "displacement" || view.name == "silhouette") {
                if (i == 0) return d.surface(in.sphereFor(camera, p), identity, bumped, camera, p, lighting);
                d.displaced(in.displacedSphereFor(camera, p), bumped, camera, p, lighting);  // its vertices move
            } else if (view.name == "strength") {
                Look look = bumped;
                look.knScale = kStrengthScales[size_t(i)];
                d.surface(in.smallSphere, identity, look, camera, p, lighting);
            } else {
                drawFramePanel(i, camera, p, lighting);
            }
        });
    }

private:
    void drawNormalMapPanel(int i, const sandbox::OrbitCamera& camera, const Panel& p, Lighting lighting) const {
        const BumpInputs& in = *inputs_;
        if (i == 0) return draw_->picture(in.normalMap, p);
        if (in.userAlbedo) lighting.material.kd = lighting.material.ka = glm::vec3(1.0f);  // the texture's colour
        const Surface middle = in.userNormalMap ? Surface::Flat : Surface::Bumped;
        const Look look{i == 1 ? middle : Surface::NormalMapped, &in.height, &in.normalMap, &in.albedo};
        if (in.model) return draw_->surface(in.model->mesh, in.model->fit, look, camera, p, lighting);
        draw_->surface(in.sphereFor(camera, p), glm::mat4(1.0f), look, camera, p, lighting);
    }
    void drawFramePanel(int i, const sandbox::OrbitCamera& camera, const Panel& p, const Lighting& lighting) const {
        const BumpInputs& in = *inputs_;
        const Look flat{Surface::Flat, nullptr, nullptr, &in.white};
        const glm::mat4 identity(1.0f);
        if (i == 0) {
            draw_->surface(in.wall, identity, flat, camera, p, lighting);
            return draw_->frames(in.wallFrames, identity, camera, p);
        }
        if (in.model) {
            draw_->surface(in.model->mesh, in.model->fit, flat, camera, p, lighting);
            return draw_->frames(in.model->frames, in.model->fit, camera, p);
        }
        draw_->surface(in.frameSphere, identity, flat, camera, p, lighting);
        draw_->frames(in.sphereFrames, identity, camera, p);
    }

    std::unique_ptr<BumpDraw> draw_;
    std::unique_ptr<BumpInputs> inputs_;
};

}  // namespace

SANDBOX_LAB(BumpMappingLab)
