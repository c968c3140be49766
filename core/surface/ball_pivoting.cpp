#include "core/surface/ball_pivoting.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>
#include <unordered_set>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/spatial/kd_tree.hpp"
#include "core/surface/bpa_front.hpp"
#include "core/surface/point_grid.hpp"

namespace wl {
namespace {

using Clock = std::chrono::steady_clock;

// Block side in cells: as large as possible (small seams) while leaving at least
// kBlocksWanted blocks to balance the load, never below 8 cells (seams of a 2-cell ring
// around 8-cell blocks are still under half of the points). The blocks decide which
// triangles the seam pass makes, so their number must not follow the thread count:
// 16 is the 8 blocks per worker of two workers, what the choice gave on the 2-core
// reference machine before it was fixed (its results are unchanged there).
constexpr std::size_t kBlocksWanted = 16;

int chooseBlockCells(const std::vector<Eigen::Vector3f>& pts, float cell_m) {
  const std::size_t want = kBlocksWanted;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (const auto& p : pts) lo = lo.cwiseMin(p);
  const std::size_t step = std::max<std::size_t>(1, pts.size() / 100000);
  for (int b : {64, 48, 32, 24, 16, 12}) {
    std::unordered_set<std::uint64_t> blocks;
    const float side = cell_m * float(b);
    for (std::size_t i = 0; i < pts.size(); i += step) {
      const Eigen::Vector3f q = (pts[i] - lo) / side;
      blocks.insert((std::uint64_t(q.x()) << 42) ^ (std::uint64_t(q.y()) << 21) ^
                    std::uint64_t(q.z()));
    }
    if (blocks.size() >= want) return b;
  }
  return 8;
}

struct Ticker {
  Progress& progress;
  std::uint64_t total;
  std::atomic<std::uint64_t> done{0};
  std::mutex mutex;
  std::string message;
  // Called by every front engine (any thread) every few milliseconds: each caller checks
  // the cancel flag itself (a worker that never wins the lock still stops promptly; an
  // exception in a tbb::parallel_for body cancels the other blocks).
  void operator()(std::size_t faces) {
    const std::uint64_t now = done += faces;
    progress.checkCancelled();
    if (mutex.try_lock()) {
      std::lock_guard lock(mutex, std::adopt_lock);
      progress.update(std::min(now, total), total, message);
    }
  }
};

// The radii, checked, ascending and without repeats.
std::vector<double> sortedRadii(const BallPivotingParams& params) {
  std::vector<double> radii = params.radii_m;
  if (radii.empty()) throw UsageError("ball pivoting needs at least one radius");
  for (double r : radii)
    if (!(r > 0) || !std::isfinite(r)) throw UsageError("ball pivoting radii must be positive");
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  return radii;
}

// The boundary edges of the mesh so far, split between the block that holds both of
// their vertices and the seam (Bernardini Sec. 4.5: with a larger ball, every boundary
// edge pivots again). Vertices of triangles spanning blocks are locked: they belong to
// the seam pass only.
struct Fronts {
  std::vector<std::vector<surface::bpa::EdgeKey>> block;
  std::vector<surface::bpa::EdgeKey> seam;
};

Fronts splitFronts(surface::bpa::MeshState& state, const surface::PointGrid& grid,
                   const std::vector<Eigen::Vector3i>& faces) {
  std::fill(state.locked.begin(), state.locked.end(), 0);
  std::fill(state.seed_tried.begin(), state.seed_tried.end(), 0);
  for (const auto& f : faces)
    if (grid.blockOf(f[0]) != grid.blockOf(f[1]) || grid.blockOf(f[0]) != grid.blockOf(f[2]))
      state.locked[f[0]] = state.locked[f[1]] = state.locked[f[2]] = 1;
  Fronts fronts;
  fronts.block.resize(grid.blockCount());
  for (std::size_t v = 0; v < state.used.size(); ++v)
    state.edges.forEach(int(v), [&](const surface::bpa::Edge& e) {
      if (e.faces != 1) return;
      const surface::bpa::EdgeKey key{int(v), e.other};
      const int bv = grid.blockOf(int(v));
      if (bv == grid.blockOf(e.other) && !state.locked[v] && !state.locked[e.other])
        fronts.block[std::size_t(bv)].push_back(key);
      else
        fronts.seam.push_back(key);
    });
  return fronts;
}

// The parallel pass: one advancing front per block, restricted to it. Appends the faces
// in block order (so the result does not depend on thread timing) and returns the edges
// each block deferred to the seam.
std::vector<std::vector<surface::bpa::EdgeKey>> blockPass(surface::bpa::MeshState& state,
                                                          const surface::PointGrid& grid, double r,
                                                          const Fronts& fronts, bool parallel,
                                                          Ticker& ticker,
                                                          std::vector<Eigen::Vector3i>& faces,
                                                          BallPivotingResult& result) {
  const auto tp = Clock::now();
  const std::size_t nblocks = grid.blockCount();
  std::vector<std::vector<Eigen::Vector3i>> block_faces(nblocks);
  std::vector<std::vector<surface::bpa::EdgeKey>> block_deferred(nblocks);
  std::vector<std::size_t> block_seeds(nblocks, 0);
  auto run_block = [&](std::size_t b) {
    surface::bpa::FrontEngine engine(state, grid, r, int(b), block_faces[b], std::ref(ticker));
    for (const auto& key : fronts.block[b]) engine.activate(key);
    engine.grow();
    engine.seedAndGrow(grid.blockPoints(b));
    block_deferred[b] = engine.deferred();
    block_seeds[b] = engine.seeds();
  };
  if (parallel)
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nblocks, 1),
                      [&](const tbb::blocked_range<std::size_t>& br) {
                        for (std::size_t b = br.begin(); b != br.end(); ++b) run_block(b);
                      });
  else
    for (std::size_t b = 0; b < nblocks; ++b) run_block(b);
  for (std::size_t b = 0; b < nblocks; ++b) {
    faces.insert(faces.end(), block_faces[b].begin(), block_faces[b].end());
    result.seeds += block_seeds[b];
  }
  result.parallel_s += secondsSince(tp);
  return block_deferred;
}

