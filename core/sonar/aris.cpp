#include "core/sonar/aris.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"

namespace wl::sonar {
namespace {

// Reorder(), common/code/Reordering of the ARIS Integration SDK: the sonar sends the
// pings of a frame one after another; within a ping, each sample time carries one byte
// for each of the 16 receiver channels; channel c of ping p is beam p + kChannelBeam[c]
// x pings per frame.
constexpr int kChannels = 16;
constexpr int kChannelBeam[kChannels] = {10, 2, 14, 6, 8, 0, 12, 4, 11, 3, 15, 7, 9, 1, 13, 5};

// Two readings whose roughness differ by less than this fraction are not told apart.
// On the SDK's fixtures the next reading is 4.6 % to 91 % rougher than the right one.
constexpr double kDistinctRoughness = 0.02;

struct Reading {
  int ping_mode = 0;
  ArisOrder order = ArisOrder::AsSent;
  std::vector<std::uint8_t> image;  // sample-major
  double roughness = 0;
};

std::string describe(const Reading& r) {
  char b[96];
  std::snprintf(b, sizeof b, "ping mode %d (%d beams), %s (roughness %.2f)", r.ping_mode,
                arisBeamCount(r.ping_mode), arisOrderName(r.order), r.roughness);
  return b;
}

void checkWindow(const ArisFrameOptions& o) {
  const ArisWindow& w = o.window;
  if (!(std::isfinite(w.start_m) && w.start_m >= 0))
    throw UsageError("ARIS window start must be a non-negative distance");
  if (!(std::isfinite(w.length_m) && w.length_m > 0))
    throw UsageError("ARIS window length must be positive");
  if (!(w.sound_speed_mps >= 1300 && w.sound_speed_mps <= 1700))
    throw UsageError("ARIS sound speed must be that of water (1300-1700 m/s)");
  if (!(std::isfinite(o.beam_width_deg) && o.beam_width_deg > 0 && o.beam_width_deg < 180))
    throw UsageError("ARIS beam width must be between 0 and 180 degrees");
}

// The ping modes to try: the given one (checked against the size) or all that fit.
std::vector<int> candidateModes(const std::filesystem::path& file, std::uint64_t size, int given) {
  if (given == 0) {
    std::vector<int> modes = arisPingModesForSize(size);
    if (modes.empty())
      throw InputError(file,
                       "size " + std::to_string(size) +
                           " bytes is not the samples of one ARIS frame (48, 64, 96 or 128 "
                           "beams x 200-4000 samples per beam)",
                       0);
    return modes;
  }
  const int beams = arisBeamCount(given);
  if (beams == 0)
    throw UsageError("ARIS ping mode " + std::to_string(given) + " is not 1, 3, 6 or 9");
  if (size % static_cast<std::uint64_t>(beams) != 0)
    throw InputError(file,
                     "size " + std::to_string(size) + " bytes is not a multiple of the " +
                         std::to_string(beams) + " beams of ping mode " + std::to_string(given) +
                         ": the last sample row is incomplete",
                     size - size % static_cast<std::uint64_t>(beams));
  const std::uint64_t samples = size / static_cast<std::uint64_t>(beams);
  if (samples < kArisMinSamples || samples > kArisMaxSamples)
    throw InputError(file,
                     std::to_string(samples) + " samples per beam for ping mode " +
                         std::to_string(given) + " is outside the ARIS range 200-4000",
                     0);
  return {given};
}

// Every reading of the bytes that the options allow, smoothest first.
std::vector<Reading> readings(std::span<const std::uint8_t> bytes, const std::vector<int>& modes,
                              const std::optional<ArisOrder>& order) {
  std::vector<Reading> out;
  for (int mode : modes) {
    const int beams = arisBeamCount(mode);
    const int samples = static_cast<int>(bytes.size() / static_cast<std::size_t>(beams));
    for (ArisOrder o : {ArisOrder::AsSent, ArisOrder::Reordered}) {
      if (order && *order != o) continue;
      Reading r;
      r.ping_mode = mode;
      r.order = o;
      r.image = o == ArisOrder::AsSent ? reorderArisFrame(mode, samples, bytes)
                                       : std::vector<std::uint8_t>(bytes.begin(), bytes.end());
      r.roughness = arisRoughness(r.image, beams);
      out.push_back(std::move(r));
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Reading& a, const Reading& b) { return a.roughness < b.roughness; });
  return out;
}

// The smoothest reading, unless another one that gives a different image is about as
// smooth (then the caller must say which).
const Reading& choose(const std::filesystem::path& file, const std::vector<Reading>& rs,
                      ArisLayout& layout) {
  const Reading& best = rs.front();
  for (std::size_t k = 1; k < rs.size(); ++k) {
    const Reading& other = rs[k];
    if (other.ping_mode == best.ping_mode && other.image == best.image) continue;
    layout.runner_up_roughness = other.roughness;
    if (other.roughness - best.roughness <= kDistinctRoughness * best.roughness) {
      const bool modes_differ = other.ping_mode != best.ping_mode;
      throw InputError(file,
                       "a header-less ARIS frame: its content cannot tell " + describe(best) +
                           " from " + describe(other) + "; give the " +
                           (modes_differ ? "ping mode" : "sample order"),
                       0);
    }
    break;
  }
  return best;
}

}  // namespace

const char* arisOrderName(ArisOrder o) { return o == ArisOrder::AsSent ? "as sent" : "reordered"; }

int arisBeamCount(int ping_mode) {
  return ping_mode == 1 ? 48 : ping_mode == 3 ? 96 : ping_mode == 6 ? 64 : ping_mode == 9 ? 128 : 0;
}

int arisPingsPerFrame(int ping_mode) { return arisBeamCount(ping_mode) / kChannels; }

std::vector<std::uint8_t> reorderArisFrame(int ping_mode, int samples_per_beam,
                                           std::span<const std::uint8_t> sent) {
  const int beams = arisBeamCount(ping_mode);
  if (beams == 0)
    throw UsageError("reorderArisFrame: ping mode " + std::to_string(ping_mode) +
                     " is not 1, 3, 6 or 9");
  if (samples_per_beam <= 0 ||
      sent.size() != static_cast<std::size_t>(beams) * static_cast<std::size_t>(samples_per_beam))
    throw UsageError("reorderArisFrame: " + std::to_string(sent.size()) + " bytes for " +
                     std::to_string(beams) + " beams x " + std::to_string(samples_per_beam) +
                     " samples");
  const int pings = beams / kChannels;
  std::vector<std::uint8_t> out(sent.size());
  std::size_t in = 0;
  for (int p = 0; p < pings; ++p) {
    for (int s = 0; s < samples_per_beam; ++s) {
      const std::size_t row = static_cast<std::size_t>(s) * static_cast<std::size_t>(beams);
      for (int c = 0; c < kChannels; ++c)
        out[row + static_cast<std::size_t>(p + kChannelBeam[c] * pings)] = sent[in++];
    }
  }
  return out;
}

ArisWindow arisWindowFromTiming(double sample_start_delay_us, double sample_period_us,
                                int samples_per_beam, double sound_speed_mps) {
  ArisWindow w;
  w.sound_speed_mps = sound_speed_mps;
  w.start_m = sample_start_delay_us * 1e-6 * sound_speed_mps / 2;
  w.length_m = sample_period_us * samples_per_beam * 1e-6 * sound_speed_mps / 2;
  return w;
}

std::vector<int> arisPingModesForSize(std::uint64_t bytes) {
  std::vector<int> modes;
  for (int mode : {1, 3, 6, 9}) {
    const std::uint64_t beams = static_cast<std::uint64_t>(arisBeamCount(mode));
    if (bytes % beams != 0) continue;
    const std::uint64_t samples = bytes / beams;
    if (samples >= kArisMinSamples && samples <= kArisMaxSamples) modes.push_back(mode);
  }
  return modes;
}

double arisRoughness(std::span<const std::uint8_t> image, int beams) {
  const std::size_t nb = static_cast<std::size_t>(beams);
  if (nb < 2 || image.size() < 2 * nb) return 0;
  const std::size_t rows = image.size() / nb;
  double across = 0, along = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::uint8_t* row = image.data() + r * nb;
    for (std::size_t b = 0; b + 1 < nb; ++b) across += std::abs(row[b + 1] - row[b]);
    if (r + 1 < rows)
      for (std::size_t b = 0; b < nb; ++b) along += std::abs(row[b + nb] - row[b]);
  }
  return across / static_cast<double>(rows * (nb - 1)) +
         along / static_cast<double>((rows - 1) * nb);
}

