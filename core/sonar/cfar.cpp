#include "core/sonar/cfar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/common/error.hpp"
#include "core/sonar/detector_common.hpp"
#include "core/sonar/echo_runs.hpp"

namespace wl::sonar {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

// CA, SO, GO: the side means from per-beam prefix sums, one row at a time so the loop
// over beams vectorises. SO compares the two sides only where both hold at least half the
// training cells; near the ends of the beam it takes the fuller side alone (a mean over
// one or two cells is often near zero, and the smaller-of would then let the few cells
// there set alpha for the whole ping). GO takes the greater of the sides that exist (a
// short side can only raise its threshold).
template <CfarKind K>
void meanStatistic(const Ping& p, int G, int T, std::vector<float>& z) {
  const int R = p.bins, B = p.beams;
  // Scratch per thread: a ping-sized allocation per call costs more than the CFAR itself
  // (fresh pages are faulted in and zeroed).
  thread_local std::vector<std::uint32_t> P;
  P.resize(static_cast<std::size_t>(R + 1) * B);
  std::fill(P.begin(), P.begin() + B, 0u);
  for (int r = 0; r < R; ++r)
    for (int b = 0; b < B; ++b)
      P[static_cast<std::size_t>(r + 1) * B + b] =
          P[static_cast<std::size_t>(r) * B + b] + p.at(r, b);
  const auto row = [&](int r) { return P.data() + static_cast<std::size_t>(r) * B; };
  for (int r = 0; r < R; ++r) {
    const int lo1 = std::clamp(r - G - T, 0, R), hi1 = std::clamp(r - G, 0, R);
    const int lo2 = std::clamp(r + G + 1, 0, R), hi2 = std::clamp(r + G + T + 1, 0, R);
    int n1 = hi1 - lo1, n2 = hi2 - lo2;
    const float i1 = n1 > 0 ? 1.0f / n1 : 0, i2 = n2 > 0 ? 1.0f / n2 : 0;
    if (K == CfarKind::SmallestOf && 2 * std::min(n1, n2) < T) (n1 < n2 ? n1 : n2) = 0;
    const float in = hi1 - lo1 + hi2 - lo2 > 0 ? 1.0f / (hi1 - lo1 + hi2 - lo2) : 0;
    const std::uint32_t *a1 = row(lo1), *b1 = row(hi1), *a2 = row(lo2), *b2 = row(hi2);
    float* out = z.data() + static_cast<std::size_t>(r) * B;
    for (int b = 0; b < B; ++b) {
      const float s1 = static_cast<float>(b1[b] - a1[b]), s2 = static_cast<float>(b2[b] - a2[b]);
      if constexpr (K == CfarKind::CellAveraging) {
        out[b] = (s1 + s2) * in;
      } else if constexpr (K == CfarKind::SmallestOf) {
        out[b] = n1 == 0 ? s2 * i2 : (n2 == 0 ? s1 * i1 : std::min(s1 * i1, s2 * i2));
      } else {
        out[b] = n1 == 0 ? s2 * i2 : (n2 == 0 ? s1 * i1 : std::max(s1 * i1, s2 * i2));
      }
    }
    if (hi1 - lo1 + hi2 - lo2 == 0) std::fill(out, out + B, kInf);
  }
}

// The training cells of bin r: [lo1, hi1) before the guard cells, [lo2, hi2) after.
struct Training {
  int lo1, hi1, lo2, hi2;
  int n() const { return hi1 - lo1 + hi2 - lo2; }
};
Training training(int r, int R, int G, int T) {
  return {std::clamp(r - G - T, 0, R), std::clamp(r - G, 0, R), std::clamp(r + G + 1, 0, R),
          std::clamp(r + G + T + 1, 0, R)};
}
int osRank(double rank, int n) { return std::clamp(static_cast<int>(std::lround(rank * n)), 1, n); }

// The exact OS statistic of cell (r, b): the k-th smallest of its training cells.
float osCell(const Ping& p, int G, int T, double rank, int r, int b, std::vector<float>& w) {
  const Training t = training(r, p.bins, G, T);
  const int n = t.n();
  if (n == 0) return kInf;
  w.clear();
  for (int i = t.lo1; i < t.hi1; ++i) w.push_back(p.at(i, b));
  for (int i = t.lo2; i < t.hi2; ++i) w.push_back(p.at(i, b));
  const auto kth = w.begin() + (osRank(rank, n) - 1);
  std::nth_element(w.begin(), kth, w.end());
  return *kth;
}

// OS thresholds for detection. A cell fires when x > alpha Z_k, i.e. when at least k of
// its training cells are below x / alpha: that count is taken for a whole row of beams
// at once (it vectorises); the exact threshold alpha Z_k is then computed only for the
// cells that may fire and the `back` + 1 cells before each (the leading edge and its
// hysteresis read them). Every other cell gets its own intensity as threshold: below.
void osThresholds(const Ping& p, int G, int T, double rank, float alpha, int back,
                  std::vector<float>& thr) {
  const int R = p.bins, B = p.beams;
  // Integers throughout: a training cell w below x / alpha has w < floor(x / alpha) + 1
  // (equality is let in too: a superset of the cells that fire).
  thread_local std::vector<std::uint8_t> need;
  thread_local std::vector<std::uint16_t> y, cnt;
  need.assign(p.intensity.size(), 0);
  y.resize(static_cast<std::size_t>(B));
  cnt.resize(static_cast<std::size_t>(B));
  const float scale = (1.0f + 1e-6f) / alpha;
  const std::uint16_t* X = p.intensity.data();
  for (int r = 0; r < R; ++r) {
    const Training t = training(r, R, G, T);
    if (t.n() == 0) continue;
    const auto k = static_cast<std::uint16_t>(osRank(rank, t.n()));
    const std::uint16_t* x = X + static_cast<std::size_t>(r) * B;
    for (int b = 0; b < B; ++b)
      y[b] = static_cast<std::uint16_t>(
          std::min(65535, static_cast<int>(static_cast<float>(x[b]) * scale) + 1));
    std::fill(cnt.begin(), cnt.end(), std::uint16_t{0});
    const auto count = [&](int lo, int hi) {
      for (int q = lo; q < hi; ++q) {
        const std::uint16_t* w = X + static_cast<std::size_t>(q) * B;
        for (int b = 0; b < B; ++b) cnt[b] = static_cast<std::uint16_t>(cnt[b] + (w[b] < y[b]));
      }
    };
    count(t.lo1, t.hi1);
    count(t.lo2, t.hi2);
    for (int b = 0; b < B; ++b)
      if (cnt[b] >= k)
        for (int q = std::max(0, r - 1 - back); q <= r; ++q) need[p.index(q, b)] = 1;
  }
  thr.assign(p.intensity.begin(), p.intensity.end());  // below where not computed
  std::vector<float> w;
  for (int r = 0; r < R; ++r)
    for (int b = 0; b < B; ++b)
      if (need[p.index(r, b)]) thr[p.index(r, b)] = alpha * osCell(p, G, T, rank, r, b, w);
}
}  // namespace

