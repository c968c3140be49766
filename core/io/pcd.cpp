#include "core/io/pcd.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/lzf.hpp"
#include "core/io/mapped_file.hpp"
#include "core/io/pcd_header.hpp"
#include "core/io/text_scan.hpp"

namespace wl {
namespace {

// Where one wanted channel (x, y, z, intensity) lives: base pointer and stride in bytes.
struct Channel {
  const char* base = nullptr;
  std::size_t stride = 0;
  ScalarType type = ScalarType::F32;
};

// Decodes n records from per-channel base/stride (AoS or SoA alike), dropping points
// with a non-finite coordinate. Fast path when every channel is float32.
template <bool kAllF32>
std::size_t decode(const Channel* ch, bool with_intensity, std::size_t n, PointCloud& cloud) {
  auto get = [](const Channel& c, std::size_t i) -> float {
    const char* p = c.base + i * c.stride;
    if constexpr (kAllF32) {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    } else {
      return loadScalar(c.type, p);
    }
  };
  std::size_t kept = 0;
  Eigen::Vector3f* out = cloud.points.data();
  float* out_i = with_intensity ? cloud.intensity.data() : nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = get(ch[0], i), y = get(ch[1], i), z = get(ch[2], i);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    out[kept] = Eigen::Vector3f(x, y, z);
    if (with_intensity) out_i[kept] = get(ch[3], i);
    ++kept;
  }
  return kept;
}

void readAscii(const std::filesystem::path& file, const MappedFile& map, const PcdHeader& h,
               const int* pick, PointCloud& cloud, ReadStats& stats) {
  // Role of every column of a record: 0..3 = x, y, z, intensity; -1 = skipped.
  std::vector<int> role;
  for (std::size_t f = 0; f < h.fields.size(); ++f)
    for (int c = 0; c < h.fields[f].count; ++c) {
      int r = -1;
      for (int k = 0; k < 4; ++k)
        if (pick[k] == static_cast<int>(f) && c == 0) r = k;
      role.push_back(r);
    }
  const bool with_i = pick[3] >= 0;
  TextCursor cur{map.data(), map.size(), h.data_offset};
  std::size_t kept = 0;
  std::uint64_t rec = 0;
  for (; rec < h.points; ++rec) {
    cur.skipWhitespace();
    if (cur.atEnd())
      throw InputError(file,
                       "header says POINTS " + std::to_string(h.points) +
                           " but the data ends after " + std::to_string(rec) + " records",
                       map.size(), rec);
    float v[4] = {0, 0, 0, 0};
    for (std::size_t col = 0; col < role.size(); ++col) {
      const bool ok = role[col] >= 0 ? cur.number(v[role[col]]) : cur.skipToken();
      if (!ok) {
        cur.skipBlanks();
        throw InputError(file,
                         cur.atLineEnd()
                             ? "record has " + std::to_string(col) +
                                   " values, FIELDS/COUNT declare " + std::to_string(role.size())
                             : "value " + std::to_string(col + 1) + " is not a number",
                         cur.pos, rec);
      }
    }
    cur.skipBlanks();
    if (!cur.atLineEnd())
      throw InputError(
          file,
          "record has more values than FIELDS/COUNT declare (" + std::to_string(role.size()) + ")",
          cur.pos, rec);
    if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) {
      cloud.points.emplace_back(v[0], v[1], v[2]);
      if (with_i) cloud.intensity.push_back(v[3]);
      ++kept;
    }
  }
  cur.skipWhitespace();
  if (!cur.atEnd())
    throw InputError(file,
                     "data holds more records than the header's POINTS " + std::to_string(h.points),
                     cur.pos, rec);
  stats.dropped_non_finite = h.points - kept;
}

// The fields read, by role: x, y, z (required) and intensity (-1 when absent).
struct PickedFields {
  int index[4];
  bool withIntensity() const { return index[3] >= 0; }
};

PickedFields pickFields(const std::filesystem::path& file, const PcdHeader& h) {
  const char* names[4] = {"x", "y", "z", "intensity"};
  PickedFields pick;
  for (int k = 0; k < 4; ++k) pick.index[k] = h.findField(names[k]);
  for (int k = 0; k < 3; ++k)
    if (pick.index[k] < 0)
      throw InputError(
          file, std::string("PCD has no field \"") + names[k] + "\" (FIELDS must include x y z)",
          0);
  return pick;
}

