#include "core/sonar/detector_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"

namespace wl::sonar::detail {

bool isEmpty(const Ping& p) { return p.bins <= 0 || p.beams <= 0; }

void requireSamples(const Ping& p, const std::string& who) {
  if (p.intensity.size() != static_cast<std::size_t>(std::max(p.bins, 0)) *
                                static_cast<std::size_t>(std::max(p.beams, 0)))
    throw UsageError(who + ": ping intensity does not hold bins x beams samples");
}

void CalibratedShape::reset(const Ping& bg, const NearRangeParams& near, const std::string& who) {
  requireSamples(bg, who);
  bins = bg.bins;
  beams = bg.beams;
  first_bin = firstBin(bg, near);
}

void CalibratedShape::require(const Ping& p, const std::string& who) const {
  requireSamples(p, who);
  if (bins <= 0) throw UsageError(who + ": detect() before calibrate() on a background ping");
  if (p.bins != bins || p.beams != beams)
    throw UsageError(who + ": ping is " + std::to_string(p.bins) + " x " + std::to_string(p.beams) +
                     ", the background was " + std::to_string(bins) + " x " +
                     std::to_string(beams));
}

void requirePfa(double pfa, const std::string& who) {
  if (!(pfa > 0 && pfa < 0.5)) throw UsageError(who + ": false-alarm rate must be in (0, 0.5)");
}

double calibrateFactor(std::vector<float> ratios, double pfa, double at_least) {
  if (ratios.empty()) return at_least;
  const std::size_t n = ratios.size();
  const auto allowed = static_cast<std::size_t>(std::floor(pfa * static_cast<double>(n)));
  if (allowed >= n) return at_least;
  // After nth_element, at most `allowed` ratios lie above the one at n - 1 - allowed.
  const auto kth = ratios.begin() + static_cast<std::ptrdiff_t>(n - 1 - allowed);
  std::nth_element(ratios.begin(), kth, ratios.end());
  double a = *kth;
  if (!std::isfinite(a)) a = 1e6;
  return std::max(a, at_least);
}

double calibrateOnDetections(const std::function<std::size_t(double)>& count, std::size_t allowed,
                             double hi) {
  if (count(1.0) <= allowed || !(hi > 1)) return 1.0;
  double lo = 1.0;  // count(lo) > allowed >= count(hi)
  while (hi / lo > 1.001) {
    const double mid = std::sqrt(lo * hi);
    (count(mid) <= allowed ? hi : lo) = mid;
  }
  return hi;
}

std::size_t allowedDetections(const Ping& p, double pfa) {
  return static_cast<std::size_t>(std::floor(pfa * static_cast<double>(p.intensity.size())));
}

std::vector<float> boxMean(const Ping& p, int half_bins, int half_beams) {
  const int R = p.bins, B = p.beams;
  // Integral image with a zero first row and column.
  std::vector<double> I(static_cast<std::size_t>(R + 1) * (B + 1), 0.0);
  const auto at = [&](int r, int b) -> double& {
    return I[static_cast<std::size_t>(r) * (B + 1) + b];
  };
  for (int r = 0; r < R; ++r)
    for (int b = 0; b < B; ++b)
      at(r + 1, b + 1) = p.at(r, b) + at(r, b + 1) + at(r + 1, b) - at(r, b);
  std::vector<float> m(static_cast<std::size_t>(R) * B);
  for (int r = 0; r < R; ++r) {
    const int r0 = std::max(0, r - half_bins), r1 = std::min(R, r + half_bins + 1);
    for (int b = 0; b < B; ++b) {
      const int b0 = std::max(0, b - half_beams), b1 = std::min(B, b + half_beams + 1);
      const double s = at(r1, b1) - at(r0, b1) - at(r1, b0) + at(r0, b0);
      m[p.index(r, b)] = static_cast<float>(s / ((r1 - r0) * (b1 - b0)));
    }
  }
  return m;
}

namespace {
// The median of bg's bin r across the beams.
float rowMedian(const Ping& bg, int r, std::vector<std::uint16_t>& row) {
  row.resize(static_cast<std::size_t>(bg.beams));
  for (int b = 0; b < bg.beams; ++b) row[static_cast<std::size_t>(b)] = bg.at(r, b);
  const auto mid = row.begin() + static_cast<std::ptrdiff_t>(row.size() / 2);
  std::nth_element(row.begin(), mid, row.end());
  return *mid;
}
}  // namespace

int firstBin(const Ping& bg, const NearRangeParams& n) {
  if (isEmpty(bg)) return 0;
  int first = 0;
  if (bg.bin_size_m > 0)
    while (first < bg.bins && bg.binRange(first) < n.min_range_m) ++first;
  if (!(n.ringdown_factor > 0)) return first;
  constexpr int kAfter = 8;  // bins whose lowest level the ring-down is compared with
  const int span = bg.bins / 4;
  std::vector<std::uint16_t> row;
  std::vector<float> level(static_cast<std::size_t>(std::min(bg.bins, span + kAfter + 1)));
  for (std::size_t r = 0; r < level.size(); ++r) level[r] = rowMedian(bg, static_cast<int>(r), row);
  int ring = 0;
  while (ring < span && ring + kAfter < static_cast<int>(level.size())) {
    const float after =
        *std::min_element(level.begin() + ring + 1, level.begin() + ring + 1 + kAfter);
    if (!(level[static_cast<std::size_t>(ring)] > n.ringdown_factor * after)) break;
    ++ring;
  }
  return std::max(first, ring);
}

void maskNearRange(int first, int beams, std::vector<float>& v, float value) {
  const std::size_t n = std::min(v.size(), static_cast<std::size_t>(std::max(first, 0)) *
                                               static_cast<std::size_t>(std::max(beams, 0)));
  std::fill(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), value);
}

float parabolicOffset(float ym, float y0, float yp) {
  const float den = ym - 2 * y0 + yp;
  if (!(den < 0)) return 0;
  const float d = 0.5f * (ym - yp) / den;
  return std::clamp(d, -0.5f, 0.5f);
}

}  // namespace wl::sonar::detail