CfarDetector::CfarDetector(const CfarParams& p, const NearRangeParams& near)
    : p_(p), near_(near), sidelobes_(p.sidelobes) {
  if (p_.guard < 0 || p_.train < 1) throw UsageError(name() + ": guard >= 0 and train >= 1 cells");
  if (!(p_.os_rank > 0 && p_.os_rank <= 1)) throw UsageError(name() + ": os_rank in (0, 1]");
  if (p_.merge_gap < 0) throw UsageError(name() + ": negative merge gap");
  if (!(p_.rise_fraction >= 0 && p_.rise_fraction <= 1) || p_.rise_bins < 0)
    throw UsageError(name() + ": rise_fraction in [0, 1], rise_bins >= 0");
  detail::requirePfa(p_.pfa, name());
}

std::string CfarDetector::name() const {
  switch (p_.kind) {
    case CfarKind::CellAveraging:
      return "cfar_ca";
    case CfarKind::SmallestOf:
      return "cfar_so";
    case CfarKind::GreatestOf:
      return "cfar_go";
    case CfarKind::OrderedStatistic:
      return "cfar_os";
  }
  return "cfar";
}

void CfarDetector::statistic(const Ping& p, std::vector<float>& z) const {
  z.resize(p.intensity.size());
  const int G = p_.guard, T = p_.train;
  switch (p_.kind) {
    case CfarKind::CellAveraging:
      meanStatistic<CfarKind::CellAveraging>(p, G, T, z);
      break;
    case CfarKind::SmallestOf:
      meanStatistic<CfarKind::SmallestOf>(p, G, T, z);
      break;
    case CfarKind::GreatestOf:
      meanStatistic<CfarKind::GreatestOf>(p, G, T, z);
      break;
    case CfarKind::OrderedStatistic: {
      std::vector<float> w;
      for (int r = 0; r < p.bins; ++r)
        for (int b = 0; b < p.beams; ++b) z[p.index(r, b)] = osCell(p, G, T, p_.os_rank, r, b, w);
      break;
    }
  }
}

