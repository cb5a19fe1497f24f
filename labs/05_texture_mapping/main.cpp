// Lab 05: 纹理映射 Texture mapping — every surface point has a point of a 2D image, found by
// barycentric interpolation of the triangle's texture coordinates. The student writes
// textureKd, bilinear, perspectiveVarying and perspectiveCorrect in
// shaders/05_texture_mapping/texture_mapping.glsl, and barycentric/interpolate in
// barycentric.cpp. The scenes are in scene.h (world space; uv in texture space).
#include <memory>

#include "app/lab_registry.h"
#include "bake.h"
#include "barycentric.h"
#include "gl/gl.h"
#include "lab_inputs.h"
#include "scene.h"
#include "scene/mesh_draw.h"
#include "scene/shading_lab.h"
#include "textured_draw.h"

// The lab program links the student's barycentric.cpp; the grader links this lab without it
// (it builds the student's C++ on its own). Weak, so that both link: where no definition is
// linked, the reference is used.
[[gnu::weak]] glm::vec3 barycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c);
[[gnu::weak]] glm::vec3 interpolate(glm::vec3 weights, glm::vec3 fi, glm::vec3 fj, glm::vec3 fk);

namespace {

using namespace sandbox::scene;
using namespace texture_mapping;

constexpr const char* kTexturedVertexShader = "05_texture_mapping/textured.vert";
constexpr const char* kTextureSpaceVertexShader = "05_texture_mapping/texture_space.vert";
constexpr const char* kBakeFragmentShader = "05_texture_mapping/bake.frag";  // untextured Blinn-Phong

BarycentricFunctions barycentricFunctions(const sandbox::App& app) {
    if (app.options().solution || !barycentric || !interpolate) return {referenceBarycentric, referenceInterpolate};
    return {barycentric, interpolate};
}

class TextureMappingLab : public ShadingLab {
public:
    TextureMappingLab() : ShadingLab(ShadingStage::Ambient, "05_texture_mapping/textured.frag", kTexturedVertexShader) {}

