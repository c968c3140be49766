#pragma once
// Characteristic lengths L, W, D of a structure and the ratio error of the seed paper
// (Sec. 5, Fig. 19: L/W and L/D compared with the real structure's; docs/metrics.md).
// Definitions are those of the simulator's truth.json (core/sim, docs/sim.md), on the
// part above the waterline in the structure frame (z up): L the extent along x, W the
// extent along y, D the height of the top over the waterline level. Extents here are
// robust: spans between a lower and an upper percentile of the coordinates, so stray
// points (spurious water returns, a misregistered scan's few points) do not stretch them.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace wl {

struct CharacteristicLengths {
  double L_m = 0, W_m = 0, D_m = 0;
};

struct CharacteristicParams {
  double lower_pct = 1.0;  // percentiles bounding the robust extent
  double upper_pct = 99.0;
};

// above_water: points (or surface samples) of the above-water part, structure frame.
CharacteristicLengths measureLengths(const std::vector<Eigen::Vector3f>& above_water,
                                     double waterline_z_m, const CharacteristicParams& p = {});

// 100 * mean(|(L/W)_r / (L/W)_t - 1|, |(L/D)_r / (L/D)_t - 1|); empty when a length
// is not positive (a ratio is undefined).
std::optional<double> ratioErrorPct(const CharacteristicLengths& reconstruction,
                                    const CharacteristicLengths& truth);

}  // namespace wl
