#include "scene/shading_lab.h"

#include <map>

#include "gl/gl.h"
#include "scene/sphere_scene.h"

namespace sandbox::scene {

ShadingLab::ShadingLab(ShadingStage stage, std::string fragmentShader, std::string vertexShader,
                       const Lighting& defaults)
    : stage_(stage), defaults_(defaults), fragmentShader_(std::move(fragmentShader)), vertexShader_(std::move(vertexShader)) {}

OrbitCamera ShadingLab::defaultCamera(const std::string&) const { return sphereCamera(); }

void ShadingLab::declareParams(Params& params) {
    declareShadingParams(params, stage_, defaults_);
    declareLabParams(params);
}

void ShadingLab::setup(App& app) {
    lit_ = &app.loadProgram(vertexShader_, fragmentShader_);
    meshes_ = std::make_unique<ShapeMeshes>();
    std::map<std::string, OrbitCamera> cameras;
    for (const View& view : views()) cameras.emplace(view.name, defaultCamera(view.name));
    cameras_.reset(std::move(cameras));
    setupLab(app);
}

void ShadingLab::render(App& app, const View& view) {
    const OrbitCamera& camera = cameras_.select(app, view.name);
    glEnable(GL_DEPTH_TEST);
    draw(app, view, camera, shadingFromParams(app.params(), stage_, defaults_));
}

LitDraw ShadingLab::lit(const OrbitCamera& camera, const Panel& panel, const Lighting& lighting) const {
    return {*lit_, *meshes_, camera, panel.aspect(), lighting};
}

}  // namespace sandbox::scene
