#pragma once
// Pictures made in code, so labs and tests need no image files. All are CPU Images in the
// bottom-up convention of image/image.h (pixel (0, 0) is the bottom-left).
#include <array>
#include <vector>

#include "image/image.h"
#include "texture/texture.h"  // CubeMap::kFaces and the cube / lat-long conventions

namespace sandbox {

// size x size checkerboard of squares x squares squares. Square (i, j) (i along x, j along
// y, both from 0 at the bottom-left) is colorA when i + j is even, colorB when odd.
// Pixel (x, y) lies in square (x * squares / size, y * squares / size).
Image makeChecker(int size, int squares, glm::u8vec4 colorA, glm::u8vec4 colorB);

// The mip levels of a size x size texture (size a power of two), each one solid colour, level
// k in kMipLevelColours[k % count], for Texture2D::fromMipLevels: where a surface is sampled
// from level k, it shows that colour (trilinear filtering blends two neighbouring levels).
constexpr std::array<glm::u8vec4, 8> kMipLevelColours = {{
    {255, 255, 0, 255},    // 0 yellow: the full size
    {255, 0, 255, 255},    // 1 magenta
    {0, 255, 255, 255},    // 2 cyan
    {255, 0, 0, 255},      // 3 red
    {0, 255, 0, 255},      // 4 green
    {0, 0, 255, 255},      // 5 blue
    {0, 0, 0, 255},        // 6 black
    {255, 255, 255, 255},  // 7 white
}};
std::vector<Image> makeMipLevelColours(int size);

// Layout of the brick height map, in pixels of the output image.
struct BrickPattern {
    int rows = 8;          // brick courses from bottom to top
    int bricksPerRow = 4;  // every other course is offset by half a brick (running bond)
    int mortarWidth = 2;   // mortar at the left and bottom of every brick cell
    int bevelWidth = 3;    // the brick's edge rises from mortar to full height over this
};
// Grey height map (R = G = B = height, A = 255) for bump mapping: mortar is
// kBrickMortarHeight, a brick's interior kBrickTopHeight, with a linear bevel between.
// Tiles seamlessly (with GL_REPEAT) when rows is even.
constexpr std::uint8_t kBrickMortarHeight = 0;
constexpr std::uint8_t kBrickTopHeight = 255;
Image makeBricksHeight(int size, const BrickPattern& pattern = {});

// Six faces, GL order (+X, -X, +Y, -Y, +Z, -Z), for a room or sky cube map that makes
// orientation mistakes obvious. Face i is filled with kCubeFaceColours[i] and carries
//   - its name ("+X", "-Y", ...) in block letters, centred, in kCubeLabelColour, and
//   - a square marker in kCubeLabelColour in its top-left corner,
// both drawn so they read correctly when the cube map is seen from inside in our
// right-handed world: side faces with +Y up, the top face (+Y) as seen when looking up
// from facing -Z (so +Z is its "up"), the bottom face (-Y) looking down from facing -Z
// (-Z is its "up"). Because GL's face table is left-handed (texture/texture.h), the
// face images themselves therefore look mirrored in an image viewer.
constexpr std::array<glm::u8vec4, CubeMap::kFaces> kCubeFaceColours = {{
    {200, 40, 40, 255},   // +X red
    {40, 180, 180, 255},  // -X cyan
    {40, 170, 60, 255},   // +Y green
    {170, 50, 170, 255},  // -Y magenta
    {40, 70, 200, 255},   // +Z blue
    {210, 190, 40, 255},  // -Z yellow
}};
constexpr glm::u8vec4 kCubeLabelColour{255, 255, 255, 255};
std::array<Image, CubeMap::kFaces> makeLabelledCubeFaces(int faceSize);

// A w x h lat-long sky in the lat-long convention of texture/texture.h: below the horizon
// kSkyGroundColour; above it a gradient from kSkyHorizonColour to kSkyZenithColour
// (linear in the sine of the elevation); and a sun disc of kSkySunColour in the
// direction kSkySunAzimuthDegrees (clockwise from -Z towards +X, seen from above) and
// kSkySunElevationDegrees above the horizon, kSkySunRadiusDegrees in angular radius.
constexpr glm::u8vec4 kSkyGroundColour{90, 75, 60, 255};
constexpr glm::u8vec4 kSkyHorizonColour{200, 220, 240, 255};
constexpr glm::u8vec4 kSkyZenithColour{40, 90, 190, 255};
constexpr glm::u8vec4 kSkySunColour{255, 245, 200, 255};
constexpr float kSkySunAzimuthDegrees = 45.0f;
constexpr float kSkySunElevationDegrees = 35.0f;
constexpr float kSkySunRadiusDegrees = 5.0f;
Image makeSkyEquirect(int w, int h);

}  // namespace sandbox
