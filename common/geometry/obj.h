#pragma once
// Wavefront OBJ files as indexed triangle meshes.
#include <string>

#include "geometry/mesh.h"

namespace sandbox {

// Loads the faces of an OBJ file (all groups and objects together; materials are ignored).
// Polygons are split into triangles as a fan around their first corner, which is exact for the
// convex polygons exporters write; the winding of the file is kept. Face corners with the same
// v/vt/vn triple become one vertex.
//   - If the file has no normals (`f v/vt`), `normals` stays EMPTY: the caller computes vertex
//     normals itself if it wants them. Normals in the file are normalised.
//   - If the file has no texture coordinates (`f v//vn`), `uvs` stays empty.
//   - `tangents` stay empty: lab 07 computes them (its computeTangents, the student's C++).
// Positions and normals are taken as object space, as written.
// Errors throw FileError: "PATH: cannot open file", "PATH: contains no faces", and for a malformed
// line "PATH:LINE: message" (a non-numeric or missing coordinate, a face with fewer than 3
// vertices, an index that is 0 or refers to an element not defined before that line, or faces
// that mix corner layouts such as v/vt/vn and v//vn). Statements other than v, vt, vn and f
// (o, g, s, usemtl, mtllib, l, ...) are skipped without a warning.
MeshData loadObj(const std::string& path);

}  // namespace sandbox
