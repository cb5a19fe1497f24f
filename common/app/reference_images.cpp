#include "app/reference_images.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "core/paths.h"

namespace sandbox {
namespace {

constexpr const char* kReferenceImages = "tests/graded/reference-images";
// 32-bit FNV-1a, which names a reference image rendered with --set values.
constexpr std::uint32_t kFnvOffsetBasis = 2166136261u, kFnvPrime = 16777619u;

std::string regexEscaped(const std::string& text) {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    return std::regex_replace(text, special, R"(\$&)");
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
    const std::regex pattern(regexEscaped(view) + R"(_(\d{1,5})x(\d{1,5})_f(\d{1,4})\.png)");
    std::optional<ShippedReference> best;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        std::smatch m;
        if (!entry.is_regular_file(error) || !std::regex_match(name, m, pattern)) continue;
        RenderSettings settings;
        settings.width = std::stoi(m[1]);
        settings.height = std::stoi(m[2]);
        settings.frames = std::stoi(m[3]);
        if (best && long(settings.width) * settings.height <= long(best->settings.width) * best->settings.height)
            continue;
        best = ShippedReference{entry.path().string(), settings};
    }
    return best;
}

}  // namespace sandbox
