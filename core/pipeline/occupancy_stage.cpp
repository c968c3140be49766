#include "core/pipeline/occupancy_stage.hpp"

#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <span>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/io/atomic_file.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "core/pipeline/dense_scans.hpp"
#include "core/pipeline/registration_stage.hpp"

namespace wl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char kViewMagic[8] = {'W', 'L', 'V', 'D', 'I', 'R', '1', '\n'};
constexpr std::size_t kViewRecordBytes = 8 + 3 * 4;

// Leaves, and the voxels they cover (a pruned leaf at depth d covers 8^(16-d) voxels).
struct TreeCounts {
  std::uint64_t leaves = 0, known_voxels = 0, occupied_voxels = 0;
};
TreeCounts countTree(const octomap::OcTree& tree, Progress& progress) {
  TreeCounts c;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const std::uint64_t n = std::uint64_t{1} << (3 * (depth - it.getDepth()));
    ++c.leaves;
    c.known_voxels += n;
    if (tree.isNodeOccupied(*it)) c.occupied_voxels += n;
    if ((c.leaves & 0xFFFFF) == 0) progress.checkCancelled();
  }
  return c;
}

// Adds the unit vectors hit -> origin of one scan's end points to dirs. Which end points
// are hits is decided exactly as OccupancyOcTreeBase::computeUpdate does (float point3d,
// norm <= max range), so every voxel a hit made occupied has a direction.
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
    dirs.try_emplace(packVoxelKey(k[0], k[1], k[2]), Eigen::Vector3f::Zero()).first->second +=
        (o - q) / static_cast<float>(r);
  }
}

}  // namespace

OccupancyParams occupancyParamsFrom(const ParameterSet& p) {
  OccupancyParams o;
  o.voxel_size_m = p.getDouble("voxel_m");
  o.max_range_m = p.getDouble("max_range_m");  // 0 = unlimited, as in the table
  o.prob_hit = p.getDouble("prob_hit");
  o.prob_miss = p.getDouble("prob_miss");
  o.clamp_min = p.getDouble("clamp_min");
  o.clamp_max = p.getDouble("clamp_max");
  o.validate();
  return o;
}

double occupancyThresholdFrom(const ParameterSet& p) {
  const double t = p.getDouble("occupancy_threshold");
  if (!(t > 0.0 && t < 1.0))
    throw UsageError("parameter occupancy_threshold (" +
                     parameterSpec("occupancy_threshold").flag() +
                     ") must be a probability strictly between 0 and 1, got " + std::to_string(t));
  return t;
}

