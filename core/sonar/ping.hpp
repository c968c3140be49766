#pragma once
// One imaging-sonar ping in the sonar's own polar frame (docs/sonar.md "Ping model"):
// range bins x beams of intensity, each beam with its own bearing (bearing tables need
// not be uniform: the Oculus sends one per ping), the range of every bin as the sonar
// computed it from the sound speed it assumed, 8- or 16-bit samples and the per-row
// gain the sonar applied, if it said so.
#include <cstdint>
#include <string>
#include <vector>

namespace wl::sonar {

struct Ping {
  double t = 0;                          // seconds, on the mission's (or capture's) clock
  int bins = 0, beams = 0;               // rows, columns
  std::vector<double> bearing_rad;       // per beam: angle in the fan (phi of Eq. 2), ascending
  double range_start_m = 0;              // near edge of bin 0
  double bin_size_m = 0;                 // as computed by the sonar with sound_speed_mps
  double sound_speed_mps = 1500;         // the speed of sound the sonar assumed
  double beam_width_deg = 1;             // elevation aperture across the fan (theta of Eq. 2)
  int bit_depth = 8;                     // 8 or 16
  std::vector<std::uint16_t> intensity;  // row-major bins x beams, gain undone where sent
  std::vector<float> row_gain;           // per bin: the linear gain that was undone; empty: none
  std::string source;                    // "mission PGM", "Oculus SimplePingResult", "ARIS frame"
  std::uint64_t id = 0;                  // ping number as sent (Oculus pingId, ARIS frame index)

  std::size_t index(int bin, int beam) const {
    return static_cast<std::size_t>(bin) * static_cast<std::size_t>(beams) +
           static_cast<std::size_t>(beam);
  }
  std::uint16_t at(int bin, int beam) const { return intensity[index(bin, beam)]; }
  int maxValue() const { return bit_depth == 16 ? 65535 : 255; }
  // Range of the centre of bin r as the sonar measured it.
  double binRange(double r) const { return range_start_m + (r + 0.5) * bin_size_m; }
  // The same range for a true sound speed c (range scales with c / the assumed speed).
  double binRange(double r, double true_sound_speed_mps) const {
    return binRange(r) * (true_sound_speed_mps / sound_speed_mps);
  }
  double rangeMax() const { return range_start_m + bins * bin_size_m; }
  // Throws UsageError naming what is inconsistent (sizes, bearings, bin size, depth).
  void validate() const;
};

}  // namespace wl::sonar
