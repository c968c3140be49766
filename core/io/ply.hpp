#pragma once
// PLY (Stanford polygon format): ascii, binary_little_endian, binary_big_endian.
// Clouds: element vertex with x y z and optional intensity|scalar_intensity, nx ny nz,
// source; any property order and scalar type. Meshes: element face with a vertex_indices
// (or vertex_index) list, uchar/ushort/int/uint counts; polygons are fan-triangulated.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/io/read_stats.hpp"

namespace wl {

class MappedFile;

PointCloud readPlyCloud(const std::filesystem::path& file);
PointCloud readPlyCloud(const std::filesystem::path& file, ReadStats& stats);
PointCloud readPlyCloud(const MappedFile& bytes, ReadStats& stats);  // a file or bytes in memory

// Extra per-vertex float properties (name, values; each vector has c.size() entries).
struct PlyCloudExtras {
  std::vector<std::pair<std::string, const std::vector<float>*>> float_props;
};
enum class PlyEncoding { BinaryLittleEndian, Ascii };

// Binary LE by default; writes intensity/normals/source when present. Atomic.
void writePlyCloud(const std::filesystem::path& file, const PointCloud& c,
                   const PlyCloudExtras& extra = {});
void writePlyCloud(const std::filesystem::path& file, const PointCloud& c,
                   const PlyCloudExtras& extra, PlyEncoding encoding);

// Reads vertices, faces, vertex normals (nx ny nz), vertex property `source` and face
// property `submerged`.
TriangleMesh readPlyMesh(const std::filesystem::path& file);
TriangleMesh readPlyMesh(const MappedFile& bytes);
// Binary LE by default; writes vertex normals, vertex `source` (uchar) and face `submerged`
// when present. Atomic.
void writePlyMesh(const std::filesystem::path& file, const TriangleMesh& m);
void writePlyMesh(const std::filesystem::path& file, const TriangleMesh& m, PlyEncoding encoding);

}  // namespace wl
