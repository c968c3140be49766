// readOccupancyPly (occupancy_export.hpp): core/io's cloud reader keeps only x y z,
// intensity, normals and source, so the probability channel is read here, with core/io's
// PLY header parser and the same scalar conversions. Any of PLY's three encodings.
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
                const Eigen::Vector3f& c, float prob) {
  if (!c.allFinite()) throw InputError(file, "voxel centre is not finite", offset, record);
  if (!(prob >= 0.0f && prob <= 1.0f))
    throw InputError(file, "probability " + std::to_string(prob) + " is outside [0, 1]", offset,
                     record);
}

}  // namespace

OccupiedVoxels readOccupancyPly(const std::filesystem::path& file) {
  const MappedFile map(file);
  const PlyHeader header = parsePlyHeader(file, map.data(), map.size());
  const PlyElement* vertex = header.find("vertex");
  if (!vertex) throw InputError(file, "PLY has no element vertex", 0);
  const int ix = vertex->find("x"), iy = vertex->find("y"), iz = vertex->find("z");
  const int ip = vertex->find("probability");
  if (ix < 0 || iy < 0 || iz < 0)
    throw InputError(file, "PLY element vertex has no property x, y or z", 0);
  if (ip < 0)
    throw InputError(file, "PLY element vertex has no property probability (not an occupancy.ply?)",
                     0);
  for (int k : {ix, iy, iz, ip})
    if (vertex->properties[static_cast<std::size_t>(k)].is_list)
      throw InputError(file, "PLY vertex x/y/z/probability must not be list properties", 0);

  OccupiedVoxels out;
  const std::size_t n = vertex->count;
  out.centres.points.resize(n);
  out.probability.resize(n);
  const char* begin = map.data() + header.data_offset;
  const char* end = map.data() + map.size();

  if (header.format == PlyHeader::Format::Ascii) {
    // Skip the lines of the elements before vertex (one record per line).
    const char* p = begin;
    for (const auto& e : header.elements) {
      if (&e == vertex) break;
      for (std::uint64_t r = 0; r < e.count; ++r) {
        while (p < end && *p != '\n') ++p;
        if (p < end) ++p;
      }
    }
    for (const auto& prop : vertex->properties)
      if (prop.is_list)
        throw InputError(file, "PLY vertex element has list properties (unsupported here)", 0);
    // role of each property: 0-2 x y z, 3 probability, -1 other
    std::vector<int> role(vertex->properties.size(), -1);
    role[static_cast<std::size_t>(ix)] = 0;
    role[static_cast<std::size_t>(iy)] = 1;
    role[static_cast<std::size_t>(iz)] = 2;
    role[static_cast<std::size_t>(ip)] = 3;
    for (std::size_t i = 0; i < n; ++i) {
      const auto offset = static_cast<std::uint64_t>(p - map.data());
      float val[4] = {0, 0, 0, 0};
      for (int r : role) {
        float v = 0;
        if (!nextToken(p, end, v))
          throw InputError(file,
                           "vertex record " + std::to_string(i) + " is truncated or not a number",
                           offset, i);
        if (r >= 0) val[r] = v;
      }
      out.centres.points[i] = Eigen::Vector3f(val[0], val[1], val[2]);
      out.probability[i] = val[3];
      checkVoxel(file, i, offset, out.centres.points[i], val[3]);
    }
    return out;
  }

  const bool swap = header.format == PlyHeader::Format::BinaryBigEndian;
  std::uint64_t skip = 0;  // bytes of the elements before vertex
  for (const auto& e : header.elements) {
    if (&e == vertex) break;
    if (e.fixedRecordSize() == 0)
      throw InputError(
          file, "element " + e.name + " before vertex has list properties (unsupported here)", 0);
    skip += e.count * e.fixedRecordSize();
  }
  const std::size_t rec = vertex->fixedRecordSize();
  if (rec == 0)
    throw InputError(file, "PLY vertex element has list properties (unsupported here)", 0);
  std::size_t offs[4] = {0, 0, 0, 0};
  ScalarType types[4] = {};
  const int idx[4] = {ix, iy, iz, ip};
  for (int role = 0; role < 4; ++role) {
    std::size_t o = 0;
    for (int k = 0; k < idx[role]; ++k)
      o += static_cast<std::size_t>(
          scalarSize(vertex->properties[static_cast<std::size_t>(k)].type));
    offs[role] = o;
    types[role] = vertex->properties[static_cast<std::size_t>(idx[role])].type;
  }
  const char* base = begin + skip;
  if (base > end || static_cast<std::uint64_t>(end - base) < static_cast<std::uint64_t>(n) * rec) {
    const std::uint64_t complete = base > end ? 0 : static_cast<std::uint64_t>(end - base) / rec;
    throw InputError(file,
                     "file is truncated: " + std::to_string(n) + " vertices declared, " +
                         std::to_string(complete) + " complete",
                     static_cast<std::uint64_t>(map.size()), complete);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const char* r = base + i * rec;
    const Eigen::Vector3f c(loadScalar(types[0], r + offs[0], swap),
                            loadScalar(types[1], r + offs[1], swap),
                            loadScalar(types[2], r + offs[2], swap));
    const float prob = loadScalar(types[3], r + offs[3], swap);
    checkVoxel(file, i, static_cast<std::uint64_t>(r - map.data()), c, prob);
    out.centres.points[i] = c;
    out.probability[i] = prob;
  }
  return out;
}

}  // namespace wl
