// Triangle meshes from Wavefront OBJ files (through tinyobjloader).
#pragma once
#include <string>

#include "triangle_mesh.h"

namespace spectral {

// All groups and objects of the file merged into one mesh; polygons are triangulated as fans.
// Materials (mtllib/usemtl) and texture coordinates are ignored: the scene assigns the material.
// Vertex normals are kept when every face corner has one (else the mesh has none and the
// renderer uses the face normals); a (position, normal) pair becomes one vertex.
// The file must be a regular file of at most 256 MiB (core/input_file.h).
// Throws std::runtime_error naming the file: unreadable, no triangles, an index out of range,
// a number in a v/vn/vt/vp line that is not finite (nan, inf, text; with the line), a zero-length
// normal.
TriangleMesh loadObjMesh(const std::string& path);

}  // namespace spectral
