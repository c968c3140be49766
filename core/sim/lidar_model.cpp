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

PointCloud simulateLidarScan(const RayCaster& structure, const std::vector<float>& reflectivity,
                             const LidarSpec& spec, const Pose& T_sl, const WaterPlane& water,
                             std::uint64_t seed, std::uint64_t scan_index, LidarScanStats* stats,
                             std::vector<Eigen::Vector3f>* exact_hits) {
  const std::vector<double> elev = spec.elevationsDeg();
  const int L = static_cast<int>(elev.size());
  const int A = spec.azimuth_steps;
  std::vector<float> cos_e(L), sin_e(L);
  for (int i = 0; i < L; ++i) {
    cos_e[i] = static_cast<float>(std::cos(elev[i] * M_PI / 180));
    sin_e[i] = static_cast<float>(std::sin(elev[i] * M_PI / 180));
  }
  const Eigen::Matrix3f R = T_sl.linear().cast<float>();
  const Eigen::Vector3f origin = T_sl.translation().cast<float>();
  const Eigen::Vector3f n_w = water.normal.cast<float>();
  const float h0 = static_cast<float>(water.height(T_sl.translation()));
  const std::uint64_t stream = scan_index * 4;
  std::vector<Slot> slots(static_cast<std::size_t>(A) * L);
  std::vector<Eigen::Vector3f> exact(exact_hits ? slots.size() : 0);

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
          d_l[k] = Eigen::Vector3f(cos_e[l] * ca, cos_e[l] * sa, sin_e[l]);
          d_s[k] = R * d_l[k];
          o[k] = origin;
          const float hd = n_w.dot(d_s[k]);
          t_water[k] = hd < 0 ? -h0 / hd : std::numeric_limits<float>::infinity();
        }
        if (spec.packets)
          structure.castPacket16(o, d_s, n, t_max, hits);
        else
          for (int k = 0; k < n; ++k) hits[k] = structure.castOne(o[k], d_s[k], t_max);
        for (int k = 0; k < n; ++k) {
          const std::size_t ray = static_cast<std::size_t>(a) * L + l0 + k;
          Slot& s = slots[ray];
          s.kind = 0;
          const bool solid =
              hits[k].hit() && hits[k].t < t_water[k] && hits[k].t >= spec.min_range_m;
          if (solid) {
            const float range = hits[k].t + static_cast<float>(spec.range_noise_m *
                                                               counterNormal(seed, stream, ray));
            const float cos_inc = std::abs(hits[k].normal.dot(d_s[k]));
            const float rho = reflectivity.empty() ? 0.5f : reflectivity[hits[k].face];
            // Lambertian-like return with a mild range falloff, plus receiver noise.
            float inten = rho * (0.15f + 0.85f * cos_inc) * (1.0f - 0.3f * hits[k].t / 100.0f);
            inten += 0.02f * static_cast<float>(counterNormal(seed, stream + 2, ray));
            const Eigen::Vector3f p = range * d_l[k];
            s = {p.x(), p.y(), p.z(), std::clamp(inten, 0.005f, 1.0f), 1};
            if (exact_hits) exact[ray] = o[k] + hits[k].t * d_s[k];
          } else if (t_water[k] < spec.spurious_max_range_m && t_water[k] >= spec.min_range_m &&
                     counterUniform(seed, stream + 1, ray) < spec.spurious_water_prob) {
            // Sparse spurious return from the water surface (foam, specular glints).
            const float range =
                t_water[k] + 0.05f * static_cast<float>(counterNormal(seed, stream + 3, ray));
            const Eigen::Vector3f p = range * d_l[k];
            const float inten =
                0.02f + 0.06f * static_cast<float>(counterUniform(seed, stream + 2, ray));
            s = {p.x(), p.y(), p.z(), inten, 2};
          }
        }
      }
    }
  });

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

}  // namespace wl::sim
