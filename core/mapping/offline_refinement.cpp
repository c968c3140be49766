#include "core/mapping/offline_refinement.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <set>

#include "core/common/stopwatch.hpp"
#include "core/mapping/map_accumulator.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/pose_graph.hpp"
#include "core/registration/registration_information.hpp"
#include "core/registration/voxel_map.hpp"

namespace wl {
namespace {

struct Candidate {
  std::size_t i = 0, j = 0;
  bool sequential = false;
};

// Sequential neighbours, and per scan the loop_neighbours closest scans in space that lie
// at least loop_min_separation_s away in time; each pair once, i < j.
std::vector<Candidate> candidatePairs(const std::vector<StampedPose>& nodes,
                                      const RefinementParams& p) {
  std::set<std::pair<std::size_t, std::size_t>> seen;
  std::vector<Candidate> out;
  const std::size_t n = nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 1;
         d <= static_cast<std::size_t>(std::max(p.sequential_neighbours, 1)) && i + d < n; ++d)
      if (seen.insert({i, i + d}).second) out.push_back({i, i + d, true});
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < n; ++j) {
      if (std::abs(nodes[j].t - nodes[i].t) < p.loop_min_separation_s) continue;
      const double d = (nodes[j].pose.translation() - nodes[i].pose.translation()).norm();
      if (d <= p.loop_radius_m) near.emplace_back(d, j);
    }
    std::sort(near.begin(), near.end());
    for (std::size_t k = 0;
         k < near.size() && k < static_cast<std::size_t>(std::max(p.loop_neighbours, 0)); ++k) {
      const std::size_t a = std::min(i, near[k].second), b = std::max(i, near[k].second);
      if (seen.insert({a, b}).second) out.push_back({a, b, false});
    }
  }
  return out;
}

// Map scans take the refined poses; tracking scans keep their pose relative to the map scan
// before them (or after, before the first).
RefinementResult finishRefinement(RefinementResult out, const PoseGraphResult& g,
                                  const std::vector<StampedPose>& nodes,
                                  const std::vector<std::size_t>& node_of,
                                  const Trajectory& trajectory,
                                  const std::vector<PointCloud>& scans,
                                  const RegistrationParams& rp,
                                  std::chrono::steady_clock::time_point t0) {
  const std::size_t n = nodes.size();
  double sum = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const double d = (g.poses[a].translation() - nodes[a].pose.translation()).norm();
    sum += d;
    out.max_change_m = std::max(out.max_change_m, d);
  }
  out.mean_change_m = sum / static_cast<double>(n);
  std::size_t a = 0;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    while (a + 1 < n && node_of[a + 1] <= k) ++a;
    const Pose correction = g.poses[a] * nodes[a].pose.inverse();
    out.trajectory[k].pose = correction * trajectory[k].pose;
  }
  MapAccumulator merged(rp.cell_size_m);
  for (std::size_t b = 0; b < n; ++b) merged.add(scans[b], g.poses[b]);
  out.map = merged.cloud();
  out.wall_s = secondsSince(t0);
  return out;
}

// Map re-registration: each map scan registered again, from its current pose, against
// the map of the other half of the scans (even against odd and odd against even: never
// against itself), both built from the current poses, with a position prior
// (map_prior_sigma_m); then the poses move together so that the first scan stays the map
// frame. Returns the refined poses.
std::vector<Pose> reRegisterAgainstMap(const std::vector<StampedPose>& nodes,
                                       const std::vector<PointCloud>& scans,
                                       const RegistrationParams& rp, const RefinementParams& p,
                                       Progress& progress, RefinementResult& out) {
  const std::size_t n = nodes.size();
  std::vector<Pose> cur;
  for (const auto& x : nodes) cur.push_back(x.pose);
  IcpParams ip = rp.fine.icp;
  ip.max_correspondence_m = rp.fine.correspondence_m > 0 ? rp.fine.correspondence_m : 0.5;
  for (int pass = 0; pass < p.map_passes; ++pass) {
    progress.update(n + (static_cast<std::size_t>(pass) * n) / p.map_passes, 2 * n,
                    "re-registration");
    VoxelMap half[2] = {VoxelMap(rp.map.voxel_m, rp.map.points_per_voxel),
                        VoxelMap(rp.map.voxel_m, rp.map.points_per_voxel)};
    for (std::size_t a = 0; a < n; ++a) half[a % 2].insert(scans[a], cur[a]);
    std::vector<Pose> next = cur;
    for (std::size_t a = 0; a < n; ++a) {
      IcpParams at = ip;
      at.prior_sigma_m = p.map_prior_sigma_m;
      at.prior_translation = cur[a].translation();
      const IcpResult r = icp(half[1 - a % 2], scans[a], cur[a], at);
      const bool failed = !r.converged && r.iterations < ip.max_iterations;
      const Pose change = cur[a].inverse() * r.transform;
      if (failed || r.overlap < p.min_overlap || change.translation().norm() > 0.5 ||
          rotationAngleDeg(change.linear()) > 3.0) {
        ++out.rejected_pairs;
        continue;
      }
      next[a] = r.transform;
    }
    const Pose fix = cur[0] * next[0].inverse();
    for (auto& x : next) x = fix * x;
    cur = next;
    ++out.iterations;
  }
  return cur;
}

