#include "core/surface/poisson.hpp"

#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <thread>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/common/third_party_output.hpp"
#include "core/spatial/kd_tree.hpp"
#include "core/surface/mesh_cleanup.hpp"

namespace wl {
namespace {

using Clock = std::chrono::steady_clock;

struct Solved {
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<pcl::Vertices> polygons;
};

// Solves launched and not yet returned (counted up before the thread starts, down by the
// solve itself before its result becomes ready), and those of them whose caller was
// cancelled. A solve's state goes running -> finished, or running -> abandoned ->
// finished; whichever side loses the race for running undoes its count, so
// g_solves_abandoned counts exactly the abandoned, unfinished solves.
enum : int { kRunning = 0, kAbandoned = 1, kFinished = 2 };
std::atomic<std::size_t> g_solves_running{0};
std::atomic<int> g_solves_abandoned{0};
struct SolveDone {
  std::shared_ptr<std::atomic<int>> state;
  ~SolveDone() {
    int expected = kRunning;
    if (!state->compare_exchange_strong(expected, kFinished)) {
      state->store(kFinished);
      --g_solves_abandoned;
    }
    --g_solves_running;
  }
};
void abandon(std::atomic<int>& state) {
  ++g_solves_abandoned;
  int expected = kRunning;
  if (!state.compare_exchange_strong(expected, kAbandoned))
    --g_solves_abandoned;  // finished meanwhile
}

}  // namespace

std::size_t trimBySamples(TriangleMesh& mesh, const PointCloud& samples, double max_distance_m,
                          double density_radius_m, double density_quantile) {
  if (mesh.vertices.empty() || samples.empty()) return 0;
  const KdTree3f kd(samples.points);
  const std::size_t nv = mesh.vertices.size();
  std::vector<char> remove(nv, 0);
  std::vector<std::uint32_t> count(nv, 0);
  const bool by_density = density_quantile > 0 && density_radius_m > 0;
  const auto radius = float(density_radius_m);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        if (max_distance_m > 0) {
                          std::uint32_t idx;
                          float d2;
                          if (kd.knn(mesh.vertices[v], 1, &idx, &d2) == 1 &&
                              double(d2) > max_distance_m * max_distance_m)
                            remove[v] = 1;
                        }
                        if (by_density) {
                          count[v] = std::uint32_t(kd.countWithin(mesh.vertices[v], radius));
                        }
                      }
                    });
  if (by_density) {
    std::vector<std::uint32_t> sorted = count;
    const std::size_t q =
        std::min(nv - 1, std::size_t(std::clamp(density_quantile, 0.0, 1.0) * double(nv)));
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(q), sorted.end());
    const std::uint32_t threshold = sorted[q];
    for (std::size_t v = 0; v < nv; ++v)
      if (count[v] < threshold) remove[v] = 1;
  }
  const std::size_t removed = std::size_t(std::count(remove.begin(), remove.end(), 1));
  if (removed == 0) return 0;
  std::size_t out = 0;
  const bool sub = !mesh.face_submerged.empty();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    if (remove[std::size_t(t[0])] || remove[std::size_t(t[1])] || remove[std::size_t(t[2])])
      continue;
    mesh.faces[out] = t;
    if (sub) mesh.face_submerged[out] = mesh.face_submerged[f];
    ++out;
  }
  mesh.faces.resize(out);
  if (sub) mesh.face_submerged.resize(out);
  CleanupParams only_unreferenced;
  only_unreferenced.merge_distance_m = -1;
  only_unreferenced.fix_non_manifold_edges = false;
  only_unreferenced.orient = false;
  only_unreferenced.split_non_manifold_vertices = false;
  cleanMesh(mesh, only_unreferenced);
  return removed;
}

std::size_t poissonSolvesRunning() { return g_solves_running.load(); }

namespace {

void checkPoissonInput(const PointCloud& cloud, const PoissonParams& params) {
  if (!cloud.hasNormals() || cloud.normals.size() != cloud.size())
    throw UsageError("Poisson reconstruction needs oriented normals (estimate them first)");
  if (params.depth < 1 || params.depth > 16) throw UsageError("Poisson depth must be within 1..16");
  if (!(params.trim_distance_m >= 0))
    throw UsageError(
        "Poisson trim_distance_m must be >= 0 (0 = automatic, infinity = no distance trimming)");
  if (cloud.size() < 4) throw UsageError("Poisson reconstruction needs at least 4 points");
}

std::shared_ptr<pcl::PointCloud<pcl::PointNormal>> toPcl(const PointCloud& cloud) {
  auto input = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  input->resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = (*input)[i];
    p.x = cloud.points[i].x();
    p.y = cloud.points[i].y();
    p.z = cloud.points[i].z();
    p.normal_x = cloud.normals[i].x();
    p.normal_y = cloud.normals[i].y();
    p.normal_z = cloud.normals[i].z();
  }
  return input;
}

