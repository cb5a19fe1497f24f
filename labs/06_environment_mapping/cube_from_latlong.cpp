// Lab 06 — 环境光贴图 Environment mapping: the cube map from the spherical (lat-long) map.
// YOUR FILE: fill in the two TODOs (the interface and its conventions: cube_from_latlong.h).
//
// A lat-long map stores the environment by longitude and latitude: easy to paint, but its
// top and bottom rows are squeezed into the poles ("容易出现变形, 特别是上面和下面的部分").
// A cube map stores it on the six faces of a cube around the viewer: a direction picks a
// face by its largest component, and the other two, divided by it, say where on the face.
// Here you go the other way: for every texel of every face, its direction, and what the
// lat-long map sees there.
//
// Run:   ./sandbox run 06_environment_mapping --view distortion   (right: the cube made by your code)
// Check: ./sandbox check 6
#include "cube_from_latlong.h"

glm::vec3 cubeFaceDirection(int face, float s, float t) {
    // TODO: sc = 2s - 1, tc = 2t - 1, then the row of the header's table for `face`;
    //       (0, 0, 0) for a face outside 0..5.
    //
    // The starter looks along the face's axis whatever s and t are, so every face is one colour.
    const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    (void)s, (void)t;
    return face >= 0 && face < 6 ? axes[face] : glm::vec3(0.0f);
}

std::array<sandbox::Image, sandbox::kCubeFaces> cubeFacesFromLatLong(const sandbox::Image& latLong, int faceSize) {
    std::array<sandbox::Image, sandbox::kCubeFaces> faces;
    if (latLong.empty() || faceSize < 1) return faces;
    // TODO: for each face and each pixel (x, y) of it:
    //         s = (x + 0.5) / faceSize,  t = 1 - (y + 0.5) / faceSize   (the face's top row is t = 0)
    //         colour = sandbox::sampleLatLong(latLong, cubeFaceDirection(face, s, t))   (0..1 per channel)
    //         faces[face].set(x, y, round(255 * colour))
    //
    // The starter samples one direction per face, through its centre.
    for (int face = 0; face < sandbox::kCubeFaces; ++face) {
        const glm::vec4 c = sandbox::sampleLatLong(latLong, cubeFaceDirection(face, 0.5f, 0.5f));
        faces[face] = sandbox::Image(faceSize, faceSize, glm::u8vec4(glm::round(c * 255.0f)));
    }
    return faces;
}