// DATA binary: records of point_size bytes, each field at its offset within the record.
void binaryChannels(const std::filesystem::path& file, const MappedFile& map, const PcdHeader& h,
                    const PickedFields& pick, Channel* ch) {
  const std::size_t n = h.points;
  const std::size_t avail = map.size() - h.data_offset;
  if (h.point_size != 0 && avail / h.point_size < n) {
    const std::uint64_t whole = avail / h.point_size;
    throw InputError(file,
                     "truncated: header says POINTS " + std::to_string(n) + " of " +
                         std::to_string(h.point_size) + " bytes, the file holds " +
                         std::to_string(whole) + " whole records",
                     h.data_offset + whole * h.point_size, whole);
  }
  for (int k = 0; k < 4; ++k)
    if (pick.index[k] >= 0) {
      const PcdField& f = h.fields[static_cast<std::size_t>(pick.index[k])];
      ch[k] = {map.data() + h.data_offset + f.offset, h.point_size, f.scalar};
    }
}

// DATA binary_compressed: two size words, then one LZF block that decompresses (into
// `unpacked`) to the fields one after the other: all points' field 0, then field 1, ...
// The declared sizes are checked before anything is allocated.
void compressedChannels(const std::filesystem::path& file, const MappedFile& map,
                        const PcdHeader& h, const PickedFields& pick, Channel* ch,
                        std::vector<std::uint8_t>& unpacked) {
  const std::size_t n = h.points;
  const std::size_t avail = map.size() - h.data_offset;
  if (avail < 8)
    throw InputError(file, "truncated: binary_compressed size words missing", map.size());
  std::uint32_t sizes[2];
  std::memcpy(sizes, map.data() + h.data_offset, 8);
  const std::size_t packed = sizes[0], raw = sizes[1];
  if (n > raw / h.point_size || raw != n * h.point_size)
    throw InputError(file,
                     "binary_compressed: uncompressed size " + std::to_string(raw) +
                         " bytes but POINTS x point size = " + std::to_string(n * h.point_size),
                     h.data_offset + 4);
  if (raw > 0 && raw / 100 > packed)  // LZF expands at most ~88x (3 bytes -> 264)
    throw InputError(file,
                     "binary_compressed: declared sizes impossible for LZF (" +
                         std::to_string(packed) + " -> " + std::to_string(raw) + " bytes)",
                     h.data_offset);
  if (packed > avail - 8)
    throw InputError(file,
                     "truncated: compressed block of " + std::to_string(packed) + " bytes, only " +
                         std::to_string(avail - 8) + " present",
                     map.size());
  if (raw > 0) {
    const auto* src = reinterpret_cast<const std::uint8_t*>(map.data() + h.data_offset + 8);
    if (auto err = lzfDecompress(src, packed, unpacked, raw))
      throw InputError(file, "binary_compressed: corrupt LZF data: " + err->what,
                       h.data_offset + 8 + err->input_offset);
  }
  for (int k = 0; k < 4; ++k)
    if (pick.index[k] >= 0) {
      const PcdField& f = h.fields[static_cast<std::size_t>(pick.index[k])];
      ch[k] = {reinterpret_cast<const char*>(unpacked.data()) + n * f.offset,
               static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count), f.scalar};
    }
}

// The n records behind the channels into cloud, without the non-finite points.
void decodeChannels(const Channel* ch, bool with_i, std::size_t n, PointCloud& cloud,
                    ReadStats& stats) {
  cloud.points.resize(n);
  if (with_i) cloud.intensity.resize(n);
  bool all_f32 = true;
  for (int k = 0; k < (with_i ? 4 : 3); ++k) all_f32 = all_f32 && ch[k].type == ScalarType::F32;
  const std::size_t kept =
      all_f32 ? decode<true>(ch, with_i, n, cloud) : decode<false>(ch, with_i, n, cloud);
  cloud.points.resize(kept);
  if (with_i) cloud.intensity.resize(kept);
  stats.dropped_non_finite = n - kept;
}

}  // namespace

PointCloud readPcd(const std::filesystem::path& file, ReadStats& stats) {
  const MappedFile map(file);
  return readPcd(map, stats);
}