void CfarDetector::thresholds(const Ping& p, double alpha, std::vector<float>& thr) const {
  const auto a = static_cast<float>(alpha);
  if (p_.kind == CfarKind::OrderedStatistic) {
    osThresholds(p, p_.guard, p_.train, p_.os_rank, a, p_.rise_fraction > 0 ? p_.rise_bins : 0,
                 thr);
  } else {
    statistic(p, thr);
    for (float& t : thr) t *= a;
  }
  detail::maskNearRange(shape_.first_bin, p.beams, thr);
}

std::vector<Detection> CfarDetector::runs(const Ping& p, const std::vector<float>& thr) const {
  const detail::EchoRunOptions o{.merge_gap = p_.merge_gap,
                                 .min_run = p_.min_run,
                                 .pick = detail::RunPick::All,
                                 .peak = p_.report == EchoReport::Peak,
                                 .refine = SubBin::Parabolic,
                                 .edge_offset_bins = p_.edge_offset_bins,
                                 .rise_fraction = p_.rise_fraction,
                                 .rise_bins = p_.rise_bins,
                                 .peak_offset_bins = p_.peak_offset_bins,
                                 .sidelobes = &sidelobes_,
                                 .min_bin = static_cast<float>(shape_.first_bin)};
  std::vector<Detection> out;
  for (int b = 0; b < p.beams; ++b) detail::echoRuns(p, thr, b, o, out);
  return out;
}

void CfarDetector::calibrate(const Ping& bg) {
  shape_.reset(bg, near_, name());
  alpha_ = 1;
  sidelobes_.calibrate(bg);
  if (detail::isEmpty(bg)) return;
  std::vector<float> z, ratio(bg.intensity.size());
  statistic(bg, z);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const float x = bg.intensity[i];
    ratio[i] = z[i] > 0 ? x / z[i] : (x > 0 ? kInf : 0.0f);  // inf / inf: no training cells
    if (std::isnan(ratio[i])) ratio[i] = 0;
  }
  detail::maskNearRange(shape_.first_bin, bg.beams, ratio, 0.0f);  // its cells cannot fire
  const double cell_alpha = detail::calibrateFactor(std::move(ratio), p_.pfa, 1.0);
  std::vector<float> thr;
  const auto count = [&](double a) {
    thresholds(bg, a, thr);
    return runs(bg, thr).size();
  };
  alpha_ = detail::calibrateOnDetections(count, detail::allowedDetections(bg, p_.pfa), cell_alpha);
}

std::vector<Detection> CfarDetector::detect(const Ping& ping) const {
  if (detail::isEmpty(ping)) return {};
  shape_.require(ping, name());
  thread_local std::vector<float> thr;
  thresholds(ping, alpha_, thr);
  return runs(ping, thr);
}

}  // namespace wl::sonar