// The pose graph's edges: each candidate pair registered from its online relative pose
// (point-to-plane, in parallel chunks so that progress and cancel stay responsive), kept
// with its information matrix when it converged close to that pose on enough matches.
// A failed neighbour pair keeps the online relative pose with a weak information (1 m and
// ~6 degrees), so that the chain stays connected.
std::vector<PoseGraphEdge> pairwiseEdges(
    const std::vector<StampedPose>& nodes, const std::vector<PointCloud>& scans,
    const std::vector<std::unique_ptr<IcpCloudTarget>>& targets, const RegistrationParams& rp,
    const RefinementParams& p, Progress& progress, RefinementResult& out) {
  const std::size_t n = nodes.size();
  const std::vector<Candidate> cand = candidatePairs(nodes, p);
  std::vector<std::optional<PoseGraphEdge>> edge_of(cand.size());
  IcpParams ip = rp.fine.icp;
  ip.max_correspondence_m = p.pair_correspondence_m;
  ip.metric = IcpMetric::PointToPlane;
  constexpr std::size_t kChunk = 64;
  for (std::size_t c0 = 0; c0 < cand.size(); c0 += kChunk) {
    progress.update(n + (c0 * n) / std::max<std::size_t>(cand.size(), 1), 2 * n,
                    "pairwise registrations");
    const std::size_t c1 = std::min(cand.size(), c0 + kChunk);
    tbb::parallel_for(c0, c1, [&](std::size_t c) {
      const Candidate& k = cand[c];
      const Pose z0 = nodes[k.i].pose.inverse() * nodes[k.j].pose;
      const IcpResult r = icp(*targets[k.i], scans[k.j], z0, ip);
      const bool failed = !r.converged && r.iterations < ip.max_iterations;
      const Pose change = z0.inverse() * r.transform;
      if (failed || r.overlap < p.min_overlap || change.translation().norm() > p.max_change_m ||
          rotationAngleDeg(change.linear()) > p.max_change_deg)
        return;
      const RegistrationInformation info =
          registrationInformation(*targets[k.i], scans[k.j], r.transform, ip.max_correspondence_m);
      if (info.correspondences < 50) return;
      PoseGraphEdge e;
      e.i = k.i;
      e.j = k.j;
      e.measured = r.transform;
      e.information = info.information;
      edge_of[c] = e;
    });
  }
  std::vector<PoseGraphEdge> edges;
  for (std::size_t c = 0; c < cand.size(); ++c) {
    if (!edge_of[c]) {
      ++out.rejected_pairs;
      if (cand[c].sequential && cand[c].j == cand[c].i + 1) {
        PoseGraphEdge e;
        e.i = cand[c].i;
        e.j = cand[c].j;
        e.measured = nodes[e.i].pose.inverse() * nodes[e.j].pose;
        e.information = Matrix6d::Identity() * 1.0;
        edges.push_back(e);
      }
      continue;
    }
    edges.push_back(*edge_of[c]);
    (cand[c].sequential ? out.sequential_edges : out.loop_edges)++;
  }
  out.edges = edges.size();
  return edges;
}

}  // namespace

RefinementResult refineTrajectory(const ScanSequence& seq, const Trajectory& trajectory,
                                  const std::vector<std::size_t>& indices,
                                  const std::vector<bool>& in_map, const RegistrationParams& rp,
                                  const RefinementParams& p, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  RefinementResult out;
  out.trajectory = trajectory;
  std::vector<std::size_t> node_of;  // trajectory index of each node
  for (std::size_t k = 0; k < trajectory.size(); ++k)
    if (in_map[k]) node_of.push_back(k);
  out.nodes = node_of.size();
  if (node_of.size() < 3) {  // nothing to refine; map stays empty (the caller keeps its own)
    out.wall_s = secondsSince(t0);
    return out;
  }
  std::vector<StampedPose> nodes;
  for (std::size_t k : node_of) nodes.push_back(trajectory[k]);

  // The map scans, sub-sampled as the registration saw them, each a k-d tree target.
  const std::size_t n = nodes.size();
  std::vector<PointCloud> scans(n);
  std::vector<std::unique_ptr<IcpCloudTarget>> targets(n);
  for (std::size_t a = 0; a < n; ++a) {
    progress.update(a, 2 * n, "loading map scans");
    scans[a] = prepareScan(seq.load(indices[node_of[a]]), indices[node_of[a]], rp).sampled;
  }
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t a) {
    targets[a] = std::make_unique<IcpCloudTarget>(scans[a], rp.fine.icp.normal_neighbours, true);
  });

  if (p.method == RefinementMethod::MapReRegistration) {
    PoseGraphResult g;
    g.poses = reRegisterAgainstMap(nodes, scans, rp, p, progress, out);
    return finishRefinement(out, g, nodes, node_of, trajectory, scans, rp, t0);
  }
  const std::vector<PoseGraphEdge> edges =
      pairwiseEdges(nodes, scans, targets, rp, p, progress, out);
  std::vector<Pose> initial;
  for (const auto& s : nodes) initial.push_back(s.pose);
  progress.update(2 * n - 1, 2 * n, "pose graph");
  const PoseGraphResult g = optimisePoseGraph(initial, edges);
  out.iterations = g.iterations;
  out.initial_cost = g.initial_cost;
  out.final_cost = g.final_cost;
  out.outlier_edges = g.outliers;
  return finishRefinement(out, g, nodes, node_of, trajectory, scans, rp, t0);
}

nlohmann::json toJson(const RefinementResult& r) {
  return {{"refined", r.nodes >= 3},
          {"nodes", r.nodes},
          {"edges", r.edges},
          {"sequential_edges", r.sequential_edges},
          {"loop_edges", r.loop_edges},
          {"rejected_pairs", r.rejected_pairs},
          {"outlier_edges", r.outlier_edges},
          {"iterations", r.iterations},
          {"initial_cost", r.initial_cost},
          {"final_cost", r.final_cost},
          {"mean_change_m", r.mean_change_m},
          {"max_change_m", r.max_change_m},
          {"compute_wall_s", r.wall_s}};
}

}  // namespace wl
