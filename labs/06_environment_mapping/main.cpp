// Lab 06: 环境光贴图 Environment mapping — the light from every direction stored in a texture
// and looked up by direction: a mirror without ray tracing. The student writes
// reflectDirection, latLongUv, mirrorBallUv, cubeFace and cubeFaceUv in
// shaders/06_environment_mapping/environment.glsl, and cubeFaceDirection/cubeFacesFromLatLong
// in cube_from_latlong.cpp. The scenes are in scene.h; every direction is in world space.
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "app/lab_registry.h"
#include "cube_from_latlong.h"
#include "env_draw.h"
#include "environments.h"
#include "gl/gl.h"
#include "scene.h"
#include "scene/mesh_draw.h"
#include "scene/shading_lab.h"
#include "texture/procedural.h"

// The lab program links the student's cube_from_latlong.cpp; the grader links this lab without
// it (it builds the student's C++ on its own). Weak, so that both link: where no definition is
// linked, the reference is used.
[[gnu::weak]] std::array<sandbox::Image, sandbox::CubeMap::kFaces> cubeFacesFromLatLong(const sandbox::Image& latLong,
                                                                                      int faceSize);

namespace {

using namespace sandbox::scene;
using namespace environment_mapping;

constexpr const char* kEnvParam = "env";
constexpr const char* kExposureParam = "exposure";

FacesFromLatLong facesFunction(const sandbox::App& app) {
    if (app.options().solution || !cubeFacesFromLatLong) return referenceCubeFacesFromLatLong;
    return cubeFacesFromLatLong;
}

class EnvironmentMappingLab : public ShadingLab {
public:
    EnvironmentMappingLab() : ShadingLab(ShadingStage::Ambient, kMirrorCubeByHandShader) {}

    std::string name() const override { return "06_environment_mapping"; }
    std::string summary() const override {
        return "environment mapping: mirrors through the cube map, the lat-long map and a mirror-ball probe";
    }
    std::vector<sandbox::View> views() const override {
        return {{"skybox", "the environment behind the scene: the cube map made by your C++"},
                {"mirror_cube", "a mirror sphere and torus through your cube-map lookup by hand"},
                {"mirror_latlong", "the same through the lat-long (spherical) map"},
                {"mirror_probe", "the mirror-ball probe (left) and the mirrors through it (right)"},
                {"distortion", "equal solid-angle cells: the lat-long map (left) stretches them, the cube (right) less"},
                {"faces", "the labelled room from inside: your face rule (left), GL's (right)"},
                {"metal", "Blinn-Phong + ks * reflection: polished (left), rough, a blurred mip level (right)"}};
    }

protected:
    sandbox::OrbitCamera defaultCamera(const std::string& view) const override {
        if (view == "faces") return {kFacesEye, kFacesLookAt, kFacesLens};
        return {kMirrorEye, kMirrorTarget, kLens};
    }
    void declareLabParams(sandbox::Params& params) override {
        params.declare(kEnvParam, std::string(), "a lat-long panorama file (.hdr, .exr, .png, .jpg; empty: the outdoor one)");
        params.declare(kExposureParam, 0.0f, "for .hdr and .exr panoramas: brighter by 2^exposure before tone mapping",
                       sandbox::Params::Range{-4.0f, 4.0f});
    }
    void setupLab(sandbox::App& app) override {
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // filter across face edges, no seams
        draw_ = std::make_unique<EnvDraw>(app, litProgram());
        const std::string& env = app.params().getString(kEnvParam);
        const sandbox::Image panorama =
            env.empty() ? makeOutdoorPanorama() : loadPanorama(env, app.params().getFloat(kExposureParam));
        const FacesFromLatLong faces = facesFunction(app);
        outdoor_ = std::make_unique<GpuEnvironment>(panorama, faces, env.empty() ? kFaceSize : kUserFaceSize);
        cells_ = std::make_unique<GpuEnvironment>(makeEqualAreaCells(), faces, kFaceSize);
        room_ = std::make_unique<GpuEnvironment>(sandbox::makeLabelledCubeFaces(kRoomFaceSize));
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const int w = app.width(), h = app.height();
        const EnvDraw& d = *draw_;
        const PanelLayout one{1, 1};
        if (view.name == "skybox") {
            forEachPanel(one, w, h, kClearColour, [&](int, const Panel& p) { d.sky(*outdoor_, Lookup::Cube, camera, p); });
        } else if (view.name == "mirror_cube" || view.name == "mirror_latlong") {
            const Lookup lookup = view.name == "mirror_cube" ? Lookup::CubeByHand : Lookup::LatLong;
            forEachPanel(one, w, h, kClearColour, [&](int, const Panel& p) { d.mirrors(*outdoor_, lookup, camera, p); });
        } else if (view.name == "mirror_probe") {
            forEachPanel(kProbeLayout, w, h, kClearColour, [&](int i, const Panel& p) {
                if (i == 0) return d.picture(outdoor_->probe, p);
                d.mirrors(*outdoor_, Lookup::Probe, camera, p);
            });
        } else if (view.name == "distortion") {
            forEachPanel(kDistortionLayout, w, h, kClearColour, [&](int i, const Panel& p) {
                if (i == 0) return d.picture(cells_->latLong, p);
                d.cross(*cells_, p);
            });
        } else if (view.name == "faces") {
            forEachPanel(kFacesLayout, w, h, kClearColour, [&](int i, const Panel& p) {
                d.sky(*room_, i == 0 ? Lookup::CubeByHand : Lookup::Cube, camera, p);
                d.crossHair(p);
            });
        } else {
            forEachPanel(kMetalLayout, w, h, kClearColour, [&](int i, const Panel& p) {
                d.metal(*outdoor_, i == 0 ? Lookup::Cube : Lookup::CubeAtLod, camera, p, lighting);
            });
        }
    }

private:
    std::unique_ptr<EnvDraw> draw_;
    std::unique_ptr<GpuEnvironment> outdoor_, cells_, room_;
};

}  // namespace

SANDBOX_LAB(EnvironmentMappingLab)
