#include "environments.h"

#include <cmath>

#include "core/paths.h"
#include "image/hdr.h"
#include "scene.h"
#include "texture/procedural.h"
#include "texture/texture.h"

namespace environment_mapping {
namespace {

constexpr float kMaxChannel = 255.0f;

glm::u8vec4 to8Bit(const glm::vec4& c) { return glm::u8vec4(glm::round(glm::clamp(c, 0.0f, 1.0f) * kMaxChannel)); }

std::string resolve(const std::string& path) {
    if (path.empty() || path[0] == '/' || sandbox::fileExists(path)) return path;
    return sandbox::sourceRoot() + "/" + path;
}

}  // namespace

sandbox::Image makeOutdoorPanorama() {
    sandbox::Image panorama = sandbox::makeSkyEquirect(kPanoramaWidth, kPanoramaHeight);
    const int horizon = kPanoramaHeight / 2;  // rows below it (v < 0.5) are the ground
    for (int y = 0; y < horizon; ++y)
        for (int x = 0; x < kPanoramaWidth; ++x) {
            const int around = x * kGroundSquaresAround / kPanoramaWidth;
            const int down = (horizon - 1 - y) * kGroundSquaresDown / horizon;
            panorama.set(x, y, (around + down) % 2 == 0 ? kGroundLight : kGroundDark);
        }
    return panorama;
}

sandbox::Image makeEqualAreaCells() {
    sandbox::Image cells(kPanoramaWidth, kPanoramaHeight);
    for (int y = 0; y < kPanoramaHeight; ++y)
        for (int x = 0; x < kPanoramaWidth; ++x) {
            const glm::vec3 d = sandbox::latLongDirection({(x + 0.5f) / kPanoramaWidth, (y + 0.5f) / kPanoramaHeight});
            const int around = x * kCellsAround / kPanoramaWidth;
            // Bands of equal height in y = sin(latitude) have equal area (Archimedes' hat-box).
            const int band = std::min(kCellBands - 1, int((d.y + 1.0f) / 2.0f * kCellBands));
            cells.set(x, y, (around + band) % 2 == 0 ? kCellLight : kCellDark);
        }
    return cells;
}

sandbox::Image loadPanorama(const std::string& path, float exposureStops) {
    const std::string file = resolve(path);
    if (sandbox::isHighDynamicRangeFile(file))
        return sandbox::toneMapped(sandbox::readHighDynamicRange(file), exposureStops, kDisplayGamma);
    return sandbox::readPng(file);
}

sandbox::Image makeMirrorBallProbe(const sandbox::Image& latLong) {
    sandbox::Image probe(kProbeSize, kProbeSize, kProbeOutside);
    const glm::vec3 z(0.0f, 0.0f, 1.0f);  // towards the camera that photographed the ball
    for (int y = 0; y < kProbeSize; ++y)
        for (int x = 0; x < kProbeSize; ++x) {
            const glm::vec2 ab = glm::vec2((x + 0.5f) / kProbeSize, (y + 0.5f) / kProbeSize) * 2.0f - 1.0f;
            const float r2 = glm::dot(ab, ab);
            if (r2 > 1.0f) continue;
            const glm::vec3 n(ab, std::sqrt(1.0f - r2));
            probe.set(x, y, to8Bit(sandbox::sampleLatLong(latLong, 2.0f * glm::dot(n, z) * n - z)));
        }
    return probe;
}

}  // namespace environment_mapping
