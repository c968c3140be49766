#include "core/eval/characteristic_lengths.hpp"

#include <cmath>

#include "core/eval/surface_metrics.hpp"

namespace wl {

CharacteristicLengths measureLengths(const std::vector<Eigen::Vector3f>& pts, double waterline_z_m,
                                     const CharacteristicParams& p) {
  CharacteristicLengths out;
  if (pts.empty()) return out;
  std::vector<float> c(pts.size());
  const auto axis = [&](int a) {
    for (std::size_t i = 0; i < pts.size(); ++i) c[i] = pts[i][a];
  };
  axis(0);
  out.L_m = percentile(c, p.upper_pct) - percentile(c, p.lower_pct);
  axis(1);
  out.W_m = percentile(c, p.upper_pct) - percentile(c, p.lower_pct);
  axis(2);
  out.D_m = percentile(c, p.upper_pct) - waterline_z_m;
  return out;
}

std::optional<double> ratioErrorPct(const CharacteristicLengths& r,
                                    const CharacteristicLengths& t) {
  if (!(r.L_m > 0 && r.W_m > 0 && r.D_m > 0 && t.L_m > 0 && t.W_m > 0 && t.D_m > 0))
    return std::nullopt;
  const double lw = std::abs((r.L_m / r.W_m) / (t.L_m / t.W_m) - 1.0);
  const double ld = std::abs((r.L_m / r.D_m) / (t.L_m / t.D_m) - 1.0);
  return 100.0 * 0.5 * (lw + ld);
}

}  // namespace wl
