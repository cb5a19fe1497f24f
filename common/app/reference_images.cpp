#include "app/reference_images.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "core/paths.h"

namespace sandbox {
namespace {

constexpr const char* kReferenceImages = "tests/graded/reference-images";
// 32-bit FNV-1a, which names a reference image rendered with --set values.
constexpr std::uint32_t kFnvOffsetBasis = 2166136261u, kFnvPrime = 16777619u;

// "<W>x<H>_f<frames>.png" -> the settings; nothing for any other name.
std::optional<RenderSettings> parseSizeAndFrames(const std::string& rest) {
    int width = 0, height = 0, frames = 0, used = 0;
    if (std::sscanf(rest.c_str(), "%5dx%5d_f%4d.png%n", &width, &height, &frames, &used) != 3) return std::nullopt;
    if (size_t(used) != rest.size() || width < 1 || height < 1 || frames < 1) return std::nullopt;
    RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.frames = frames;
    return settings;
}

}  // namespace

std::string referenceImageFolder() { return sourceRoot() + "/" + kReferenceImages; }

std::string referenceImageName(const std::string& lab, const std::string& view, const RenderSettings& settings) {
    std::string name = lab + "/" + view + "_" + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                       "_f" + std::to_string(settings.frames);
    if (!settings.sets.empty()) {
        std::uint32_t hash = kFnvOffsetBasis;  // of the --set values, in order
        for (const std::string& s : settings.sets)
            for (const char c : s + "\n") hash = (hash ^ std::uint8_t(c)) * kFnvPrime;
        char hex[16];
        std::snprintf(hex, sizeof hex, "_%08x", hash);
        name += hex;
    }
    return name + ".png";
}

std::optional<ShippedReference> shippedReference(const std::string& lab, const std::string& view) {
    const std::filesystem::path folder = std::filesystem::path(referenceImageFolder()) / lab;
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) return std::nullopt;
    const std::string prefix = view + "_";
    std::optional<ShippedReference> best;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file(error) || name.rfind(prefix, 0) != 0) continue;
        const std::optional<RenderSettings> settings = parseSizeAndFrames(name.substr(prefix.size()));
        if (!settings) continue;
        if (best && long(settings->width) * settings->height <= long(best->settings.width) * best->settings.height)
            continue;
        best = ShippedReference{entry.path().string(), *settings};
    }
    return best;
}

}  // namespace sandbox
