#include "core/eval/surface_metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/eval/surface_distance.hpp"
#include "core/eval/surface_sampling.hpp"

namespace wl {
namespace {

enum Part { kAll = 0, kAbove = 1, kBelow = 2 };

SurfaceStats& part(SurfaceMetrics& m, int k) {
  return k == kAll ? m.all : (k == kAbove ? m.above : m.below);
}

bool submerged(const TriangleMesh& m, std::int64_t f) {
  return !m.face_submerged.empty() && m.face_submerged[static_cast<std::size_t>(f)] != 0;
}

void accuracy(SurfaceMetrics& out, const std::vector<Eigen::Vector3f>& rec,
              const TriangleMesh& truth, const std::vector<std::uint8_t>& structure,
              Progress& progress) {
  const MeshDistance dist(truth);
  const NearestFace near = dist.query(rec, progress);
  std::vector<float> d[3];
  out.reconstruction_part.assign(rec.size(), SurfaceMetrics::kNotMeasured);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const std::int64_t f = near.face[i];
    if (f < 0) continue;
    if (!structure.empty() && !structure[static_cast<std::size_t>(f)]) {
      ++out.excluded_reconstruction_samples;
      continue;
    }
    const bool below = submerged(truth, f);
    out.reconstruction_part[i] = below ? SurfaceMetrics::kBelow : SurfaceMetrics::kAbove;
    d[kAll].push_back(near.distance_m[i]);
    d[below ? kBelow : kAbove].push_back(near.distance_m[i]);
  }
  for (int k = 0; k < 3; ++k) {
    SurfaceStats& s = part(out, k);
    s.accuracy_samples = d[k].size();
    if (d[k].empty()) continue;
    double sum = 0.0;
    for (float x : d[k]) sum += x;
    s.accuracy_mean_m = sum / static_cast<double>(d[k].size());
    s.accuracy_p95_m = percentile(std::move(d[k]), 95.0);
  }
}

void completeness(SurfaceMetrics& out, const std::vector<Eigen::Vector3f>& rec,
                  const TriangleMesh& truth, const std::vector<std::uint8_t>& structure,
                  const PointNeighbours* observed, const SurfaceMetricsParams& p,
                  Progress& progress) {
  const SurfaceSamples samples = sampleSurface(truth, p.truth_spacing_m, structure);
  const PointNeighbours nn(rec);
  const std::vector<float> d = nn.nearestDistance(samples.points, progress);
  // A truth sample is observed when an observed hit lies within the same tolerance as
  // completeness (docs/metrics.md, "Observed surface").
  std::vector<float> d_obs;
  if (observed) {
    progress.setStage("evaluate: observed surface");
    d_obs = observed->nearestDistance(samples.points, progress);
  }
  std::size_t n[3] = {0, 0, 0}, hit[3] = {0, 0, 0}, seen[3] = {0, 0, 0}, seen_hit[3] = {0, 0, 0};
  for (std::size_t i = 0; i < d.size(); ++i) {
    const int k = submerged(truth, samples.face[i]) ? kBelow : kAbove;
    const bool close = d[i] <= p.completeness_threshold_m;
    ++n[kAll];
    ++n[k];
    hit[kAll] += close;
    hit[k] += close;
    if (observed && d_obs[i] <= p.completeness_threshold_m) {
      ++seen[kAll];
      ++seen[k];
      seen_hit[kAll] += close;
      seen_hit[k] += close;
    }
  }
  // Areas per part from the faces themselves (exact), not from sample counts.
  for (std::size_t f = 0; f < truth.faces.size(); ++f) {
    if (!structure.empty() && !structure[f]) continue;
    const auto& ix = truth.faces[f];
    const Eigen::Vector3d a = truth.vertices[ix[0]].cast<double>();
    const double area = 0.5 * (truth.vertices[ix[1]].cast<double>() - a)
                                  .cross(truth.vertices[ix[2]].cast<double>() - a)
                                  .norm();
    out.all.truth_area_m2 += area;
    part(out, submerged(truth, static_cast<std::int64_t>(f)) ? kBelow : kAbove).truth_area_m2 +=
        area;
  }
  for (int k = 0; k < 3; ++k) {
    SurfaceStats& s = part(out, k);
    s.completeness_samples = n[k];
    if (n[k] > 0)
      s.completeness_pct = 100.0 * static_cast<double>(hit[k]) / static_cast<double>(n[k]);
    if (!observed) continue;
    s.observed_samples = seen[k];
    s.observed_complete_samples = seen_hit[k];
    if (n[k] > 0) s.observed_pct = 100.0 * static_cast<double>(seen[k]) / static_cast<double>(n[k]);
    if (seen[k] > 0)
      s.completeness_observed_pct =
          100.0 * static_cast<double>(seen_hit[k]) / static_cast<double>(seen[k]);
  }
}

}  // namespace

double percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0.0;
  const double pos = std::clamp(q, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(lo);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double a = v[lo];
  if (lo + 1 >= v.size() || frac == 0.0) return a;
  const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
  return a + frac * (b - a);
}

SurfaceMetrics computeSurfaceMetrics(const std::vector<Eigen::Vector3f>& reconstruction,
                                     const TriangleMesh& truth,
                                     const std::vector<std::uint8_t>& structure_faces,
                                     const SurfaceMetricsParams& p, Progress& progress) {
  return computeSurfaceMetrics(reconstruction, truth, structure_faces,
                               static_cast<const PointNeighbours*>(nullptr), p, progress);
}

SurfaceMetrics computeSurfaceMetrics(const std::vector<Eigen::Vector3f>& reconstruction,
                                     const TriangleMesh& truth,
                                     const std::vector<std::uint8_t>& structure_faces,
                                     const std::vector<Eigen::Vector3f>* observed,
                                     const SurfaceMetricsParams& p, Progress& progress) {
  if (!observed)
    return computeSurfaceMetrics(reconstruction, truth, structure_faces,
                                 static_cast<const PointNeighbours*>(nullptr), p, progress);
  const PointNeighbours obs(*observed);
  return computeSurfaceMetrics(reconstruction, truth, structure_faces, &obs, p, progress);
}

SurfaceMetrics computeSurfaceMetrics(const std::vector<Eigen::Vector3f>& reconstruction,
                                     const TriangleMesh& truth,
                                     const std::vector<std::uint8_t>& structure_faces,
                                     const PointNeighbours* observed, const SurfaceMetricsParams& p,
                                     Progress& progress) {
  truth.checkConsistent();
  if (!structure_faces.empty() && structure_faces.size() != truth.faces.size())
    throw UsageError("computeSurfaceMetrics: structure face mask size differs from the truth mesh");
  if (!(p.completeness_threshold_m > 0) || !(p.truth_spacing_m > 0))
    throw UsageError("computeSurfaceMetrics: threshold and spacing must be positive");
  SurfaceMetrics out;
  for (std::uint8_t s : structure_faces) out.excluded_truth_faces += (s == 0);
  progress.setStage("evaluate: accuracy");
  accuracy(out, reconstruction, truth, structure_faces, progress);
  progress.setStage("evaluate: completeness");
  completeness(out, reconstruction, truth, structure_faces, observed, p, progress);
  return out;
}

}  // namespace wl