// The serial seam pass: the seam's front, the blocks' deferred edges and the seeds near
// block faces, unrestricted.
void seamPass(surface::bpa::MeshState& state, const surface::PointGrid& grid, double r,
              const Fronts& fronts,
              const std::vector<std::vector<surface::bpa::EdgeKey>>& block_deferred, Ticker& ticker,
              std::vector<Eigen::Vector3i>& faces, BallPivotingResult& result) {
  const auto ts = Clock::now();
  std::fill(state.locked.begin(), state.locked.end(), 0);
  const std::size_t before_seam = faces.size();
  surface::bpa::FrontEngine seam(state, grid, r, -1, faces, std::ref(ticker));
  for (const auto& key : fronts.seam) seam.activate(key);
  for (const auto& list : block_deferred)
    for (const auto& key : list) seam.activate(key);
  seam.grow();
  seam.seedAndGrow(grid.order());
  result.seeds += seam.seeds();
  result.seam_faces += faces.size() - before_seam;
  result.seam_s += secondsSince(ts);
}

// The mesh on the input's vertices (faces mapped back from the grid's numbering), and
// the counts of boundary edges and used points.
void finishMesh(const PointCloud& cloud, const surface::bpa::MeshState& state,
                const std::vector<Eigen::Vector3i>& faces, const std::vector<int>& input_index,
                BallPivotingResult& result) {
  for (std::size_t v = 0; v < cloud.size(); ++v) {
    state.edges.forEach(
        int(v), [&](const surface::bpa::Edge& e) { result.boundary_edges += e.faces == 1; });
    result.used_points += state.used[v];
  }
  result.mesh.faces.resize(faces.size());
  tbb::parallel_for(std::size_t(0), faces.size(), [&](std::size_t i) {
    const Eigen::Vector3i& f = faces[i];
    result.mesh.faces[i] = {input_index[std::size_t(f[0])], input_index[std::size_t(f[1])],
                            input_index[std::size_t(f[2])]};
  });
  result.mesh.vertices = cloud.points;
  result.mesh.vertex_normals = cloud.normals;
}

}  // namespace

BallPivotingResult ballPivoting(const PointCloud& cloud, const BallPivotingParams& params,
                                Progress& progress) {
  const auto t0 = Clock::now();
  if (!cloud.hasNormals() || cloud.normals.size() != cloud.size())
    throw UsageError("ball pivoting needs oriented normals (estimate them first)");
  const std::vector<double> radii = sortedRadii(params);
  BallPivotingResult result;
  auto cellFor = [](double r) { return float(2.0 * r * (1.0 + 1e-6)); };
  auto blockCellsFor = [&](float cell_m) {
    return params.block_cells > 0 ? params.block_cells : chooseBlockCells(cloud.points, cell_m);
  };
  // The points are renumbered in the first grid's (block, cell) order, so that the
  // per-vertex state (edges, flags) of neighbouring points is adjacent in memory; the
  // faces are mapped back to the input indices at the end.
  progress.checkCancelled();
  auto grid = std::make_unique<surface::PointGrid>(cloud.points, cellFor(radii[0]),
                                                   blockCellsFor(cellFor(radii[0])), cloud.normals);
  const std::vector<Eigen::Vector3f> points = grid->sortedPoints(), normals = grid->sortedNormals();
  const std::vector<int> input_index = grid->renumber(points);
  surface::bpa::MeshState state(points, normals);
  std::vector<Eigen::Vector3i> faces;
  Ticker ticker{progress, std::uint64_t(2 * cloud.size()), {}, {}, {}};
  for (std::size_t ri = 0; ri < radii.size(); ++ri) {
    const double r = radii[ri];
    progress.checkCancelled();
    if (ri > 0) {
      grid.reset();
      const float cell_m = cellFor(r);
      grid = std::make_unique<surface::PointGrid>(points, cell_m, blockCellsFor(cell_m), normals);
    }
    if (ri == 0) result.blocks = grid->blockCount();
    ticker.message = "ball pivoting, r = " + std::to_string(r) + " m";
    const std::size_t faces_before = faces.size();
    const Fronts fronts = splitFronts(state, *grid, faces);
    const auto deferred =
        blockPass(state, *grid, r, fronts, params.parallel, ticker, faces, result);
    progress.checkCancelled();
    seamPass(state, *grid, r, fronts, deferred, ticker, faces, result);
    result.faces_per_radius.push_back(faces.size() - faces_before);
  }
  finishMesh(cloud, state, faces, input_index, result);
  result.wall_s = secondsSince(t0);
  return result;
}

double estimateBallRadius(const PointCloud& cloud, double spacing_factor) {
  if (cloud.size() < 2) throw UsageError("estimateBallRadius: need at least two points");
  const KdTree3f kd(cloud.points);
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 20000);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    std::uint32_t idx[2];
    float d2[2];
    if (kd.knn(cloud.points[i], 2, idx, d2) == 2 && d2[1] > 0) {
      sum += std::sqrt(double(d2[1]));
      ++count;
    }
  }
  if (count == 0) throw UsageError("estimateBallRadius: all points coincide");
  return spacing_factor * sum / double(count);
}

}  // namespace wl
