#include "core/sonar/ping.hpp"

#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace wl::sonar {

void Ping::validate() const {
  const auto fail = [](const std::string& what) { throw UsageError("sonar ping: " + what); };
  if (bins <= 0 || beams <= 0) fail("no range bins or no beams");
  if (intensity.size() != static_cast<std::size_t>(bins) * static_cast<std::size_t>(beams))
    fail("intensity has " + std::to_string(intensity.size()) + " samples for " +
         std::to_string(bins) + " x " + std::to_string(beams));
  if (bearing_rad.size() != static_cast<std::size_t>(beams))
    fail("bearing table has " + std::to_string(bearing_rad.size()) + " entries for " +
         std::to_string(beams) + " beams");
  for (std::size_t b = 0; b < bearing_rad.size(); ++b) {
    if (!std::isfinite(bearing_rad[b]) || std::abs(bearing_rad[b]) > M_PI)
      fail("bearing " + std::to_string(b) + " is not an angle");
    if (b > 0 && !(bearing_rad[b] > bearing_rad[b - 1])) fail("bearings are not ascending");
  }
  if (!(bin_size_m > 0) || !std::isfinite(bin_size_m)) fail("bin size is not positive");
  if (!(range_start_m >= 0) || !std::isfinite(range_start_m)) fail("negative range start");
  // 1300-1700 m/s inclusive, the range every reader checks its input against first.
  if (!(sound_speed_mps >= 1300 && sound_speed_mps <= 1700))
    fail("sound speed " + std::to_string(sound_speed_mps) + " m/s is not that of water");
  if (bit_depth != 8 && bit_depth != 16) fail("bit depth must be 8 or 16");
  if (!row_gain.empty() && row_gain.size() != static_cast<std::size_t>(bins))
    fail("row gain has " + std::to_string(row_gain.size()) + " entries for " +
         std::to_string(bins) + " bins");
}

}  // namespace wl::sonar
