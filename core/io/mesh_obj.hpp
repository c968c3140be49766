#pragma once
// Wavefront OBJ export of a triangle mesh: "v x y z", "vn nx ny nz" when the mesh has
// vertex normals, "f a//a b//b c//c" (1-based; "f a b c" without normals), and its
// materials in FILE with the extension .mtl beside it ("mtllib", "usemtl"): one per source
// of the faces, in the colours of the GUI's source colouring (widgets/colour_map) so a
// viewer shows what the sonar and what the LiDAR built: "lidar" (blue) and "sonar" (red)
// for a face whose three vertices share that source, "lidar_sonar" (amber) for a face
// between them, and "structure" (grey) for every face of a mesh without vertex sources.
// Both written atomically (temporary file, then rename), the MTL first, so an OBJ never
// names a missing file. Opens in MeshLab, Open3D, Blender.
#include <filesystem>

#include "core/geometry/mesh.hpp"

namespace wl {

// Returns the MTL's path.
std::filesystem::path writeObjMesh(const std::filesystem::path& file, const TriangleMesh& mesh);

}  // namespace wl
