#pragma once
// Which sonar format a file holds, told from its content and size (docs/formats.md
// "Sonar files"), and a summary of its pings for `waterline-cli info` (docs/cli.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/sonar/aris.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar {

class OculusReader;

enum class SonarFileKind { None, Oculus, ArisFrame };

// Oculus: a whole 16-byte message header with the "SO" id at byte 0. ARIS frame: no
// header of a format Waterline knows (Oculus, PGM, PCD, PLY) and a size that is the
// samples of one frame of some ping mode. None otherwise. InputError if unreadable.
SonarFileKind detectSonarFile(const std::filesystem::path& file);
SonarFileKind detectSonarFile(const MappedFile& bytes);

// The bearing table at a glance. Uniform: every step within 0.01 degree (one unit of
// the Oculus table) of the mean step.
struct BearingSpan {
  double min_deg = 0, max_deg = 0;
  bool uniform = true;
  double max_step_deviation_deg = 0;  // largest |step - mean step|
};
BearingSpan bearingSpan(const Ping& p);
inline constexpr double kUniformBearingToleranceDeg = 0.01;

struct SonarFileSummary {
  std::string format;  // the pings' `source`
  std::size_t pings = 0;
  int beams = 0, bins = 0, bit_depth = 8;  // of the first ping
  BearingSpan bearings;
  double range_start_m = 0, range_resolution_m = 0, range_max_m = 0;
  double sound_speed_mps = 0, beam_width_deg = 0;
  bool gain_sent = false;        // any ping
  bool geometry_varies = false;  // a later ping differs in beams, bins or ranges
  std::vector<std::uint64_t> ping_ids;
  double duration_s = 0;  // last ping's t - first ping's t (0 when the pings carry no time)
  // Oculus only
  int oculus_version = 0;
  double frequency_hz = 0;
  std::size_t skipped_messages = 0;
  // ARIS only
  std::optional<ArisLayout> aris;
};

// Reads every ping of an Oculus capture (InputError as readOculusFile).
SonarFileSummary summarizeOculusFile(const std::filesystem::path& file);
SonarFileSummary summarizeOculus(OculusReader& reader);  // the pings the reader has left
// Reads one header-less ARIS frame (InputError as readArisFrame).
SonarFileSummary summarizeArisFrame(const std::filesystem::path& file,
                                    const ArisFrameOptions& opt = {});

}  // namespace wl::sonar
