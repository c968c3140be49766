#pragma once
// Binary STL export: 80-byte header, little-endian uint32 triangle count, then per
// triangle the unit face normal (from the vertex order, right-hand rule), the three
// vertices (float32) and a zero uint16 attribute. Written atomically. STL has no shared
// vertices: readers re-merge them by position.
#include <filesystem>

#include "core/geometry/mesh.hpp"

namespace wl {

void writeStlMesh(const std::filesystem::path& file, const TriangleMesh& mesh);

}  // namespace wl
