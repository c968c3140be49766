#include "core/sim/lidar_model.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/rng.hpp"

namespace wl::sim {

std::vector<double> LidarSpec::elevationsDeg() const {
  // HDL-64E S2: upper block +2 .. -8.33, lower block -8.83 .. -24.8 (26.8 degrees).
  std::vector<double> e;
  const int upper = lasers / 2, lower = lasers - upper;
  for (int i = 0; i < upper; ++i) e.push_back(2.0 + (-8.33 - 2.0) * i / std::max(1, upper - 1));
  for (int i = 0; i < lower; ++i) e.push_back(-8.83 + (-24.8 + 8.83) * i / std::max(1, lower - 1));
  return e;
}

namespace {
struct Slot {
  float x, y, z, intensity;
  std::uint8_t kind;  // 0 none, 1 structure, 2 spurious water
};
}  // namespace

namespace {

// Fixed per scan: the sensor's pose, the water plane's height under it, and the beams.
struct ScanGeometry {
  std::vector<float> cos_e, sin_e;  // per laser
  Eigen::Matrix3f R;                // sensor to world
  Eigen::Vector3f origin;           // sensor position
  Eigen::Vector3f n_w;              // water normal
  float h0 = 0;                     // sensor height above the water plane
};

ScanGeometry scanGeometry(const LidarSpec& spec, const Pose& T_sl, const WaterPlane& water) {
  const std::vector<double> elev = spec.elevationsDeg();
  ScanGeometry g;
  for (const double e : elev) {
    g.cos_e.push_back(static_cast<float>(std::cos(e * M_PI / 180)));
    g.sin_e.push_back(static_cast<float>(std::sin(e * M_PI / 180)));
  }
  g.R = T_sl.linear().cast<float>();
  g.origin = T_sl.translation().cast<float>();
  g.n_w = water.normal.cast<float>();
  g.h0 = static_cast<float>(water.height(T_sl.translation()));
  return g;
}

// The return of one ray (kind 0: none): the structure's first hit before the water, with
// range noise and a Lambertian-like intensity; else, rarely, a spurious return from the
// water surface (foam, specular glints). Noise from counter-based streams, so the result
// depends on (seed, scan, ray) only, not on thread timing.
Slot rayReturn(const RayHit& hit, float t_water, const Eigen::Vector3f& d_l,
               const Eigen::Vector3f& d_s, const std::vector<float>& reflectivity,
               const LidarSpec& spec, std::uint64_t seed, std::uint64_t stream, std::size_t ray) {
  Slot s;
  s.kind = 0;
  const bool solid = hit.hit() && hit.t < t_water && hit.t >= spec.min_range_m;
  if (solid) {
    const float range =
        hit.t + static_cast<float>(spec.range_noise_m * counterNormal(seed, stream, ray));
    const float cos_inc = std::abs(hit.normal.dot(d_s));
    const float rho = reflectivity.empty() ? 0.5f : reflectivity[hit.face];
    // Lambertian-like return with a mild range falloff, plus receiver noise.
    float inten = rho * (0.15f + 0.85f * cos_inc) * (1.0f - 0.3f * hit.t / 100.0f);
    inten += 0.02f * static_cast<float>(counterNormal(seed, stream + 2, ray));
    const Eigen::Vector3f p = range * d_l;
    s = {p.x(), p.y(), p.z(), std::clamp(inten, 0.005f, 1.0f), 1};
  } else if (t_water < spec.spurious_max_range_m && t_water >= spec.min_range_m &&
             counterUniform(seed, stream + 1, ray) < spec.spurious_water_prob) {
    const float range = t_water + 0.05f * static_cast<float>(counterNormal(seed, stream + 3, ray));
    const Eigen::Vector3f p = range * d_l;
    const float inten = 0.02f + 0.06f * static_cast<float>(counterUniform(seed, stream + 2, ray));
    s = {p.x(), p.y(), p.z(), inten, 2};
  }
  return s;
}

// The slots with a return, in ray order, as the scan's cloud (and the exact hits of the
// structure's returns); the counts into stats.
PointCloud gatherReturns(const std::vector<Slot>& slots, const std::vector<Eigen::Vector3f>& exact,
                         LidarScanStats* stats, std::vector<Eigen::Vector3f>* exact_hits) {
  PointCloud cloud;
  std::size_t count = 0, spurious = 0;
  for (const Slot& s : slots) count += s.kind != 0;
  cloud.reserve(count);
  cloud.intensity.reserve(count);
  if (exact_hits) {
    exact_hits->clear();
    exact_hits->reserve(count);
  }
  for (std::size_t ray = 0; ray < slots.size(); ++ray) {
    const Slot& s = slots[ray];
    if (s.kind == 0) continue;
    cloud.points.emplace_back(s.x, s.y, s.z);
    cloud.intensity.push_back(s.intensity);
    spurious += s.kind == 2;
    if (exact_hits && s.kind == 1) exact_hits->push_back(exact[ray]);
  }
  if (stats) {
    stats->rays = slots.size();
    stats->returns = count;
    stats->spurious = spurious;
  }
  return cloud;
}

}  // namespace

PointCloud simulateLidarScan(const RayCaster& structure, const std::vector<float>& reflectivity,
                             const LidarSpec& spec, const Pose& T_sl, const WaterPlane& water,
                             std::uint64_t seed, std::uint64_t scan_index, LidarScanStats* stats,
                             std::vector<Eigen::Vector3f>* exact_hits) {
  const ScanGeometry g = scanGeometry(spec, T_sl, water);
  const int L = static_cast<int>(g.cos_e.size());
  const int A = spec.azimuth_steps;
  const std::uint64_t stream = scan_index * 4;
  std::vector<Slot> slots(static_cast<std::size_t>(A) * L);
  std::vector<Eigen::Vector3f> exact(exact_hits ? slots.size() : 0);
  // Columns of 16 lasers cast together (castPacket16), azimuth blocks in parallel.
  tbb::parallel_for(tbb::blocked_range<int>(0, A, 16), [&](const tbb::blocked_range<int>& r) {
    Eigen::Vector3f o[16], d_s[16], d_l[16];
    RayHit hits[16];
    for (int a = r.begin(); a != r.end(); ++a) {
      const double az = 2.0 * M_PI * a / A;
      const float ca = static_cast<float>(std::cos(az)), sa = static_cast<float>(std::sin(az));
      for (int l0 = 0; l0 < L; l0 += 16) {
        const int n = std::min(16, L - l0);
        float t_max = static_cast<float>(spec.max_range_m);
        float t_water[16];
        for (int k = 0; k < n; ++k) {
          const int l = l0 + k;
          d_l[k] = Eigen::Vector3f(g.cos_e[l] * ca, g.cos_e[l] * sa, g.sin_e[l]);
          d_s[k] = g.R * d_l[k];
          o[k] = g.origin;
          const float hd = g.n_w.dot(d_s[k]);
          t_water[k] = hd < 0 ? -g.h0 / hd : std::numeric_limits<float>::infinity();
        }
        if (spec.packets)
          structure.castPacket16(o, d_s, n, t_max, hits);
        else
          for (int k = 0; k < n; ++k) hits[k] = structure.castOne(o[k], d_s[k], t_max);
        for (int k = 0; k < n; ++k) {
          const std::size_t ray = static_cast<std::size_t>(a) * L + l0 + k;
          slots[ray] =
              rayReturn(hits[k], t_water[k], d_l[k], d_s[k], reflectivity, spec, seed, stream, ray);
          if (exact_hits && slots[ray].kind == 1) exact[ray] = o[k] + hits[k].t * d_s[k];
        }
      }
    }
  });
  return gatherReturns(slots, exact, stats, exact_hits);
}

}  // namespace wl::sim
