// Lab 00: the set-up check, and the lecture's opening point about depth (the spinning dancer):
// without depth information the picture is ambiguous. Three cards overlap; with the depth
// test the nearest wins, without it the one drawn last does; the third view shows the
// depth buffer itself as grey.
#include <glm/gtc/matrix_transform.hpp>

#include "app/app.h"
#include "app/lab_registry.h"
#include "geometry/gpu_mesh.h"
#include "geometry/mesh.h"
#include "gl/gl.h"
#include "scene.h"

namespace {

constexpr float kRightAngle = glm::radians(90.0f);

class HelloLab : public sandbox::Lab {
public:
    std::string name() const override { return "00_hello"; }
    std::string summary() const override {
        return "set-up check: overlapping cards with and without the depth test, and the depth buffer";
    }
    std::vector<sandbox::View> views() const override {
        return {{"color", "depth test on: the nearest card covers the others"},
                {"no_depth", "depth test off: the card drawn last wins, whatever its depth"},
                {"depth", "the depth buffer as grey: near is dark, far is light"}};
    }
    void declareParams(sandbox::Params& params) override {
        params.declare("angle", 0.0f, "turn the cards about world +y, in degrees",
                       sandbox::Params::Range{-180.0f, 180.0f});
    }
    void setup(sandbox::App& app) override {
        // A unit card: makePlane lies in y = 0, facing +y; turned to face the camera (+z).
        card_ = std::make_unique<sandbox::GpuMesh>(sandbox::makePlane(1.0f, 1.0f, 1, 1));
        colourProgram_ = &app.loadProgram("00_hello/scene.vert", "00_hello/colour.frag");
        depthProgram_ = &app.loadProgram("00_hello/scene.vert", "00_hello/depth.frag");
        app.camera() = sandbox::OrbitCamera(hello::kEye, hello::kTarget,
                                            {hello::kFovYDegrees, hello::kNear, hello::kFar});
    }
    void render(sandbox::App& app, const sandbox::View& view) override {
        const bool depthView = view.name == "depth";
        const glm::vec3 clear = depthView ? hello::kDepthClearColour : hello::kClearColour;
        glClearColor(clear.r, clear.g, clear.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (view.name == "no_depth") glDisable(GL_DEPTH_TEST);
        else glEnable(GL_DEPTH_TEST);

        sandbox::Program& program = depthView ? *depthProgram_ : *colourProgram_;
        program.use();
        program.set("uView", app.camera().view());
        program.set("uProjection", app.camera().projection(app.aspect()));
        if (depthView) {
            program.set("uNear", app.camera().lens().nearPlane);
            program.set("uFar", app.camera().lens().farPlane);
        }
        const glm::mat4 turn =
            glm::rotate(glm::mat4(1.0f), glm::radians(app.params().getFloat("angle")), glm::vec3(0, 1, 0));
        for (const hello::Card& c : hello::kCards) {
            glm::mat4 model = glm::translate(turn, c.centre);
            model = glm::rotate(model, kRightAngle, glm::vec3(1, 0, 0));
            model = glm::scale(model, glm::vec3(2.0f * c.halfSize.x, 1.0f, 2.0f * c.halfSize.y));
            program.set("uModel", model);
            if (!depthView) program.set("uColour", c.colour);
            card_->draw();
        }
    }

private:
    std::unique_ptr<sandbox::GpuMesh> card_;
    sandbox::Program* colourProgram_ = nullptr;
    sandbox::Program* depthProgram_ = nullptr;
};

}  // namespace

SANDBOX_LAB(HelloLab)
