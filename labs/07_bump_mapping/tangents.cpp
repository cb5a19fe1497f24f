// Lab 07 — 凹凸贴图 Bump mapping: the tangent frame at every vertex.
// YOUR FILE: fill in the TODO (the interface and its exact rules: tangents.h).
//
// A bump map perturbs the normal in TANGENT space: x along the texture's +u, y along +v, z
// along the normal. To use it on a surface, each vertex needs the world directions in which u
// and v grow there: the tangent T and the bitangent B. A triangle tells them: its edges E1, E2
// are what its uv differences (du, dv) span, E = du T + dv B, two equations for T and B.
//
// Run:   ./sandbox run 07_bump_mapping --view tangent_frame   (red T, green B, blue N at each vertex)
// Check: ./sandbox check 7
#include "tangents.h"

std::vector<glm::vec4> computeTangents(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                       const std::vector<glm::vec2>& uvs, const std::vector<std::uint32_t>& indices) {
    // TODO: 1. for each triangle: E1, E2, the uv differences, det; skip det = 0; else T and B
    //          (tangents.h), added to the sums of its three vertices;
    //       2. for each vertex: t = sumT - (N . sumT) N, tangent = (t / |t|, w) with w from
    //          the sign of cross(N, t) . sumB; where t is too short, any unit t perpendicular to N.
    //
    // The starter has no tangents yet: every one is zero, so nothing bump-mapped can be lit.
    (void)normals, (void)uvs, (void)indices;
    return std::vector<glm::vec4>(positions.size(), glm::vec4(0.0f));
}
