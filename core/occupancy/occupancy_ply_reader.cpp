// readOccupancyPly (occupancy_export.hpp): core/io's cloud reader keeps only x y z,
// intensity, normals and source, so the probability channel (and the optional source) is
// read here, with core/io's
// PLY header parser and the same scalar conversions. Any of PLY's three encodings.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"
#include "core/io/ply_header.hpp"
#include "core/io/scalar_type.hpp"
#include "core/occupancy/occupancy_export.hpp"

namespace wl {
namespace {

// Next whitespace-separated token of an ASCII body as float; false at the end.
bool nextToken(const char*& p, const char* end, float& out) {
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
  if (p >= end) return false;
  const char* start = p;
  while (p < end && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
  double v = 0;
  const auto r = std::from_chars(start, p, v);
  if (r.ec != std::errc() || r.ptr != p) return false;
  out = static_cast<float>(v);
  return true;
}

void checkVoxel(const std::filesystem::path& file, std::uint64_t record, std::uint64_t offset,
                const Eigen::Vector3f& c, float prob, float source) {
  if (!c.allFinite()) throw InputError(file, "voxel centre is not finite", offset, record);
  if (!(prob >= 0.0f && prob <= 1.0f))
    throw InputError(file, "probability " + std::to_string(prob) + " is outside [0, 1]", offset,
                     record);
  if (!(source == 0.0f || source == 1.0f || source == 2.0f))
    throw InputError(file, "source " + std::to_string(source) + " is not 0, 1 or 2", offset,
                     record);
}

// The vertex properties read: x, y, z, probability and (optional, -1 when absent) source,
// by index.
struct VoxelProperties {
  int index[5];  // x, y, z, probability, source
  int roles() const { return index[4] < 0 ? 4 : 5; }
};

VoxelProperties voxelProperties(const std::filesystem::path& file, const PlyElement& vertex) {
  const VoxelProperties v{{vertex.find("x"), vertex.find("y"), vertex.find("z"),
                           vertex.find("probability"), vertex.find("source")}};
  if (v.index[0] < 0 || v.index[1] < 0 || v.index[2] < 0)
    throw InputError(file, "PLY element vertex has no property x, y or z", 0);
  if (v.index[3] < 0)
    throw InputError(file, "PLY element vertex has no property probability (not an occupancy.ply?)",
                     0);
  for (int r = 0; r < v.roles(); ++r)
    if (vertex.properties[static_cast<std::size_t>(v.index[r])].is_list)
      throw InputError(file, "PLY vertex x/y/z/probability/source must not be list properties", 0);
  return v;
}

void allocate(OccupiedVoxels& out, std::size_t n, bool source) {
  out.centres.points.resize(n);
  out.probability.resize(n);
  if (source) out.centres.source.resize(n);
}

// ASCII: one record per line; the lines of the elements before vertex are skipped. The
// declared count is checked against the bytes left (a digit and a separator per value at
// least) before anything is allocated.
void readAsciiVoxels(const std::filesystem::path& file, const MappedFile& map,
                     const PlyHeader& header, const PlyElement& vertex, const VoxelProperties& v,
                     OccupiedVoxels& out) {
  const char* p = map.data() + header.data_offset;
  const char* end = map.data() + map.size();
  for (const auto& e : header.elements) {
    if (&e == &vertex) break;
    if (e.properties.empty()) continue;  // empty records have no line
    // Stops at the end of the data: a declared 10^14 records must not be looped over.
    for (std::uint64_t r = 0; r < e.count && p < end; ++r) {
      while (p < end && *p != '\n') ++p;
      if (p < end) ++p;
    }
  }
  for (const auto& prop : vertex.properties)
    if (prop.is_list)
      throw InputError(file, "PLY vertex element has list properties (unsupported here)", 0);
  const std::size_t n = vertex.count;
  const std::uint64_t min_record = 2 * vertex.properties.size();
  if (static_cast<std::uint64_t>(end - p + 1) / min_record < n)
    throw InputError(file,
                     "file is truncated: " + std::to_string(n) + " vertices declared, room for " +
                         std::to_string(static_cast<std::uint64_t>(end - p + 1) / min_record),
                     static_cast<std::uint64_t>(map.size()));
  // role of each property: 0-2 x y z, 3 probability, 4 source, -1 other
  std::vector<int> role(vertex.properties.size(), -1);
  for (int r = 0; r < v.roles(); ++r) role[static_cast<std::size_t>(v.index[r])] = r;
  allocate(out, n, v.roles() == 5);
  for (std::size_t i = 0; i < n; ++i) {
    const auto offset = static_cast<std::uint64_t>(p - map.data());
    float val[5] = {0, 0, 0, 0, 0};
    for (int r : role) {
      float x = 0;
      if (!nextToken(p, end, x))
        throw InputError(file,
                         "vertex record " + std::to_string(i) + " is truncated or not a number",
                         offset, i);
      if (r >= 0) val[r] = x;
    }
    out.centres.points[i] = Eigen::Vector3f(val[0], val[1], val[2]);
    out.probability[i] = val[3];
    checkVoxel(file, i, offset, out.centres.points[i], val[3], val[4]);
    if (v.roles() == 5) out.centres.source[i] = static_cast<std::uint8_t>(val[4]);
  }
}

// Binary (either byte order): fixed-size records after the elements before vertex; the
// declared count is checked against the bytes left before anything is allocated.
void readBinaryVoxels(const std::filesystem::path& file, const MappedFile& map,
                      const PlyHeader& header, const PlyElement& vertex, const VoxelProperties& v,
                      OccupiedVoxels& out) {
  const bool swap = header.format == PlyHeader::Format::BinaryBigEndian;
  const std::uint64_t skip = bytesBeforeElement(file, header, vertex, map.size());
  const std::size_t rec = vertex.fixedRecordSize();
  if (rec == 0)
    throw InputError(file, "PLY vertex element has list properties (unsupported here)", 0);
  std::size_t offs[5] = {0, 0, 0, 0, 0};
  ScalarType types[5] = {};
  for (int role = 0; role < v.roles(); ++role) {
    std::size_t o = 0;
    for (int k = 0; k < v.index[role]; ++k)
      o +=
          static_cast<std::size_t>(scalarSize(vertex.properties[static_cast<std::size_t>(k)].type));
    offs[role] = o;
    types[role] = vertex.properties[static_cast<std::size_t>(v.index[role])].type;
  }
  const std::size_t n = vertex.count;
  const std::uint64_t left = map.size() - header.data_offset;
  const char* base = map.data() + header.data_offset + std::min(skip, left);
  if (skip > left || (left - skip) / rec < n) {
    const std::uint64_t complete = skip > left ? 0 : (left - skip) / rec;
    throw InputError(file,
                     "file is truncated: " + std::to_string(n) + " vertices declared, " +
                         std::to_string(complete) + " complete",
                     static_cast<std::uint64_t>(map.size()), complete);
  }
  allocate(out, n, v.roles() == 5);
  for (std::size_t i = 0; i < n; ++i) {
    const char* r = base + i * rec;
    const Eigen::Vector3f c(loadScalar(types[0], r + offs[0], swap),
                            loadScalar(types[1], r + offs[1], swap),
                            loadScalar(types[2], r + offs[2], swap));
    const float prob = loadScalar(types[3], r + offs[3], swap);
    const float source = v.roles() == 5 ? loadScalar(types[4], r + offs[4], swap) : 0.0f;
    checkVoxel(file, i, static_cast<std::uint64_t>(r - map.data()), c, prob, source);
    out.centres.points[i] = c;
    out.probability[i] = prob;
    if (v.roles() == 5) out.centres.source[i] = static_cast<std::uint8_t>(source);
  }
}

}  // namespace

OccupiedVoxels readOccupancyPly(const std::filesystem::path& file) {
  const MappedFile map(file);
  return readOccupancyPly(map);
}

OccupiedVoxels readOccupancyPly(const MappedFile& map) {
  const std::filesystem::path& file = map.path();
  const PlyHeader header = parsePlyHeader(file, map.data(), map.size());
  const PlyElement* vertex = header.find("vertex");
  if (!vertex) throw InputError(file, "PLY has no element vertex", 0);
  const VoxelProperties v = voxelProperties(file, *vertex);
  OccupiedVoxels out;
  if (header.format == PlyHeader::Format::Ascii)
    readAsciiVoxels(file, map, header, *vertex, v, out);
  else
    readBinaryVoxels(file, map, header, *vertex, v, out);
  return out;
}

}  // namespace wl
