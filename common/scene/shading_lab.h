#pragma once
// The base of the Blinn-Phong labs (01_diffuse, 02_specular, 03_ambient, and later labs that
// shade the same way): one lit program (common/world.vert, or the lab's own, + the lab's fragment shader), the
// shape meshes, one orbit camera per view, and the lighting from the --set parameters of
// the lab's stage. A lab adds its name, its views and draw(); everything else is here, so
// its main.cpp shows only what it teaches.
#include <memory>
#include <string>

#include "app/app.h"
#include "scene/lit_draw.h"
#include "scene/panels.h"
#include "scene/shading_params.h"
#include "scene/sphere_scene.h"
#include "scene/view_cameras.h"

namespace sandbox::scene {

class ShadingLab : public Lab {
public:
    void declareParams(Params& params) final;
    void setup(App& app) final;
    void render(App& app, const View& view) final;

protected:
    // The lit program is vertexShader + fragmentShader (root-relative shader paths); the
    // parameters start from `defaults` (the sphere scene's light and material unless a lab's
    // scene needs its own).
    ShadingLab(ShadingStage stage, std::string fragmentShader, std::string vertexShader = kWorldVertexShader,
               const Lighting& defaults = kDefaultLighting);

    // The camera `view` starts from: the sphere scene's (scene/sphere_scene.h) unless a lab
    // says otherwise.
    virtual OrbitCamera defaultCamera(const std::string& view) const;
    // A lab's own parameters and GL resources, besides the shared ones.
    virtual void declareLabParams(Params&) {}
    virtual void setupLab(App&) {}
    // Draws `view` with the screen bound and the depth test on; `camera` is the view's
    // orbit camera, `lighting` what the parameters say.
    virtual void draw(const App& app, const View& view, const OrbitCamera& camera, const Lighting& lighting) = 0;

    // A lit draw on the lab's program in `panel`.
    LitDraw lit(const OrbitCamera& camera, const Panel& panel, const Lighting& lighting) const;
    const Program& litProgram() const { return *lit_; }
    const ShapeMeshes& meshes() const { return *meshes_; }

private:
    ShadingStage stage_;
    Lighting defaults_;
    std::string fragmentShader_;
    std::string vertexShader_;
    Program* lit_ = nullptr;
    std::unique_ptr<ShapeMeshes> meshes_;
    ViewCameras cameras_;
};

}  // namespace sandbox::scene
