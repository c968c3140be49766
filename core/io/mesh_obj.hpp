#pragma once
// Wavefront OBJ export of a triangle mesh: "v x y z", "vn nx ny nz" when the mesh has
// vertex normals, "f a//a b//b c//c" (1-based; "f a b c" without normals). Written
// atomically (temporary file, then rename). Opens in MeshLab, Open3D, Blender.
#include <filesystem>

#include "core/geometry/mesh.hpp"

namespace wl {

void writeObjMesh(const std::filesystem::path& file, const TriangleMesh& mesh);

}  // namespace wl
