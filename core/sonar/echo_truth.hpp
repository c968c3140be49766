#pragma once
// Per-ping ground truth of a simulated mission's sonar (docs/formats.md "Sonar echo
// truth", truth/sonar_echoes.bin): for every ping and beam, the range of the first echo
// of the structure and of the sea bed (the leading edge: the nearest of the beam's rays),
// NaN where the beam sees none. The detection harness scores detectors against it.
#include <filesystem>
#include <vector>

namespace wl::sonar {

struct EchoTruth {
  int pings = 0, beams = 0;
  std::vector<float> structure_m;  // pings x beams, row-major; NaN: no structure echo
  std::vector<float> seabed_m;     // pings x beams; NaN: no sea-bed echo
  float structure(int ping, int beam) const {
    return structure_m[static_cast<std::size_t>(ping) * beams + beam];
  }
  float seabed(int ping, int beam) const {
    return seabed_m[static_cast<std::size_t>(ping) * beams + beam];
  }
};

// Binary: the line "WLECHO 1 <pings> <beams>\n", then structure_m and seabed_m as
// little-endian float32. Writing is atomic; reading throws InputError naming the file.
void writeEchoTruth(const std::filesystem::path& file, const EchoTruth& t);
EchoTruth readEchoTruth(const std::filesystem::path& file);

}  // namespace wl::sonar
