#pragma once
// Lab 05's scenes, shared with its tests: what every view draws, where, with which texture.
// Every position and direction is in WORLD space (right-handed, +y up), and every model matrix
// is the identity unless a view says otherwise (object space = world space). Texture
// coordinates uv live in TEXTURE space: (0, 0) is the image's bottom-left, (1, 1) its
// top-right (texture/texture.h); a texel (i, j) of a W x H texture covers
// [i/W, (i+1)/W] x [j/H, (j+1)/H] and has its centre at ((i + 0.5)/W, (j + 0.5)/H).
// Lit views shade with the lab-03 Blinn-Phong model (the student's blinnPhong(), in world
// space) and the parameters' light; colours are clamped to [0, 1], no gamma.
// Backgrounds are sandbox::scene::kClearColour. Cameras: OrbitCamera(eye, target,
// sandbox::scene::kLens) with sandbox::scene::fittedProjection; panels in reading order from
// the top left (scene/panels.h).
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "image/image.h"
#include "scene/panels.h"
#include "scene/sphere_scene.h"

namespace texture_mapping {

using sandbox::scene::PanelLayout;

// The student's GLSL file (the tests include it to check its functions on the GPU).
inline constexpr const char* kTextureMappingFile = "05_texture_mapping/texture_mapping.glsl";

// NASA's 2048 x 1024 equirectangular Earth (Debian's xplanet-images, public domain): u is the
// longitude from -180 (u = 0) to +180 degrees (u = 1), v the latitude from -90 (v = 0) to +90.
inline constexpr const char* kEarthTexture = "/usr/share/xplanet/images/earth.jpg";
// The lab's OBJ file with texture coordinates, root-relative: a lathed vase (u around its
// axis, v up it; assets/models/make_vase.py writes it).
inline constexpr const char* kDefaultModel = "assets/models/vase.obj";

// A UV sphere tessellation (sandbox::makeUVSphere(kSphere.radius, segments, rings)): u runs
// around world +y, v from the south pole (0) to the north pole (1).
struct Tessellation {
    int segments;
    int rings;
};

// The sphere of every sphere view: sandbox::scene::kSphere (radius 1 at the origin), turned
// about +y by kEarthYawDegrees so that the Earth's longitude 0 faces the default camera (+z).
inline constexpr float kEarthYawDegrees = 90.0f;

// The procedural checkerboard of the views that need exact texels: kCheckerSize texels square,
// kCheckerSquares x kCheckerSquares squares of kCheckerLight and kCheckerDark (makeChecker).
inline constexpr int kCheckerSize = 256;
inline constexpr int kCheckerSquares = 2;
inline constexpr glm::u8vec4 kCheckerLight{235, 225, 205, 255};
inline constexpr glm::u8vec4 kCheckerDark{60, 70, 110, 255};

// --- spaces: the lecture's figure, left to right: SCREEN space (the textured sphere from the
//     default camera), WORLD space (the same sphere from kWorldSpaceEye, another camera) and
//     TEXTURE space (the whole texture, the mesh's uv layout drawn over it in kLayoutColour).
//     One triangle of the kSpacesTessellation sphere, the one whose corners' mean uv is
//     nearest kOutlinedUv, is outlined in kOutlineColour in all three (and tinted with it). Unlit: the colour is
//     textureKd(Earth, uv). The texture-space panel shows the texture at its own aspect
//     (2 : 1), centred in the panel (so does the bake view's; the magnified squares are square).
inline constexpr PanelLayout kSpacesLayout{3, 1};
inline constexpr Tessellation kSpacesTessellation{24, 12};
// Just north of the equator and east of longitude 0 (west Africa), facing the default camera.
inline const glm::vec2 kOutlinedUv{0.53f, 0.56f};
inline const glm::vec3 kWorldSpaceEye{1.6f, 2.2f, 2.4f};
inline const glm::vec3 kLayoutColour{0.45f, 0.45f, 0.50f};
inline const glm::vec3 kOutlineColour{1.0f, 0.95f, 0.0f};

// --- textured: Blinn-Phong with kd = textureKd(texture, uv) and ka = kd (the ambient term
//     shows the object's own colour), left the Earth on a kTexturedTessellation sphere, right
//     the `model` OBJ (default kDefaultModel) with the `texture` image (default "": the
//     checkerboard), scaled and moved so that its bounding box's centre is at the origin and
//     its half diagonal is kModelFitRadius. Textures are trilinear (mipmaps) and repeat.
inline constexpr PanelLayout kTexturedLayout{2, 1};
inline constexpr Tessellation kTexturedTessellation{96, 48};
inline constexpr float kModelFitRadius = 1.2f;

// --- perspective: a floor of TWO large triangles (y = 0, x in [-kFloorHalfWidth,
//     kFloorHalfWidth], z from kFloorNear to kFloorFar) seen at a grazing angle from
//     kFloorEye, textured with the checkerboard repeated kFloorTiles times along x and z
//     (uv from (0, 0) at x = -half width, z = kFloorNear to kFloorTiles at the far corner).
//     Left: uv interpolated on the screen (affine, what GLSL's noperspective gives; made from
//     smooth outputs, perspective.vert says why): the squares bend along the triangles' shared
//     diagonal. Right: perspectiveCorrect(perspectiveVarying(...)), the
//     student's perspective-correct interpolation: straight squares. With --set uv_colours=true
//     each panel shows uv / kFloorTiles as the colour (red u, green v) instead.
inline constexpr PanelLayout kPerspectiveLayout{2, 1};
inline constexpr float kFloorHalfWidth = 3.0f;
inline constexpr float kFloorNear = 2.0f;
inline constexpr float kFloorFar = -12.0f;
inline const glm::vec2 kFloorTiles{3.0f, 7.0f};
inline const glm::vec3 kFloorEye{0.0f, 1.2f, 3.4f};
inline const glm::vec3 kFloorTarget{0.0f, -0.4f, -3.0f};
// The floor's corners, counter-clockwise seen from above, and its two triangles (0, 1, 2) and
// (0, 2, 3): the shared diagonal runs from the near left to the far right corner.
inline const std::array<glm::vec3, 4> kFloorCorners = {{{-kFloorHalfWidth, 0.0f, kFloorNear},
                                                        {kFloorHalfWidth, 0.0f, kFloorNear},
                                                        {kFloorHalfWidth, 0.0f, kFloorFar},
                                                        {-kFloorHalfWidth, 0.0f, kFloorFar}}};
// uv of a floor point (x, 0, z), the same map the vertices carry.
inline glm::vec2 floorUv(const glm::vec3& p) {
    return glm::vec2((p.x + kFloorHalfWidth) / (2.0f * kFloorHalfWidth),
                     (kFloorNear - p.z) / (kFloorNear - kFloorFar)) *
           kFloorTiles;
}

// --- filtering (纹理放大 magnification and 缩小 minification), a 3 x 2 grid.
//     Top row, magnified: makeMagnifiedGlyph() (8 x 8 texels: the letter F of kGlyphRows in
//     kGlyphColour over a ramp, red growing with x, blue with y; no symmetry, so a flip or a
//     swapped weight shows) on a square
//     filling the panel: GL_NEAREST | bilinear() by hand (the student's) | GL_LINEAR.
//     Bottom row, minified: the perspective view's floor with a fine checkerboard
//     (kFineCheckerSize texels, kFineCheckerSquares squares, repeated kFineFloorTiles times):
//     GL_LINEAR without mipmaps (aliasing: moire and shimmer far away) | GL_LINEAR_MIPMAP_LINEAR
//     (trilinear: blur instead) | the same with a texture whose mip levels are each one solid
//     colour (makeMipLevelColours): which level is sampled where.
inline constexpr PanelLayout kFilteringLayout{3, 2};
inline constexpr int kMagnifiedSize = 8;
// Top row first, as it reads; '#' is the glyph.
inline constexpr std::array<const char*, kMagnifiedSize> kGlyphRows = {{
    "........",
    ".#####..",
    ".#......",
    ".####...",
    ".#......",
    ".#......",
    ".#......",
    "........",
}};
inline constexpr glm::u8vec4 kGlyphColour{250, 235, 90, 255};
inline constexpr int kRampLow = 40, kRampHigh = 200;  // the ramp's channel values at the edges
inline sandbox::Image makeMagnifiedGlyph() {
    sandbox::Image image(kMagnifiedSize, kMagnifiedSize);
    const int last = kMagnifiedSize - 1;
    for (int y = 0; y < kMagnifiedSize; ++y)
        for (int x = 0; x < kMagnifiedSize; ++x) {
            const bool glyph = kGlyphRows[size_t(last - y)][x] == '#';  // Image row 0 is the bottom
            const auto ramp = [&](int i) { return std::uint8_t(kRampLow + (kRampHigh - kRampLow) * i / last); };
            image.set(x, y, glyph ? kGlyphColour : glm::u8vec4(ramp(x), 70, ramp(y), 255));
        }
    return image;
}
inline constexpr int kFineCheckerSize = 256;
inline constexpr int kFineCheckerSquares = 16;
inline constexpr float kFineFloorTiles = 8.0f;  // along x; along z in proportion (square squares)
inline constexpr int kMipLevelsSize = 256;

// --- bake (将着色结果绘制到纹理中, shading baked into a texture): the Blinn-Phong shading of
//     the kBakeTessellation sphere, seen from the default camera (kSphereEye), computed ONCE
//     per texel of a kBakeWidth x kBakeHeight texture: every triangle is rasterised in texture
//     space on the CPU, and at each texel centre inside it the world position and normal come
//     from barycentric() and interpolate() (the student's C++), the normal re-normalised.
//     Texels no triangle covers take those of a covered neighbour (kBakePaddingTexels rounds),
//     so bilinear filtering does not bleed the background in at the uv seams.
//     Left to right: the baked texture itself (texture space) | the sphere with the baked
//     texture (unlit, bilinear) seen from kBakeViewEye | live Blinn-Phong from kBakeViewEye.
//     Diffuse and ambient match: they do not depend on the view direction. The baked
//     highlight stays where the default camera saw it; the live one moves with the viewer.
inline constexpr PanelLayout kBakeLayout{3, 1};
inline constexpr Tessellation kBakeTessellation{48, 24};
inline constexpr int kBakeWidth = 512;
inline constexpr int kBakeHeight = 256;
inline constexpr int kBakePaddingTexels = 8;
inline const glm::vec3 kBakeViewEye{-2.0f, 0.6f, 2.8f};

}  // namespace texture_mapping