std::uint64_t packVoxelKey(std::uint16_t x, std::uint16_t y, std::uint16_t z) {
  return std::uint64_t{x} | (std::uint64_t{y} << 16) | (std::uint64_t{z} << 32);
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

std::unique_ptr<octomap::OcTree> loadOccupancyTree(const fs::path& dir) {
  // The header of OctoMap's .ot format (AbstractOcTree::write) parsed here, then the
  // tree's own readData(): AbstractOcTree::read would do the same but print to stderr.
  const fs::path file = dir / "tree.ot";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open");
  std::string line, id;
  double res = 0;
  std::getline(in, line);
  if (line.rfind("# Octomap OcTree file", 0) != 0)
    throw InputError(file, "not an OctoMap .ot file (first line '" + line + "')", 0);
  for (std::uint64_t n = 1; std::getline(in, line) && line != "data"; ++n) {
    std::istringstream ls(line);
    std::string token;
    ls >> token;
    if (token == "id")
      ls >> id;
    else if (token == "res")
      ls >> res;
    if (n > 100) throw InputError(file, "no 'data' line in the header", std::nullopt, n);
  }
  if (!in || id != "OcTree" || !(res > 0))
    throw InputError(file, "bad header (id '" + id + "', res " + std::to_string(res) + ")");
  auto tree = std::make_unique<octomap::OcTree>(res);
  const std::streamoff data_at = in.tellg();
  if (!tree->readData(in)) throw InputError(file, "truncated tree data", std::uint64_t(data_at));
  return tree;
}

json OccupancyStage::run(StageContext& ctx) {
  const auto t0 = Clock::now();
  const OccupancyParams op = occupancyParamsFrom(ctx.params);
  const RegistrationFiles reg = loadRegistrationFiles(ctx.upstream(kStageRefinement).dir);
  DenseScanStream stream(ctx.scans, reg.map_trajectory, reg.map_indices,
                         ctx.params.getDouble("dense_max_range_m"));
  OccupancyFusion fusion(op);
  ViewDirections dirs;
  const std::size_t n = stream.size();
  std::uint64_t points = 0;
  double view_s = 0;
  DenseScan scan;
  for (std::size_t k = 0; stream.next(scan); ++k) {
    // This scan's progress (per chunk of rays) mapped into the whole stage.
    Progress scan_progress([&](const std::string&, double f, const std::string&) {
      if (f < 0) return;
      ctx.progress.update(static_cast<std::uint64_t>((k + f) * 1000), n * 1000,
                          "scan " + std::to_string(k + 1) + "/" + std::to_string(n));
    });
    scan_progress.shareCancellation(ctx.progress);  // the fusion's own checks see the cancel
    fusion.insertScan(std::span<const Eigen::Vector3f>(scan.points), scan.origin_m, scan_progress);
    const auto tv = Clock::now();
    addViewDirections(fusion.tree(), scan.points, scan.origin_m, op.max_range_m, dirs);
    view_s += secondsSince(tv);
    points += scan.points.size();
    ctx.progress.update((k + 1) * 1000, n * 1000);
  }
  const OccupancyFusionStats st = fusion.stats();
  const auto tw = Clock::now();
  std::unique_ptr<octomap::OcTree> tree = fusion.releaseTree();
  ctx.progress.message("writing the tree");
  {
    AtomicFile f(ctx.dir / "tree.ot");
    if (!tree->write(f.stream()))
      throw Error("occupancy: OctoMap could not write " + f.target().string());
    f.commit();
  }
  writeViewDirections(ctx.dir / "view_dirs.bin", dirs);
  const double write_s = secondsSince(tw);
  const TreeCounts c = countTree(*tree, ctx.progress);
  const double voxel_m3 = op.voxel_size_m * op.voxel_size_m * op.voxel_size_m;
  return {{"voxel_m", op.voxel_size_m},
          {"max_range_m", op.max_range_m},
          {"scans", st.scans},
          {"points", points},
          {"rays", st.rays},
          {"clipped_rays", st.clipped_rays},
          {"out_of_map", st.out_of_map},
          {"ray_voxels", st.ray_voxels},
          {"free_updates", st.free_updates},
          {"occupied_updates", st.occupied_updates},
          {"tree_nodes", tree->size()},
          {"leaf_nodes", c.leaves},
          {"known_voxels", c.known_voxels},
          {"known_volume_m3", double(c.known_voxels) * voxel_m3},
          {"occupied_voxels_at_0_5", c.occupied_voxels},
          {"hit_voxels", dirs.size()},
          {"tree_memory_mb", double(tree->memoryUsage()) / (1024.0 * 1024.0)},
          {"keys_s", st.keys_s},
          {"update_s", st.update_s},
          {"view_directions_s", view_s},
          {"write_s", write_s},
          {"compute_wall_s", secondsSince(t0)}};
}

json OccupancyExportStage::run(StageContext& ctx) {
  const auto t0 = Clock::now();
  const double threshold = occupancyThresholdFrom(ctx.params);
  ctx.progress.update(0, 3, "reading the fused tree");
  std::unique_ptr<octomap::OcTree> tree = loadOccupancyTree(ctx.upstream(kStageOccupancy).dir);
  const double load_s = secondsSince(t0);
  ctx.progress.update(1, 3, "occupied voxels");
  const OccupiedVoxels occ = occupiedCentres(*tree, threshold);
  ctx.progress.update(2, 3, "writing occupancy.ply and occupancy.bt");
  writeOccupancyPly(ctx.dir / "occupancy.ply", occ);
  writeOccupancyBt(ctx.dir / "occupancy.bt", *tree, threshold);
  ctx.progress.update(3, 3);
  double pmin = 1, pmax = 0, psum = 0;
  for (float p : occ.probability) {
    pmin = std::min<double>(pmin, p);
    pmax = std::max<double>(pmax, p);
    psum += p;
  }
  const double v = occ.voxel_size_m;
  std::error_code ec;
  return {
      {"threshold", threshold},
      {"occupied_voxels", occ.centres.size()},
      {"occupied_volume_m3", double(occ.centres.size()) * v * v * v},
      {"probability_min", occ.probability.empty() ? 0.0 : pmin},
      {"probability_mean", occ.probability.empty() ? 0.0 : psum / double(occ.probability.size())},
      {"probability_max", pmax},
      {"bt_bytes", fs::file_size(ctx.dir / "occupancy.bt", ec)},
      {"load_s", load_s},
      {"compute_wall_s", secondsSince(t0)}};
}

}  // namespace wl
