#pragma once
// High-dynamic-range images (panoramas with the sun thousands of times brighter than the
// sky): Radiance .hdr (RGBE, decoded here), OpenEXR .exr through the OpenEXR library, as linear
// RGBA floats; and the tone mapping that turns one into an 8-bit Image for display.
#include <string>

#include "image/image.h"

namespace sandbox {

// Whether `path` names a high-dynamic-range file by its extension (.hdr or .exr, any case).
bool isHighDynamicRangeFile(const std::string& path);
// Reads a .hdr or .exr file, bottom row first (image.h), alpha 1 where the file has none.
// Throws FileError naming the file when it is missing, unreadable or of another type.
ImageF readHighDynamicRange(const std::string& path);
// Each colour channel c scaled by 2^exposureStops, tone mapped c / (1 + c) (Reinhard), then
// gamma-encoded c^(1 / gamma) and rounded to 8 bits; alpha clamped to 0..1. Non-finite or
// negative values count as 0.
Image toneMapped(const ImageF& image, float exposureStops, float gamma);

}  // namespace sandbox
