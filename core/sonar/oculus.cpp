#include "core/sonar/oculus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"
#include "core/sonar/le_bytes.hpp"

namespace wl::sonar {
namespace {

// Byte offsets inside one message (from the start of its 16-byte header), read off the
// field order liboculus documents for OculusSimplePingResult (v1) and
// OculusSimplePingResult2 (v2), all fields packed and little-endian (docs/formats.md
// "Oculus captures" has the full table). The fire message's first fields are the same
// in both versions.
constexpr std::size_t kSrcDevice = 2, kMsgId = 6, kMsgVersion = 8, kPayloadSize = 10;
constexpr std::size_t kMasterMode = 16, kFlags = 20, kRange = 21, kGainPercent = 29;

struct Layout {
  int version;
  std::size_t fixed;  // bytes before the bearing table (sizeof the result struct)
  std::size_t ping_id, frequency, sound_speed_used, ping_start_time, data_size;
  std::size_t range_resolution, n_ranges, n_beams, image_offset, image_size;
};
// v1: fire message 53 bytes (header, 5 bytes, 4 doubles), then pingId, status,
// frequency, temperature, pressure, speedOfSoundUsed, uint32 pingStartTime, dataSize,
// rangeResolution, nRanges, nBeams, imageOffset, imageSize, messageSize: 122 bytes.
constexpr Layout kV1{1, 122, 53, 61, 85, 93, 97, 98, 106, 108, 110, 114};
// v2: fire message 89 bytes (adds extFlags and 8 reserved uint32), then pingId, status,
// frequency, temperature, pressure, heading, pitch, roll, speedOfSoundUsed, double
// pingStartTime, dataSize, rangeResolution, nRanges, nBeams, 4 spare uint32,
// imageOffset, imageSize, messageSize: 202 bytes.
constexpr Layout kV2{2, 202, 89, 97, 145, 153, 161, 162, 170, 172, 190, 194};

constexpr std::uint8_t kFlagRangeAsMetres = 0x01, kFlagSendGain = 0x04;
constexpr std::size_t kGainBytes = 4;  // float32 at the start of every image row
constexpr double kMaxRangeM = 1000;    // no Oculus model reaches this far
constexpr double kMinSoundSpeed = 1300, kMaxSoundSpeed = 1700;  // water, as Ping::validate

// One message being decoded: where it is, for the errors.
struct Message {
  const std::filesystem::path& file;
  const char* d;       // first byte of the header
  std::size_t len;     // header + payload
  std::uint64_t base;  // offset of the header in the file
  std::size_t index;   // message number in the file
  const Layout& L;

  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(file,
                     "Oculus message " + std::to_string(index) + " (SimplePingResult v" +
                         std::to_string(L.version) + "): " + what,
                     base + at, index);
  }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Image geometry of the message, checked against the message before any allocation.
struct Geometry {
  int bins = 0, beams = 0, bytes = 1;
  bool gain = false;
  std::size_t row_bytes = 0, image_offset = 0;
};

Geometry checkGeometry(const Message& m) {
  Geometry g;
  const std::uint8_t data_size = le::u8(m.d + m.L.data_size);
  if (data_size > 1)
    m.fail(m.L.data_size, "data size code " + std::to_string(data_size) +
                              (data_size <= 3 ? " (24- or 32-bit samples) is not supported"
                                              : " is not a known sample size") +
                              ": only 8-bit (0) and 16-bit (1)");
  g.bytes = data_size + 1;
  g.bins = le::u16(m.d + m.L.n_ranges);
  g.beams = le::u16(m.d + m.L.n_beams);
  if (g.bins == 0) m.fail(m.L.n_ranges, "nRanges is 0");
  if (g.beams == 0) m.fail(m.L.n_beams, "nBeams is 0");
  const std::size_t bearings_end = m.L.fixed + 2 * static_cast<std::size_t>(g.beams);
  if (bearings_end > m.len)
    m.fail(m.L.fixed, "bearing table of " + std::to_string(g.beams) +
                          " int16 runs past the end of the message (" + std::to_string(m.len) +
                          " bytes)");
  const std::uint64_t offset = le::u32(m.d + m.L.image_offset);
  const std::uint64_t size = le::u32(m.d + m.L.image_size);
  if (offset < bearings_end)
    m.fail(m.L.image_offset, "imageOffset " + std::to_string(offset) +
                                 " overlaps the header and bearing table (they end at " +
                                 std::to_string(bearings_end) + ")");
  if (offset + size > m.len)
    m.fail(m.L.image_offset, "image (imageOffset " + std::to_string(offset) + ", imageSize " +
                                 std::to_string(size) + ") runs past the end of the message (" +
                                 std::to_string(m.len) + " bytes)");
  g.gain = (le::u8(m.d + kFlags) & kFlagSendGain) != 0;
  g.row_bytes = static_cast<std::size_t>(g.beams) * g.bytes + (g.gain ? kGainBytes : 0);
  const std::uint64_t expected = static_cast<std::uint64_t>(g.bins) * g.row_bytes;
  if (size != expected)
    m.fail(m.L.image_size,
           "imageSize " + std::to_string(size) + " is not nRanges " + std::to_string(g.bins) +
               " x (nBeams " + std::to_string(g.beams) + " x " + std::to_string(g.bytes) +
               " bytes" + (g.gain ? " + 4 gain bytes" : "") + ") = " + std::to_string(expected));
  g.image_offset = static_cast<std::size_t>(offset);
  return g;
}

// Sound speed and range resolution, which the ping's ranges depend on.
void readRanges(const Message& m, const Geometry& g, Ping& p) {
  p.sound_speed_mps = le::f64(m.d + m.L.sound_speed_used);
  if (!(p.sound_speed_mps >= kMinSoundSpeed && p.sound_speed_mps <= kMaxSoundSpeed))
    m.fail(m.L.sound_speed_used, "speedOfSoundUsed " + num(p.sound_speed_mps) +
                                     " m/s is not that of water (1300-1700 m/s)");
  p.bin_size_m = le::f64(m.d + m.L.range_resolution);
  if (!(p.bin_size_m > 0 && p.bin_size_m * g.bins <= kMaxRangeM))
    m.fail(m.L.range_resolution, "rangeResolution " + num(p.bin_size_m) + " m for " +
                                     std::to_string(g.bins) +
                                     " ranges is not positive or reaches past 1000 m");
  p.range_start_m = 0;  // the message has no range offset: bin r is centred at (r + 0.5) res
}

// The int16 bearing table (0.01 degree) right after the fixed part.
void readBearings(const Message& m, const Geometry& g, Ping& p) {
  p.bearing_rad.resize(static_cast<std::size_t>(g.beams));
  int prev = 0;
  for (int b = 0; b < g.beams; ++b) {
    const std::size_t at = m.L.fixed + 2 * static_cast<std::size_t>(b);
    const int v = le::i16(m.d + at);
    if (v <= -18000 || v >= 18000)
      m.fail(at, "bearing " + std::to_string(b) + " is " + num(v / 100.0) + " degrees");
    if (b > 0 && v <= prev)
      m.fail(at, "bearing table is not ascending at beam " + std::to_string(b) + " (" +
                     num(v / 100.0) + " after " + num(prev / 100.0) + " degrees)");
    p.bearing_rad[static_cast<std::size_t>(b)] = v / 100.0 * M_PI / 180;
    prev = v;
  }
}

// The per-row gains (float32, first 4 bytes of each row), as the linear factor that each
// row's samples are divided by: sqrt(sent gain), relative to the ping's smallest.
std::vector<float> readRowGains(const Message& m, const Geometry& g) {
  std::vector<float> amp(static_cast<std::size_t>(g.bins));
  for (int r = 0; r < g.bins; ++r) {
    const std::size_t at = g.image_offset + static_cast<std::size_t>(r) * g.row_bytes;
    const float sent = le::f32(m.d + at);
    if (!(std::isfinite(sent) && sent > 0))
      m.fail(at, "gain of image row " + std::to_string(r) + " is " + num(sent) +
                     ", not a positive number");
    amp[static_cast<std::size_t>(r)] = std::sqrt(sent);
  }
  const float lowest = *std::min_element(amp.begin(), amp.end());
  for (float& a : amp) a /= lowest;
  return amp;
}

void readImage(const Message& m, const Geometry& g, Ping& p) {
  if (g.gain) p.row_gain = readRowGains(m, g);
  p.intensity.resize(static_cast<std::size_t>(g.bins) * static_cast<std::size_t>(g.beams));
  const int max_value = g.bytes == 2 ? 65535 : 255;
  for (int r = 0; r < g.bins; ++r) {
    const char* row = m.d + g.image_offset + static_cast<std::size_t>(r) * g.row_bytes +
                      (g.gain ? kGainBytes : 0);
    const double gain = g.gain ? p.row_gain[static_cast<std::size_t>(r)] : 1.0;
    for (int b = 0; b < g.beams; ++b) {
      const int raw = g.bytes == 2 ? le::u16(row + 2 * b) : le::u8(row + b);
      const int v = g.gain ? static_cast<int>(std::lround(raw / gain)) : raw;
      p.intensity[p.index(r, b)] = static_cast<std::uint16_t>(std::min(v, max_value));
    }
  }
}

OculusPing decodePing(const Message& m) {
  if (m.len < m.L.fixed)
    m.fail(kPayloadSize, "the message holds " + std::to_string(m.len) + " bytes, the v" +
                             std::to_string(m.L.version) + " result alone needs " +
                             std::to_string(m.L.fixed));
  const Geometry g = checkGeometry(m);
  OculusPing out;
  Ping& p = out.ping;
  p.bins = g.bins;
  p.beams = g.beams;
  p.bit_depth = 8 * g.bytes;
  readRanges(m, g, p);
  readBearings(m, g, p);
  readImage(m, g, p);
  OculusPingInfo& i = out.info;
  i.message = m.index;
  i.offset = m.base;
  i.version = m.L.version;
  i.src_device = le::u16(m.d + kSrcDevice);
  i.master_mode = le::u8(m.d + kMasterMode);
  i.flags = le::u8(m.d + kFlags);
  i.gain_sent = g.gain;
  i.range_setting = le::f64(m.d + kRange);
  i.gain_percent = le::f64(m.d + kGainPercent);
  i.frequency_hz = le::f64(m.d + m.L.frequency);
  i.ping_start_time =
      m.L.version == 2 ? le::f64(m.d + m.L.ping_start_time) : le::u32(m.d + m.L.ping_start_time);
  i.image_offset = static_cast<std::uint32_t>(g.image_offset);
  i.image_size = static_cast<std::uint32_t>(static_cast<std::size_t>(g.bins) * g.row_bytes);
  p.id = le::u32(m.d + m.L.ping_id);
  p.t = m.L.version == 2 && std::isfinite(i.ping_start_time) ? i.ping_start_time : 0;
  p.beam_width_deg = oculusBeamWidthDeg(i.frequency_hz);
  p.source = "Oculus SimplePingResult";
  p.validate();
  return out;
}

}  // namespace

OculusReader::OculusReader(const std::filesystem::path& file)
    : OculusReader(std::make_unique<MappedFile>(file)) {}

OculusReader::OculusReader(std::unique_ptr<MappedFile> bytes) : map_(std::move(bytes)) {
  if (map_->size() == 0)
    throw InputError(map_->path(), "empty file (an Oculus capture holds at least one message)", 0);
}
OculusReader::OculusReader(OculusReader&&) noexcept = default;
OculusReader& OculusReader::operator=(OculusReader&&) noexcept = default;
OculusReader::~OculusReader() = default;

const std::filesystem::path& OculusReader::path() const { return map_->path(); }

bool OculusReader::next(OculusPing& out) {
  const std::uint64_t size = map_->size();
  while (pos_ < size) {
    const char* d = map_->data() + pos_;
    const std::uint64_t at = pos_, rest = size - pos_;
    const std::size_t index = messages_;
    const auto fail = [&](std::uint64_t where, const std::string& what) {
      throw InputError(path(), "Oculus message " + std::to_string(index) + ": " + what, where,
                       index);
    };
    if (rest < kOculusHeaderBytes)
      fail(at, "truncated header: " + std::to_string(rest) + " of 16 bytes");
    if (le::u16(d) != kOculusMagic) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "%04X", le::u16(d));
      fail(at,
           std::string("wrong magic 0x") + hex + " (an Oculus message starts with 0x4F53, \"SO\")");
    }
    const std::uint64_t payload = le::u32(d + kPayloadSize);
    if (payload > rest - kOculusHeaderBytes)
      fail(at + kPayloadSize, "header claims a payload of " + std::to_string(payload) +
                                  " bytes but only " + std::to_string(rest - kOculusHeaderBytes) +
                                  " follow (truncated or corrupt)");
    pos_ += kOculusHeaderBytes + payload;
    ++messages_;
    if (le::u16(d + kMsgId) != kOculusSimplePingResult) {
      ++skipped_;
      continue;
    }
    const Layout& L = le::u16(d + kMsgVersion) == 2 ? kV2 : kV1;
    out = decodePing(
        Message{path(), d, static_cast<std::size_t>(kOculusHeaderBytes + payload), at, index, L});
    return true;
  }
  return false;
}

std::vector<OculusPing> readOculusFile(const std::filesystem::path& file, std::size_t* skipped) {
  OculusReader reader(file);
  std::vector<OculusPing> pings;
  OculusPing p;
  while (reader.next(p)) pings.push_back(std::move(p));
  if (skipped) *skipped = reader.skipped();
  return pings;
}

bool looksLikeOculus(const char* data, std::size_t size) {
  return size >= kOculusHeaderBytes && le::u16(data) == kOculusMagic;
}

double oculusBeamWidthDeg(double frequency_hz) {
  // liboculus Constants.h: Oculus_1200MHz / _2100MHz / _3000MHz ElevationBeamwidthDeg.
  if (frequency_hz > 1.65e6 && frequency_hz < 2.55e6) return 12;
  return 20;
}

}  // namespace wl::sonar
