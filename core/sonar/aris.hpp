#pragma once
// Sound Metrics ARIS frames without their headers: the 8-bit samples of one frame,
// either in the order the sonar sends them or after the SDK's Reorder() (the order of
// .aris files), read into the ping model (docs/formats.md "ARIS frames", docs/sonar.md
// "Readers"). A header-less payload says nothing about its geometry: the ping mode
// (hence the beam count) and the order are taken from the caller or inferred from the
// size and the content, the range window from the caller.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "core/sonar/ping.hpp"

namespace wl {
class MappedFile;
}

namespace wl::sonar {

enum class ArisOrder { AsSent, Reordered };
const char* arisOrderName(ArisOrder o);  // "as sent", "reordered"

// Ping modes 1, 3, 6 and 9 (the SDK's PingModeToNumBeams / PingModeToPingsPerFrame);
// 0 for any other mode.
int arisBeamCount(int ping_mode);
int arisPingsPerFrame(int ping_mode);

// Beam centre angles (degrees, ascending; beam 0, the right-most, most negative) of the
// standard lens for the ping mode, from the ARIS File SDK's beam-width-metrics tables;
// empty for an unknown mode.
std::span<const double> arisBeamAnglesDeg(int ping_mode);

// The samples per beam an ARIS frame may have (the SDK's SampleCountRange).
inline constexpr int kArisMinSamples = 200, kArisMaxSamples = 4000;

// The SDK's Reorder(): `sent` holds, for every ping of the frame and every sample, the
// 16 channels of that ping; the result is sample-major (row = sample, column = beam,
// beam = ping + channel_map[channel] x pings per frame). UsageError when the mode is
// unknown or sent.size() is not beams x samples_per_beam.
std::vector<std::uint8_t> reorderArisFrame(int ping_mode, int samples_per_beam,
                                           std::span<const std::uint8_t> sent);

// The range window of the frame. The defaults are placeholders for payloads whose
// header is lost: the real window comes from the frame header (arisWindowFromTiming).
struct ArisWindow {
  double start_m = 1;
  double length_m = 10;
  double sound_speed_mps = 1500;
};
// The SDK's formulas (understanding-aris-data.md): start = SampleStartDelay c / 2,
// length = SamplePeriod SamplesPerBeam c / 2, times in microseconds.
ArisWindow arisWindowFromTiming(double sample_start_delay_us, double sample_period_us,
                                int samples_per_beam, double sound_speed_mps);

struct ArisFrameOptions {
  int ping_mode = 0;               // 0: from the size and the content
  std::optional<ArisOrder> order;  // unset: from the content
  ArisWindow window;
  double beam_width_deg = 14;  // elevation aperture; not in the SDK, see docs/formats.md
  double t = 0;
  std::uint64_t frame_index = 0;
};

// How the bytes were read, and how sure the content made the reader.
struct ArisLayout {
  int ping_mode = 0, samples_per_beam = 0;
  ArisOrder order = ArisOrder::AsSent;
  bool ping_mode_inferred = false, order_inferred = false;
  double roughness = 0;             // of the chosen reading (mean neighbour difference)
  double runner_up_roughness = -1;  // of the best different reading; < 0: there was none
};

struct ArisFrame {
  Ping ping;
  ArisLayout layout;
};

// Reads one header-less frame. InputError naming the file when no ping mode fits its
// size, when the given mode does not, or when the content cannot tell two readings
// apart (the message says which option decides).
ArisFrame readArisFrame(const std::filesystem::path& file, const ArisFrameOptions& opt = {});
ArisFrame readArisFrame(const MappedFile& bytes, const ArisFrameOptions& opt = {});

// The ping modes whose frames can be `bytes` long (beams x 200-4000 samples).
std::vector<int> arisPingModesForSize(std::uint64_t bytes);

// Mean absolute difference between neighbouring samples, across beams plus along
// range, of a sample-major image: small for a real sonar image, large for scrambled
// bytes. The reader's measure for choosing a reading.
double arisRoughness(std::span<const std::uint8_t> image, int beams);

}  // namespace wl::sonar
