#include "texture/procedural.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include <glm/gtc/constants.hpp>

#include "core/error.h"
#include "texture/texture.h"

namespace sandbox {
namespace {

void requirePositive(const char* what, int value) {
    if (value <= 0)
        throw Error(ExitCode::Failure, std::string(what) + " must be positive, got " + std::to_string(value));
}

constexpr std::uint8_t kBrickOpaque = 255;  // alpha of the brick height map

// ---- block letters for the cube-face labels ----

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kGlyphSpacing = 1;  // empty columns between two letters
// Rows from top to bottom, as you read them; '#' is ink.
struct Glyph {
    char character;
    std::array<const char*, kGlyphHeight> rows;
};
constexpr std::array<Glyph, 5> kGlyphs = {{
    {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
    {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
    {'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
    {'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
    {'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
}};
constexpr std::array<const char*, CubeMap::kFaces> kFaceLabels = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// Label width as a fraction of the face, and the corner marker's size and margin.
constexpr float kLabelWidthFraction = 0.5f;
constexpr int kMarkerSizeDivisor = 8;    // marker side = faceSize / 8
constexpr int kMarkerMarginDivisor = 16; // gap to the face edges = faceSize / 16

const Glyph& glyphFor(char c) {
    for (const Glyph& g : kGlyphs)
        if (g.character == c) return g;
    throw Error(ExitCode::Failure, std::string("no block letter for '") + c + "'");
}

// Paints in "view" coordinates: (vx, vy) with vx to the right and vy up as seen from
// inside the cube (procedural.h), mapped to the face Image's own coordinates.
using ViewPainter = std::function<void(int vx, int vy, glm::u8vec4 colour)>;

// GL's face table is left-handed, our world right-handed: seen from inside, a face image
// appears mirrored. Drawing mirrored undoes that, so labels read correctly in the sandbox.
// +X, -X, +Z, -Z are side faces (mirrored left-right); +Y and -Y are top and bottom.
enum class FaceMirror { LeftRight, TopBottom };
constexpr std::array<FaceMirror, CubeMap::kFaces> kFaceMirrors = {FaceMirror::LeftRight, FaceMirror::LeftRight,
                                                    FaceMirror::TopBottom, FaceMirror::TopBottom,
                                                    FaceMirror::LeftRight, FaceMirror::LeftRight};

ViewPainter viewPainter(Image& face, FaceMirror mirror) {
    return [&face, mirror](int vx, int vy, glm::u8vec4 colour) {
        const int x = mirror == FaceMirror::LeftRight ? face.width - 1 - vx : vx;
        const int y = mirror == FaceMirror::TopBottom ? face.height - 1 - vy : vy;
        if (face.contains(x, y)) face.set(x, y, colour);
    };
}

void fillRect(const ViewPainter& paint, int x0, int y0, int w, int h, glm::u8vec4 colour) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) paint(x, y, colour);
}

// Draws `text` centred on a faceSize x faceSize view, letters `scale` pixels per dot.
void drawCentredText(const ViewPainter& paint, int faceSize, const std::string& text, glm::u8vec4 colour) {
    const int columns = int(text.size()) * (kGlyphWidth + kGlyphSpacing) - kGlyphSpacing;
    const int scale = std::max(1, int(faceSize * kLabelWidthFraction) / columns);
    const int left = (faceSize - columns * scale) / 2;
    const int bottom = (faceSize - kGlyphHeight * scale) / 2;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const Glyph& glyph = glyphFor(text[i]);
        const int glyphLeft = left + int(i) * (kGlyphWidth + kGlyphSpacing) * scale;
        for (int row = 0; row < kGlyphHeight; ++row) {
            const int dotBottom = bottom + (kGlyphHeight - 1 - row) * scale;  // row 0 is the top
            for (int column = 0; column < kGlyphWidth; ++column)
                if (glyph.rows[row][column] == '#')
                    fillRect(paint, glyphLeft + column * scale, dotBottom, scale, scale, colour);
        }
    }
}

}  // namespace

std::vector<Image> makeMipLevelColours(int size) {
    if (size < 1 || (size & (size - 1)) != 0)
        throw std::invalid_argument("makeMipLevelColours: size " + std::to_string(size) + " is not a power of two");
    std::vector<Image> levels;
    for (int s = size, k = 0; s >= 1; s /= 2, ++k)
        levels.emplace_back(s, s, kMipLevelColours[size_t(k) % kMipLevelColours.size()]);
    return levels;
}

Image makeChecker(int size, int squares, glm::u8vec4 colorA, glm::u8vec4 colorB) {
    requirePositive("checker size", size);
    requirePositive("checker squares", squares);
    Image image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int i = x * squares / size, j = y * squares / size;
            image.set(x, y, (i + j) % 2 == 0 ? colorA : colorB);
        }
    return image;
}

Image makeBricksHeight(int size, const BrickPattern& pattern) {
    requirePositive("brick image size", size);
    requirePositive("brick rows", pattern.rows);
    requirePositive("bricks per row", pattern.bricksPerRow);
    const float cellHeight = float(size) / pattern.rows;
    const float cellWidth = float(size) / pattern.bricksPerRow;
    const float bevel = float(std::max(pattern.bevelWidth, 1));
    const float mortar = float(pattern.mortarWidth);

    Image image(size, size);
    for (int y = 0; y < size; ++y) {
        const float py = y + 0.5f;  // pixel centre
        const int course = int(py / cellHeight);
        const float offset = course % 2 == 1 ? cellWidth / 2 : 0.0f;  // running bond
        const float ly = std::fmod(py, cellHeight);
        for (int x = 0; x < size; ++x) {
            const float lx = std::fmod(x + 0.5f + offset, cellWidth);
            // Mortar fills the left and bottom strips of each cell; inside the brick, the
            // height rises with the distance to the nearest brick edge, up to bevel.
            const float edgeDistance = std::min({lx - mortar, cellWidth - lx, ly - mortar, cellHeight - ly});
            const float level = edgeDistance <= 0 ? 0.0f : std::min(edgeDistance / bevel, 1.0f);
            const auto h = static_cast<std::uint8_t>(
                std::lround(kBrickMortarHeight + level * (kBrickTopHeight - kBrickMortarHeight)));
            image.set(x, y, {h, h, h, kBrickOpaque});
        }
    }
    return image;
}

std::array<Image, CubeMap::kFaces> makeLabelledCubeFaces(int faceSize) {
    requirePositive("cube face size", faceSize);
    const int markerSize = std::max(1, faceSize / kMarkerSizeDivisor);
    const int markerMargin = faceSize / kMarkerMarginDivisor;
    std::array<Image, CubeMap::kFaces> faces;
    for (int i = 0; i < CubeMap::kFaces; ++i) {
        faces[i] = Image(faceSize, faceSize, kCubeFaceColours[i]);
        const ViewPainter paint = viewPainter(faces[i], kFaceMirrors[i]);
        drawCentredText(paint, faceSize, kFaceLabels[i], kCubeLabelColour);
        const int markerTop = faceSize - markerMargin;  // one past the marker's top row
        fillRect(paint, markerMargin, markerTop - markerSize, markerSize, markerSize, kCubeLabelColour);
    }
    return faces;
}

Image makeSkyEquirect(int w, int h) {
    requirePositive("sky width", w);
    requirePositive("sky height", h);
    // The sun's lat-long coordinates: azimuth 0 is u = 0.5 (-Z), a full turn is 1 in u.
    constexpr float kDegreesPerTurn = 360.0f, kDegreesPoleToPole = 180.0f;
    const glm::vec3 sun = latLongDirection({0.5f + kSkySunAzimuthDegrees / kDegreesPerTurn,
                                            0.5f + kSkySunElevationDegrees / kDegreesPoleToPole});
    const float sunCosRadius = std::cos(glm::radians(kSkySunRadiusDegrees));

    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec3 d = latLongDirection({(x + 0.5f) / w, (y + 0.5f) / h});
            glm::u8vec4 colour = kSkyGroundColour;
            if (glm::dot(d, sun) >= sunCosRadius) {
                colour = kSkySunColour;
            } else if (d.y >= 0) {
                const glm::vec4 sky = glm::mix(glm::vec4(kSkyHorizonColour), glm::vec4(kSkyZenithColour), d.y);
                colour = glm::u8vec4(glm::round(sky));
            }
            image.set(x, y, colour);
        }
    return image;
}

}  // namespace sandbox