ArisFrame readArisFrame(const std::filesystem::path& file, const ArisFrameOptions& opt) {
  checkWindow(opt);
  const MappedFile map(file);
  return readArisFrame(map, opt);
}

ArisFrame readArisFrame(const MappedFile& map, const ArisFrameOptions& opt) {
  checkWindow(opt);
  const std::filesystem::path& file = map.path();
  if (map.size() == 0) throw InputError(file, "empty file (an ARIS frame holds its samples)", 0);
  const std::vector<int> modes = candidateModes(file, map.size(), opt.ping_mode);
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(map.data()),
                                            map.size());
  const std::vector<Reading> rs = readings(bytes, modes, opt.order);
  ArisFrame f;
  const Reading& r = choose(file, rs, f.layout);
  const int beams = arisBeamCount(r.ping_mode);
  f.layout.ping_mode = r.ping_mode;
  f.layout.samples_per_beam = static_cast<int>(bytes.size() / static_cast<std::size_t>(beams));
  f.layout.order = r.order;
  f.layout.ping_mode_inferred = opt.ping_mode == 0;
  f.layout.order_inferred = !opt.order;
  f.layout.roughness = r.roughness;
  Ping& p = f.ping;
  p.t = opt.t;
  p.id = opt.frame_index;
  p.bins = f.layout.samples_per_beam;
  p.beams = beams;
  for (double deg : arisBeamAnglesDeg(r.ping_mode)) p.bearing_rad.push_back(deg * M_PI / 180);
  p.range_start_m = opt.window.start_m;
  p.bin_size_m = opt.window.length_m / p.bins;
  p.sound_speed_mps = opt.window.sound_speed_mps;
  p.beam_width_deg = opt.beam_width_deg;
  p.bit_depth = 8;
  p.intensity.assign(r.image.begin(), r.image.end());
  p.source = "ARIS frame";
  p.validate();
  return f;
}

}  // namespace wl::sonar
