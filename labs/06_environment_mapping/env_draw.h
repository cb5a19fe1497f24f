#pragma once
// Lab 06's environments on the GPU and the draws of its views: the skybox, the mirror objects
// (mirror.frag, metal.frag), pictures in a panel and the cube cross (scene.h says what each
// shows). Every direction in world space.
#include <array>
#include <map>
#include <memory>
#include <utility>

#include "app/app.h"
#include "camera/camera.h"
#include "geometry/gpu_mesh.h"
#include "image/image.h"
#include "scene/lighting.h"
#include "scene/panels.h"
#include "scene/picture.h"
#include "scene/tessellation.h"
#include "texture/texture.h"

namespace environment_mapping {

// Through which encoding the environment is read: env_lookup.glsl's ENV_LOOKUP, which each
// stage file <use>_<lookup>.frag defines.
enum class Lookup : int { CubeByHand = 0, LatLong = 1, Probe = 2, Cube = 3, CubeAtLod = 4 };
// The lab's lit program: the mirrors through the cube map by hand.
inline constexpr const char* kMirrorCubeByHandShader = "06_environment_mapping/mirror_cube_by_hand.frag";

using FacesFromLatLong = std::array<sandbox::Image, sandbox::CubeMap::kFaces> (*)(const sandbox::Image&, int);

// One environment in every encoding the views read.
struct GpuEnvironment {
    // From a lat-long panorama: its faceSize x faceSize cube faces by `faces` (the student's C++
    // or the reference).
    GpuEnvironment(const sandbox::Image& latLong, FacesFromLatLong faces, int faceSize);
    // From six faces: cube map only (no lat-long map, no probe).
    explicit GpuEnvironment(const std::array<sandbox::Image, sandbox::CubeMap::kFaces>& faces);

    sandbox::Texture2D latLong, probe;
    sandbox::CubeMap cube;
    sandbox::CubeFaceArray faceLayers;
};

class EnvDraw {
public:
    // `mirrorCubeByHand` is the lab's lit program (common/world.vert + kMirrorCubeByHandShader).
    EnvDraw(sandbox::App& app, const sandbox::Program& mirrorCubeByHand);

    // The environment in the direction of each pixel's view ray, at the far plane.
    void sky(const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
             const sandbox::scene::Panel& panel) const;
    // The sky, then the mirror sphere and torus.
    void mirrors(const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
                 const sandbox::scene::Panel& panel) const;
    // The sky, then the sphere and torus as metal (Lookup::CubeAtLod: the rough one).
    void metal(const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
               const sandbox::scene::Panel& panel, const sandbox::scene::Lighting& lighting) const;
    // A texture at its own aspect, centred in the panel.
    void picture(const sandbox::Texture2D& texture, const sandbox::scene::Panel& panel) const;
    // The cube map unfolded (scene.h, kCrossCells), 4 : 3, centred in the panel.
    void cross(const GpuEnvironment& env, const sandbox::scene::Panel& panel) const;
    // A cross-hair over the panel's centre pixel.
    void crossHair(const sandbox::scene::Panel& panel) const;

private:
    enum class Use { Sky, Mirror, Metal };
    const sandbox::Program& program(Use use, Lookup lookup) const;
    void bindEnvironment(const sandbox::Program& program, const GpuEnvironment& env) const;
    void drawObjects(Use use, const GpuEnvironment& env, Lookup lookup, const sandbox::OrbitCamera& camera,
                     const sandbox::scene::Panel& panel, const sandbox::scene::Lighting& lighting) const;

    std::map<std::pair<Use, Lookup>, const sandbox::Program*> programs_;
    sandbox::scene::PictureDraw picture_;
    const sandbox::Program& cross_;
    sandbox::scene::MeshLevels sphere_, torus_;  // the sphere: a unit one, scaled by sphereModel_
    glm::mat4 sphereModel_, torusModel_;
    sandbox::ScreenTriangle screen_;
};

}  // namespace environment_mapping
