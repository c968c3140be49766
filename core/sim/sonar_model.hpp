#pragma once
// BlueView MB2250-45-like multibeam sonar (seed paper Secs. 3 and 4.3): 256 beams over
// a 45 degree fan, 1 degree beam width across the fan, returns from 0.5 to 10 m. Each
// ping is a polar 8-bit image (range bins x beams; docs/formats.md): a range- and
// beam-dependent noise floor (near-field ring-down, gain rising with range, noisier
// fan edges) with Rayleigh speckle, plus the echoes of the sea bed and the submerged
// structure, as hard to read as real pings (docs/sim.md "Sonar"): several rays per
// beam across its width, incidence-weighted and speckled, each echo lasting the pulse
// length behind its leading edge, smeared across neighbouring beams by the beam
// pattern's side lobes, a ghost of the structure by the water surface's multipath,
// shadows behind near objects (first hit only), and a gain error along range.
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/sim/ray_caster.hpp"

namespace wl::sim {

struct SonarModel {
  std::string model = "BlueView MB2250-45";
  int beams = 256;
  double fan_deg = 45, beam_width_deg = 1;
  double range_min_m = 0.5, range_max_m = 10;
  int range_bins = 380;  // 2.5 cm bins
  double rate_hz = 15;
  int rays_across = 5;            // rays per beam across its 1 degree width
  int rays_along = 2;             // rays per beam along the fan
  double sound_speed_mps = 1500;  // the speed the sonar assumes (and the simulated water's)
  // Echo realism (docs/sim.md "Sonar"); each effect off at its neutral value.
  double pulse_length_m = 0.08;       // an echo lasts c*tau/2 behind its leading edge
  double sidelobe_db = -15;           // beam pattern power at the adjacent beam
  int sidelobe_beams = 24;            // side lobes reach this many beams (power ~ 1/k)
  double surface_reflection = 0.3;    // power kept by a water-surface bounce (0: no ghost)
  double gain_error_db_per_m = -1.2;  // echo gain error along range, 0 dB at 5 m
  double beamAngleDeg(int b) const { return -fan_deg / 2 + (b + 0.5) * fan_deg / beams; }
  double binRange(int r) const {
    return range_min_m + (r + 0.5) * (range_max_m - range_min_m) / range_bins;
  }
  // Rayleigh scale (= the most frequent value) of the noise floor at (range, beam).
  double noiseScale(double range_m, int beam) const;
};

struct SonarTargets {
  const RayCaster* structure = nullptr;  // structure frame
  const RayCaster* seabed = nullptr;     // world frame
  Pose T_structure_sonar = Pose::Identity();
  Pose T_world_sonar = Pose::Identity();
  double water_level_m = 0;  // world z of the surface
};

struct SonarPingStats {
  std::size_t rays = 0, structure_hits = 0, seabed_hits = 0, ghost_hits = 0;
};

// Per beam, the range of the leading edge (nearest ray) of the direct echo of the
// structure and of the sea bed; NaN where the beam sees none. Ghosts are not echoes.
struct SonarBeamTruth {
  std::vector<float> structure_m, seabed_m;
};

// ping_index keys the speckle; the background ping is the noise alone (nothing in
// range), with its own key. structure_hits (optional): the exact point (structure
// frame) of every ray whose echo in the ping comes from the structure (nearer than the
// sea bed, within range), in ray order.
SonarPing simulateSonarPing(const SonarModel& m, const SonarTargets& targets, std::uint64_t seed,
                            std::uint64_t ping_index, SonarPingStats* stats = nullptr,
                            std::vector<Eigen::Vector3f>* structure_hits = nullptr,
                            SonarBeamTruth* beam_truth = nullptr);
SonarPing sonarBackground(const SonarModel& m, std::uint64_t seed);

}  // namespace wl::sim
