#pragma once
// Lab 06's environments on the CPU (scene.h says what each is): the outdoor panorama, the
// equal-solid-angle cells, a user's panorama (--set env), and the mirror-ball probe made from
// a lat-long map.
#include <string>

#include "image/image.h"

namespace environment_mapping {

sandbox::Image makeOutdoorPanorama();
sandbox::Image makeEqualAreaCells();
// A lat-long panorama from a file: .hdr and .exr tone mapped with 2^exposureStops (scene.h),
// anything else stb_image reads as it is. Relative paths are tried from the working folder,
// then from the project's root. Throws sandbox::FileError naming the file.
sandbox::Image loadPanorama(const std::string& path, float exposureStops);
// The mirror-ball probe of scene.h (kProbeSize square) of a lat-long panorama.
sandbox::Image makeMirrorBallProbe(const sandbox::Image& latLong);

}  // namespace environment_mapping