// PCL's solve on a detached worker, so that a cancel is honoured within ~100 ms (the
// solve is then abandoned and finishes on its own; the next call waits for it). Progress
// is elapsed time against expect_s, as PCL reports none.
std::shared_ptr<Solved> solveCancellable(std::shared_ptr<pcl::PointCloud<pcl::PointNormal>> input,
                                         const PoissonParams& params, double expect_s,
                                         Progress& progress) {
  auto state = std::make_shared<std::atomic<int>>(kRunning);
  auto task =
      std::make_shared<std::packaged_task<std::shared_ptr<Solved>()>>([input, params, state] {
        const SolveDone done{state};  // destroyed (counts down) before the result is stored
        pcl::Poisson<pcl::PointNormal> poisson;
        poisson.setDepth(params.depth);
        poisson.setPointWeight(float(params.point_weight));
        poisson.setSamplesPerNode(float(params.samples_per_node));
        poisson.setScale(float(params.scale));
        poisson.setManifold(true);
        poisson.setInputCloud(input);
        auto out = std::make_shared<Solved>();
        poisson.reconstruct(out->vertices, out->polygons);
        return out;
      });
  auto future = task->get_future();
  // PCL's solver prints to stdout and stderr ("Vertex pair not in list", "Initial residual
  // too low"): kept out of the terminal while this function waits for it (a solve left
  // behind by a cancel may still print after it returns).
  const ThirdPartyOutputScope third_party_output;
  while (g_solves_abandoned.load() > 0) {  // the solve of a cancelled call
    progress.message("waiting for a cancelled Poisson solve to finish");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ++g_solves_running;
  try {
    std::thread([task] { (*task)(); }).detach();
  } catch (...) {
    --g_solves_running;
    throw;
  }
  const auto ts = Clock::now();
  try {
    while (future.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready)
      progress.update(std::uint64_t(std::min(0.95, secondsSince(ts) / expect_s) * 1000), 1000,
                      "Poisson solve");
  } catch (...) {  // cancelled (or the progress sink threw): leave the solve behind
    abandon(*state);
    throw;
  }
  return future.get();  // rethrows a solver exception
}

TriangleMesh meshFromSolved(const Solved& solved) {
  TriangleMesh m;
  m.vertices.resize(solved.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    m.vertices[i] = solved.vertices[i].getVector3fMap();
  m.faces.reserve(solved.polygons.size());
  for (const auto& poly : solved.polygons) {
    const auto& v = poly.vertices;
    for (std::size_t k = 1; k + 1 < v.size(); ++k)  // fan (PCL's output is triangles)
      m.faces.emplace_back(int(v[0]), int(v[k]), int(v[k + 1]));
  }
  return m;
}

}  // namespace

PoissonResult poissonReconstruct(const PointCloud& cloud, const PoissonParams& params,
                                 Progress& progress) {
  const auto t0 = Clock::now();
  checkPoissonInput(cloud, params);
  PoissonResult result;
  const Bounds3f b = cloud.bounds();
  const double extent = double((b.max - b.min).maxCoeff());
  result.leaf_size_m = extent * params.scale / double(1 << params.depth);

  const auto ts = Clock::now();
  // A rough 40 s per million points for the progress bar.
  const double expect_s = 4.0 + 40.0 * double(cloud.size()) / 1e6;
  const std::shared_ptr<Solved> solved = solveCancellable(toPcl(cloud), params, expect_s, progress);
  result.solve_s = secondsSince(ts);
  result.mesh = meshFromSolved(*solved);
  TriangleMesh& m = result.mesh;
  result.raw_vertices = m.vertices.size();
  result.raw_faces = m.faces.size();
  progress.update(960, 1000, "Poisson trimming");

  const auto tt = Clock::now();
  const double trim_m = params.trim_distance_m == 0
                            ? std::max(2.0 * result.leaf_size_m, params.min_trim_distance_m)
                            : params.trim_distance_m;
  result.trimmed_vertices =
      trimBySamples(m, cloud, trim_m, result.leaf_size_m, params.density_trim_quantile);
  computeVertexNormals(m);
  result.trim_s = secondsSince(tt);
  progress.update(1000, 1000, "Poisson done");
  result.wall_s = secondsSince(t0);
  return result;
}

}  // namespace wl