    std::string name() const override { return "05_texture_mapping"; }
    std::string summary() const override {
        return "texture mapping: texture space, barycentric and perspective-correct interpolation, filtering, baking";
    }
    std::vector<sandbox::View> views() const override {
        return {{"spaces", "screen space, world space (another camera) and texture space, one triangle outlined"},
                {"textured", "Blinn-Phong with kd from the texture: the Earth, and an OBJ model (--set model, texture)"},
                {"perspective", "a two-triangle floor: uv interpolated on the screen (left) vs perspective-correct"},
                {"filtering", "magnified: nearest | your bilinear | GL_LINEAR; minified: no mipmaps | mipmaps | levels"},
                {"bake", "shading baked into a texture: the texture | baked, from another camera | live"}};
    }

protected:
    sandbox::OrbitCamera defaultCamera(const std::string& view) const override {
        if (view == "perspective" || view == "filtering") return {kFloorEye, kFloorTarget, kLens};
        if (view == "bake") return {kBakeViewEye, kSphereTarget, kLens};
        return sphereCamera();
    }
    void declareLabParams(sandbox::Params& params) override { declareInputParams(params); }
    void setupLab(sandbox::App& app) override {
        unlit_ = &app.loadProgram(kTexturedVertexShader, "05_texture_mapping/unlit_textured.frag");
        flatUnlit_ = &app.loadProgram(kTextureSpaceVertexShader, "05_texture_mapping/unlit_textured.frag");
        outline_ = &app.loadProgram(kTexturedVertexShader, kUnlitFragmentShader);
        flatOutline_ = &app.loadProgram(kTextureSpaceVertexShader, kUnlitFragmentShader);
        bakeShading_ = &app.loadProgram(kTextureSpaceVertexShader, kBakeFragmentShader);
        live_ = &app.loadProgram(kTexturedVertexShader, kBakeFragmentShader);
        perspective_ = &app.loadProgram("05_texture_mapping/perspective.vert", "05_texture_mapping/perspective.frag");
        inputs_ = std::make_unique<LabInputs>(app.params());
        bake_ = std::make_unique<TextureBake>(*bakeShading_, inputs_->bakeSphere, kBakeWidth, kBakeHeight,
                                              kBakePaddingTexels, barycentricFunctions(app));
    }
    void draw(const sandbox::App& app, const sandbox::View& view, const sandbox::OrbitCamera& camera,
              const Lighting& lighting) override {
        const int w = app.width(), h = app.height();
        const LabInputs& in = *inputs_;
        if (view.name == "spaces") {
            const sandbox::OrbitCamera world(kWorldSpaceEye, kSphereTarget, kLens);
            forEachPanel(kSpacesLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                if (i == 2)
                    return drawTextureSpace(*flatUnlit_, *flatOutline_, in.earth, in.textureSquare, in.spacesSphere,
                                            in.outlinedTriangle, panel);
                in.earth.bind(kAlbedoUnit);
                const sandbox::OrbitCamera& seen = i == 0 ? camera : world;
                drawTextured(*unlit_, seen, panel, in.spacesSphere, in.earthModel);
                placeCamera(*outline_, seen, panel, in.earthModel);
                drawHighlight(*outline_, in.outlinedTriangle, kOutlineColour);
            });
        } else if (view.name == "textured") {
            forEachPanel(kTexturedLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                (i == 0 ? in.earth : in.modelTexture).bind(kAlbedoUnit);
                setAlbedo(litProgram());
                drawLitMesh(lit(camera, panel, lighting), i == 0 ? in.texturedSphere : in.model,
                            i == 0 ? in.earthModel : in.modelFit);
            });
        } else if (view.name == "perspective") {
            forEachPanel(kPerspectiveLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                in.checker.bind(kAlbedoUnit);
                drawFloor(*perspective_, in.floor, camera, panel, i == 0 ? UvSource::Affine : UvSource::Yours,
                          app.params().getBool(kUvColoursParam));
            });
        } else if (view.name == "filtering") {
            forEachPanel(kFilteringLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                const Filtering& f = in.filtering[size_t(i)];
                f.texture->bind(kAlbedoUnit);
                f.sampler->bind(kAlbedoUnit);
                if (i < kFilteringLayout.columns) {
                    setFittedViewport(panel, 1.0f);
                    drawFlat(*flatUnlit_, in.textureSquare, f.byHand);
                }
                else drawTextured(*unlit_, camera, panel, in.fineFloor, glm::mat4(1.0f));
                sandbox::Sampler::unbind(kAlbedoUnit);
            });
        } else {
            bake_->shade(app, lighting, kSphereEye);  // seen from the default camera
            forEachPanel(kBakeLayout, w, h, kClearColour, [&](int i, const Panel& panel) {
                glActiveTexture(GL_TEXTURE0 + kAlbedoUnit);
                glBindTexture(GL_TEXTURE_2D, bake_->texture());
                in.bilinear.bind(kAlbedoUnit);
                if (i == 0) {
                    setFittedViewport(panel, float(kBakeWidth) / float(kBakeHeight));
                    drawFlat(*flatUnlit_, in.textureSquare, false);
                } else if (i == 1) drawTextured(*unlit_, camera, panel, in.bakeSphereGpu, glm::mat4(1.0f));
                else drawLitMesh(LitDraw{*live_, meshes(), camera, panel.aspect(), lighting}, in.bakeSphereGpu,
                                 glm::mat4(1.0f));
                sandbox::Sampler::unbind(kAlbedoUnit);
            });
        }
    }

private:
    sandbox::Program *unlit_ = nullptr, *flatUnlit_ = nullptr, *outline_ = nullptr, *flatOutline_ = nullptr;
    sandbox::Program *bakeShading_ = nullptr, *live_ = nullptr, *perspective_ = nullptr;
    std::unique_ptr<LabInputs> inputs_;
    std::unique_ptr<TextureBake> bake_;
};

}  // namespace

SANDBOX_LAB(TextureMappingLab)
