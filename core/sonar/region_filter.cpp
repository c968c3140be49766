#include "core/sonar/region_filter.hpp"

#include <algorithm>
#include <limits>

#include "core/common/error.hpp"
#include "core/sonar/detector_common.hpp"

namespace wl::sonar {

namespace {
// Boundaries between consecutive centres; cluster j holds values in (t[j-1], t[j]].
std::vector<float> boundaries(const std::vector<double>& c) {
  std::vector<float> t(c.size() - 1);
  for (std::size_t j = 0; j + 1 < c.size(); ++j) t[j] = static_cast<float>(0.5 * (c[j] + c[j + 1]));
  return t;
}
// Per beam, the strongest cell above its threshold: bin (-1: none) and value. Branch-free
// over a row (most noise cells pass the paper's threshold), so it vectorises.
void strongestKept(const Ping& ping, const std::vector<float>& thr, std::vector<int>& bin,
                   std::vector<float>& best) {
  const int B = ping.beams;
  for (int r = 0; r < ping.bins; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * B;
    const std::uint16_t* x = ping.intensity.data() + row;
    const float* t = thr.data() + row;
    for (int b = 0; b < B; ++b) {
      const float kept = x[b] > t[b] ? static_cast<float>(x[b]) : 0.0f;
      const bool take = kept > best[b];
      best[b] = take ? kept : best[b];
      bin[b] = take ? r : bin[b];
    }
  }
}

// Per beam, the first cell above its threshold (a beam is walked until it has one).
void firstKept(const Ping& ping, const std::vector<float>& thr, std::vector<int>& bin,
               std::vector<float>& best) {
  for (int b = 0; b < ping.beams; ++b)
    for (int r = 0; r < ping.bins; ++r) {
      const std::size_t i = ping.index(r, b);
      if (ping.intensity[i] > thr[i]) {
        bin[b] = r;
        best[b] = ping.intensity[i];
        break;
      }
    }
}
}  // namespace

std::vector<std::uint8_t> kmeans1d(const std::vector<float>& values, int k) {
  if (k < 1 || k > 255) throw UsageError("kmeans1d: cluster count must be in [1, 255]");
  std::vector<float> v = values;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  std::vector<std::uint8_t> label(n, 0);
  if (n == 0 || k == 1) return label;
  std::vector<double> S(n + 1, 0.0);  // prefix sums of the sorted values
  for (std::size_t i = 0; i < n; ++i) S[i + 1] = S[i] + v[i];
  std::vector<double> c(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j)
    c[j] = v[std::min(n - 1, static_cast<std::size_t>((j + 0.5) / k * n))];
  for (int iter = 0; iter < 200; ++iter) {
    const std::vector<float> t = boundaries(c);
    bool moved = false;
    std::size_t lo = 0;
    for (int j = 0; j < k; ++j) {
      const std::size_t hi =
          j + 1 < k
              ? static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), t[j]) - v.begin())
              : n;
      if (hi > lo) {
        const double m = (S[hi] - S[lo]) / static_cast<double>(hi - lo);
        moved = moved || m != c[j];
        c[j] = m;
      }
      lo = std::max(lo, hi);
    }
    if (!moved) break;
  }
  const std::vector<float> t = boundaries(c);
  for (std::size_t i = 0; i < n; ++i)
    label[i] =
        static_cast<std::uint8_t>(std::lower_bound(t.begin(), t.end(), values[i]) - t.begin());
  return label;
}

RegionFilterDetector::RegionFilterDetector(const RegionFilterParams& p, const NearRangeParams& near)
    : p_(p), near_(near) {
  if (p_.regions < 1 || p_.regions > 64)
    throw UsageError("regions detector: region count must be in [1, 64]");
  if (p_.smooth_half_bins < 0 || p_.smooth_half_beams < 0)
    throw UsageError("regions detector: negative smoothing window");
  if (p_.pfa != 0) detail::requirePfa(p_.pfa, "regions detector");
}

std::string RegionFilterDetector::name() const {
  if (p_.pfa > 0) return "regions_pfa";
  return p_.first_return ? "regions_first" : "regions";
}

void RegionFilterDetector::calibrate(const Ping& bg) {
  shape_.reset(bg, near_, name());
  factor_ = 1;
  label_.clear();
  region_thr_.assign(static_cast<std::size_t>(p_.regions), 0.0f);
  cell_thr_.clear();
  if (detail::isEmpty(bg)) return;
  label_ = kmeans1d(detail::boxMean(bg, p_.smooth_half_bins, p_.smooth_half_beams), p_.regions);
  // Mode of the raw background intensities per region (the lowest value on a tie).
  std::vector<std::uint32_t> hist(static_cast<std::size_t>(p_.regions) * 65536u, 0);
  for (std::size_t i = 0; i < bg.intensity.size(); ++i)
    ++hist[label_[i] * 65536u + bg.intensity[i]];
  for (int j = 0; j < p_.regions; ++j) {
    const auto first = hist.begin() + j * 65536;
    const auto it = std::max_element(first, first + 65536);
    region_thr_[j] = *it > 0 ? static_cast<float>(it - first) : static_cast<float>(bg.maxValue());
  }
  cell_thr_.resize(label_.size());
  for (std::size_t i = 0; i < label_.size(); ++i) cell_thr_[i] = region_thr_[label_[i]];
  detail::maskNearRange(shape_.first_bin, bg.beams, cell_thr_);
  if (p_.pfa > 0) calibrateFactorOn(bg);
}

// regions_pfa: the region modes times the smallest factor that leaves at most pfa
// detections per cell on the background.
void RegionFilterDetector::calibrateFactorOn(const Ping& bg) {
  std::vector<float> ratio(bg.intensity.size());
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    const float m = cell_thr_[i], x = bg.intensity[i];
    ratio[i] = m > 0 ? x / m : (x > 0 ? std::numeric_limits<float>::infinity() : 0.0f);
  }
  const double cell_factor = detail::calibrateFactor(std::move(ratio), p_.pfa, 1.0);
  const std::vector<float> mode = region_thr_;
  const auto apply = [&](double f) {
    for (std::size_t j = 0; j < mode.size(); ++j) region_thr_[j] = static_cast<float>(f) * mode[j];
    for (std::size_t i = 0; i < label_.size(); ++i) cell_thr_[i] = region_thr_[label_[i]];
    detail::maskNearRange(shape_.first_bin, bg.beams, cell_thr_);
  };
  const auto count = [&](double f) {
    apply(f);
    return detect(bg).size();
  };
  factor_ =
      detail::calibrateOnDetections(count, detail::allowedDetections(bg, p_.pfa), cell_factor);
  apply(factor_);
}

std::vector<Detection> RegionFilterDetector::detect(const Ping& ping) const {
  if (detail::isEmpty(ping)) return {};
  shape_.require(ping, name());
  std::vector<int> bin(static_cast<std::size_t>(shape_.beams), -1);
  std::vector<float> best(static_cast<std::size_t>(shape_.beams), 0.0f);
  (p_.first_return ? firstKept : strongestKept)(ping, cell_thr_, bin, best);
  std::vector<Detection> out;
  for (int b = 0; b < shape_.beams; ++b)
    if (bin[b] >= 0) {
      const float off = p_.first_return ? 0.0f : p_.peak_offset_bins;
      out.push_back({b, std::max(static_cast<float>(shape_.first_bin), bin[b] + off), best[b]});
    }
  return out;
}

}  // namespace wl::sonar