PointCloud readPcd(const MappedFile& map, ReadStats& stats) {
  const std::filesystem::path& file = map.path();
  const PcdHeader h = parsePcdHeader(file, map.data(), map.size());
  stats = {};
  stats.points_in_file = h.points;
  const PickedFields pick = pickFields(file, h);
  const bool with_i = pick.withIntensity();
  PointCloud cloud;
  switch (h.data) {
    case PcdHeader::Data::Ascii: {
      stats.format = "pcd ascii";
      const std::size_t guess =
          std::min<std::uint64_t>(h.points, (map.size() - h.data_offset) / 2 + 1);
      cloud.points.reserve(guess);
      if (with_i) cloud.intensity.reserve(guess);
      readAscii(file, map, h, pick.index, cloud, stats);
      return cloud;
    }
    case PcdHeader::Data::Binary: {
      stats.format = "pcd binary";
      Channel ch[4];
      binaryChannels(file, map, h, pick, ch);
      decodeChannels(ch, with_i, h.points, cloud, stats);
      return cloud;
    }
    case PcdHeader::Data::BinaryCompressed: {
      stats.format = "pcd binary_compressed";
      Channel ch[4];
      std::vector<std::uint8_t> unpacked;
      compressedChannels(file, map, h, pick, ch, unpacked);
      decodeChannels(ch, with_i, h.points, cloud, stats);
      return cloud;
    }
  }
  throw InputError(file, "unknown DATA encoding", 0);
}

PointCloud readPcd(const std::filesystem::path& file) {
  ReadStats stats;
  return readPcd(file, stats);
}

void writePcd(const std::filesystem::path& file, const PointCloud& c, PcdEncoding e) {
  c.checkConsistent();
  const std::size_t n = c.size();
  const bool wi = c.hasIntensity(), wn = c.hasNormals();
  const int n_fields = 3 + (wi ? 1 : 0) + (wn ? 3 : 0);
  std::string fields = "x y z", sizes = "4 4 4", types = "F F F", counts = "1 1 1";
  if (wi) fields += " intensity", sizes += " 4", types += " F", counts += " 1";
  if (wn)
    fields += " normal_x normal_y normal_z", sizes += " 4 4 4", types += " F F F",
        counts += " 1 1 1";
  const char* data = e == PcdEncoding::Ascii    ? "ascii"
                     : e == PcdEncoding::Binary ? "binary"
                                                : "binary_compressed";
  AtomicFile out(file);
  auto& os = out.stream();
  os << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " << fields << "\nSIZE "
     << sizes << "\nTYPE " << types << "\nCOUNT " << counts << "\nWIDTH " << n
     << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA " << data << "\n";
  auto value = [&](std::size_t i, int k) -> float {
    if (k < 3) return c.points[i][k];
    if (wi && k == 3) return c.intensity[i];
    return c.normals[i][k - (wi ? 4 : 3)];
  };
  if (e == PcdEncoding::Ascii) {
    std::string line;
    char buf[32];
    for (std::size_t i = 0; i < n; ++i) {
      line.clear();
      for (int k = 0; k < n_fields; ++k) {
        auto r = std::to_chars(buf, buf + sizeof buf, value(i, k));  // shortest exact round trip
        if (k) line += ' ';
        line.append(buf, r.ptr);
      }
      line += '\n';
      os.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
  } else {
    std::vector<float> buf(n * static_cast<std::size_t>(n_fields));
    const bool soa = e == PcdEncoding::BinaryCompressed;
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < n_fields; ++k)
        buf[soa ? static_cast<std::size_t>(k) * n + i
                : i * static_cast<std::size_t>(n_fields) + static_cast<std::size_t>(k)] =
            value(i, k);
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(buf.data());
    const std::size_t raw = buf.size() * sizeof(float);
    if (soa) {
      const auto packed = lzfCompress(bytes, raw);
      const std::uint32_t sizes_le[2] = {static_cast<std::uint32_t>(packed.size()),
                                         static_cast<std::uint32_t>(raw)};
      os.write(reinterpret_cast<const char*>(sizes_le), 8);
      os.write(reinterpret_cast<const char*>(packed.data()),
               static_cast<std::streamsize>(packed.size()));
    } else {
      os.write(reinterpret_cast<const char*>(bytes), static_cast<std::streamsize>(raw));
    }
  }
  out.commit();
}

}  // namespace wl
