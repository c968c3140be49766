#include "core/occupancy/view_directions.hpp"

#include <octomap/OcTree.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/occupancy/octree_key.hpp"

namespace wl {
namespace fs = std::filesystem;
namespace {

constexpr char kViewMagic[8] = {'W', 'L', 'V', 'D', 'I', 'R', '1', '\n'};
constexpr std::size_t kViewRecordBytes = 8 + 3 * 4;

}  // namespace

void addViewDirections(const octomap::OcTree& tree, std::span<const Eigen::Vector3f> points,
                       const Eigen::Vector3d& origin_m, double max_range_m, ViewDirections& dirs) {
  const Eigen::Vector3f o = origin_m.cast<float>();
  const octomap::point3d origin(o.x(), o.y(), o.z());
  octomap::OcTreeKey k;
  for (const Eigen::Vector3f& q : points) {
    const octomap::point3d p(q.x(), q.y(), q.z());
    const double r = (p - origin).norm();
    if (max_range_m > 0.0 && !(r <= max_range_m)) continue;  // cut ray: no hit (0: no limit)
    if (!tree.coordToKeyChecked(p, k)) continue;
    if (!(r > 0)) continue;
    // Eigen's default constructor leaves the vector uninitialised: start at zero.
    dirs.try_emplace(packOcTreeKey(k[0], k[1], k[2]), Eigen::Vector3f::Zero()).first->second +=
        (o - q) / static_cast<float>(r);
  }
}

void writeViewDirections(const fs::path& file, const ViewDirections& dirs) {
  AtomicFile f(file);
  std::ostream& out = f.stream();
  out.write(kViewMagic, sizeof kViewMagic);
  const std::uint64_t n = dirs.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);  // little-endian hosts only
  std::vector<char> rec(kViewRecordBytes);
  for (const auto& [key, d] : dirs) {
    std::memcpy(rec.data(), &key, 8);
    std::memcpy(rec.data() + 8, d.data(), 12);
    out.write(rec.data(), static_cast<std::streamsize>(rec.size()));
  }
  f.commit();
}

ViewDirections readViewDirections(const fs::path& file, const Progress& progress) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open");
  char magic[sizeof kViewMagic];
  std::uint64_t n = 0;
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kViewMagic, sizeof magic) != 0)
    throw InputError(file, "not a view-direction file (bad magic)", 0);
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n))
    throw InputError(file, "truncated header", sizeof magic);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size != sizeof kViewMagic + 8 + n * kViewRecordBytes)
    throw InputError(file, "size does not match its " + std::to_string(n) + " records", 0);
  ViewDirections dirs;
  dirs.reserve(n);
  std::vector<char> rec(kViewRecordBytes);
  for (std::uint64_t i = 0; i < n; ++i) {
    if ((i & 0xFFFF) == 0) progress.checkCancelled();
    if (!in.read(rec.data(), static_cast<std::streamsize>(rec.size())))
      throw InputError(file, "truncated", sizeof kViewMagic + 8 + i * kViewRecordBytes, i);
    std::uint64_t key;
    Eigen::Vector3f d;
    std::memcpy(&key, rec.data(), 8);
    std::memcpy(d.data(), rec.data() + 8, 12);
    dirs.emplace(key, d);
  }
  return dirs;
}

}  // namespace wl
