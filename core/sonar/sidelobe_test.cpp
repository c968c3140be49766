#include "core/sonar/sidelobe_test.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/sonar/detector_common.hpp"

namespace wl::sonar {

SidelobeTest::SidelobeTest(const SidelobeParams& p) : p_(p) {
  if (p_.beams < 0 || p_.window_bins < 1 || !(p_.margin > 0))
    throw UsageError("side-lobe test: beams >= 0, window_bins >= 1, margin > 0");
  gain_.resize(static_cast<std::size_t>(p_.beams) + 1, 0.0f);
  for (int k = 1; k <= p_.beams; ++k)
    gain_[k] = static_cast<float>(std::pow(10.0, p_.first_db / 10) / k);
}

void SidelobeTest::calibrate(const Ping& bg) {
  noise2_.clear();
  if (detail::isEmpty(bg) || !p_.enabled) return;
  const std::vector<float> mean = detail::boxMean(bg, 4, 8);
  // Rayleigh noise: E[x^2] = (4 / pi) E[x]^2.
  noise2_.resize(mean.size());
  for (std::size_t i = 0; i < mean.size(); ++i)
    noise2_[i] = static_cast<float>(4.0 / M_PI) * mean[i] * mean[i];
}

bool SidelobeTest::isSidelobe(const Ping& p, int b, int r) const {
  if (!enabled()) return false;
  const int r1 = std::min(p.bins, r + p_.window_bins);
  // Mean energy above the noise over the window, of beam bb.
  const auto excess = [&](int bb) {
    double e = 0;
    for (int q = r; q < r1; ++q) {
      const double x = p.at(q, bb);
      e += x * x - noise2_[p.index(q, bb)];
    }
    return std::max(0.0, e / std::max(1, r1 - r));
  };
  const double own = excess(b);
  double leak = 0;
  for (int k = 1; k <= p_.beams; ++k) {
    if (b - k >= 0) leak += gain_[k] * excess(b - k);
    if (b + k < p.beams) leak += gain_[k] * excess(b + k);
  }
  return own <= p_.margin * leak;
}

}  // namespace wl::sonar
