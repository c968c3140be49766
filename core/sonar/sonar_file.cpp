#include "core/sonar/sonar_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/io/mapped_file.hpp"
#include "core/sonar/oculus.hpp"

namespace wl::sonar {
namespace {

bool startsWith(const MappedFile& m, const char* magic) {
  const std::size_t n = std::strlen(magic);
  return m.size() >= n && std::memcmp(m.data(), magic, n) == 0;
}

// The summary fields every format shares, from one ping.
void fromPing(const Ping& p, SonarFileSummary& s) {
  s.format = p.source;
  s.beams = p.beams;
  s.bins = p.bins;
  s.bit_depth = p.bit_depth;
  s.bearings = bearingSpan(p);
  s.range_start_m = p.range_start_m;
  s.range_resolution_m = p.bin_size_m;
  s.range_max_m = p.rangeMax();
  s.sound_speed_mps = p.sound_speed_mps;
  s.beam_width_deg = p.beam_width_deg;
}

bool sameGeometry(const Ping& a, const Ping& b) {
  return a.beams == b.beams && a.bins == b.bins && a.bearing_rad == b.bearing_rad &&
         a.range_start_m == b.range_start_m && a.bin_size_m == b.bin_size_m &&
         a.sound_speed_mps == b.sound_speed_mps;
}

}  // namespace

SonarFileKind detectSonarFile(const std::filesystem::path& file) {
  const MappedFile m(file);
  return detectSonarFile(m);
}

SonarFileKind detectSonarFile(const MappedFile& m) {
  if (looksLikeOculus(m.data(), m.size())) return SonarFileKind::Oculus;
  for (const char* magic : {"P5", "ply", "# .PCD", "VERSION", "FIELDS"})
    if (startsWith(m, magic)) return SonarFileKind::None;
  if (!arisPingModesForSize(m.size()).empty()) return SonarFileKind::ArisFrame;
  return SonarFileKind::None;
}

BearingSpan bearingSpan(const Ping& p) {
  BearingSpan s;
  const std::vector<double>& b = p.bearing_rad;
  if (b.empty()) return s;
  s.min_deg = b.front() * 180 / M_PI;
  s.max_deg = b.back() * 180 / M_PI;
  if (b.size() < 3) return s;
  const double mean = (s.max_deg - s.min_deg) / static_cast<double>(b.size() - 1);
  for (std::size_t i = 1; i < b.size(); ++i)
    s.max_step_deviation_deg =
        std::max(s.max_step_deviation_deg, std::abs((b[i] - b[i - 1]) * 180 / M_PI - mean));
  s.uniform = s.max_step_deviation_deg <= kUniformBearingToleranceDeg + 1e-9;
  return s;
}

SonarFileSummary summarizeOculusFile(const std::filesystem::path& file) {
  OculusReader reader(file);
  return summarizeOculus(reader);
}

SonarFileSummary summarizeOculus(OculusReader& reader) {
  SonarFileSummary s;
  OculusPing first, p;
  while (reader.next(p)) {
    if (s.pings == 0) {
      first = p;
      fromPing(p.ping, s);
      s.oculus_version = p.info.version;
      s.frequency_hz = p.info.frequency_hz;
    } else if (!sameGeometry(first.ping, p.ping)) {
      s.geometry_varies = true;
    }
    s.duration_s = p.ping.t - first.ping.t;
    s.gain_sent = s.gain_sent || p.info.gain_sent;
    s.ping_ids.push_back(p.ping.id);
    ++s.pings;
  }
  s.skipped_messages = reader.skipped();
  return s;
}

SonarFileSummary summarizeArisFrame(const std::filesystem::path& file,
                                    const ArisFrameOptions& opt) {
  SonarFileSummary s;
  const ArisFrame f = readArisFrame(file, opt);
  fromPing(f.ping, s);
  s.pings = 1;
  s.ping_ids.push_back(f.ping.id);
  s.aris = f.layout;
  return s;
}

}  // namespace wl::sonar
