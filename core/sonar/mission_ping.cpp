#include "core/sonar/mission_ping.hpp"

#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace wl::sonar {

std::vector<double> uniformBearingsRad(int beams, double fan_deg) {
  std::vector<double> b(static_cast<std::size_t>(beams > 0 ? beams : 0));
  for (int i = 0; i < beams; ++i)
    b[static_cast<std::size_t>(i)] = (-fan_deg / 2 + (i + 0.5) * fan_deg / beams) * M_PI / 180;
  return b;
}

Ping missionPing(const SonarSpec& spec, const SonarPing& pgm, double t,
                 const std::filesystem::path& file) {
  // The dimensions sit in the PGM header, which starts at byte 0.
  if (pgm.beams != spec.beams)
    throw InputError(
        file,
        "sonar ping has " + std::to_string(pgm.beams) +
            " columns (beams) but mission.json says sonar.beams = " + std::to_string(spec.beams),
        0);
  if (spec.range_bins > 0 && pgm.bins != spec.range_bins)
    throw InputError(file,
                     "sonar ping has " + std::to_string(pgm.bins) +
                         " rows (range bins) but mission.json says sonar.range_bins = " +
                         std::to_string(spec.range_bins),
                     0);
  Ping p;
  p.t = t;
  p.bins = pgm.bins;
  p.beams = pgm.beams;
  p.bearing_rad = uniformBearingsRad(spec.beams, spec.fan_deg);
  p.range_start_m = spec.range_min_m;
  p.bin_size_m = (spec.range_max_m - spec.range_min_m) / pgm.bins;
  p.sound_speed_mps = spec.sound_speed_mps;  // mission.json, 1500 m/s when not given
  p.beam_width_deg = spec.beam_width_deg;
  p.bit_depth = 8;
  p.intensity.assign(pgm.intensity.begin(), pgm.intensity.end());
  p.source = "mission PGM";
  p.validate();
  return p;
}

Ping readMissionPing(const SonarSpec& spec, const std::filesystem::path& pgm_file, double t) {
  return missionPing(spec, readSonarPgm(pgm_file), t, pgm_file);
}

Ping readMissionPing(const Mission& m, std::size_t i) {
  if (!m.sonar) throw UsageError("readMissionPing: the mission has no sonar");
  if (i >= m.sonar->pings.size())
    throw UsageError("readMissionPing: ping " + std::to_string(i) + " of " +
                     std::to_string(m.sonar->pings.size()));
  const MissionPing& mp = m.sonar->pings[i];
  Ping p = readMissionPing(*m.sonar, m.root / mp.file, mp.t);
  p.id = i;
  return p;
}

Ping readMissionBackground(const Mission& m) {
  if (!m.sonar || m.sonar->background.empty())
    throw InputError(m.root / "mission.json", "key \"sonar.background\": the mission has none");
  return readMissionPing(*m.sonar, m.root / m.sonar->background, 0);
}

}  // namespace wl::sonar
