#include "core/capture/velodyne.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

#include "core/capture/bytes.hpp"
#include "core/common/error.hpp"

namespace wl::capture {
namespace {

constexpr std::uint16_t kUpperBlock = 0xEEFF, kLowerBlock = 0xDDFF;
constexpr int kBlockBytes = 100, kChannels = 32;
constexpr std::int64_t kHourUs = 3600000000LL;
// Firing sequence timing, microseconds (user manuals).
constexpr double kHdl32FiringUs = 46.08, kHdl32LaserUs = 1.152;
constexpr double kVlp16SequenceUs = 55.296, kVlp16LaserUs = 2.304;
// HDL-64E S2: about 20,833 firings of all 64 lasers a second (1.33 million points);
// the manual gives no per-laser offsets, so a column's lasers share its time.
constexpr double kHdl64FiringUs = 48.0;

constexpr double kDegToRad = M_PI / 180.0;
constexpr std::uint64_t kMaxFramePackets = 20000;

}  // namespace

const char* returnModeName(ReturnMode m) {
  switch (m) {
    case ReturnMode::Strongest:
      return "strongest";
    case ReturnMode::Last:
      return "last";
    case ReturnMode::Dual:
      return "dual";
  }
  return "?";
}

double velodynePacketPeriodUs(VelodyneModel m, ReturnMode r) {
  const double dual = r == ReturnMode::Dual ? 0.5 : 1.0;
  switch (m) {
    case VelodyneModel::Hdl32:
      return 12 * kHdl32FiringUs * dual;
    case VelodyneModel::Vlp16:
      return 12 * 2 * kVlp16SequenceUs * dual;
    case VelodyneModel::Hdl64:
      return 6 * kHdl64FiringUs;  // the S2 has no dual mode
    case VelodyneModel::Unknown:
      break;
  }
  return 0;
}

double velodyneFiringOffsetUs(VelodyneModel m, ReturnMode r, int block, int channel) {
  const int column = r == ReturnMode::Dual && m != VelodyneModel::Hdl64 ? block / 2 : block;
  switch (m) {
    case VelodyneModel::Hdl32:
      return column * kHdl32FiringUs + channel * kHdl32LaserUs;
    case VelodyneModel::Vlp16:
      return column * 2 * kVlp16SequenceUs + (channel / 16) * kVlp16SequenceUs +
             (channel % 16) * kVlp16LaserUs;
    case VelodyneModel::Hdl64:
      return (block / 2) * kHdl64FiringUs;
    case VelodyneModel::Unknown:
      break;
  }
  return 0;
}

bool parseVelodynePosition(const char* payload, std::size_t size, PositionRecord& out) {
  if (size != kVelodynePositionBytes) return false;
  out.sentence.clear();
  out.valid_fix = false;
  // The NMEA sentence sits at byte 206 (HDL-32E, VLP-16 manuals); the bytes before it
  // hold gyroscope and temperature readings, where a '$' may appear, so the sentence is
  // found by its "$G" talker prefix (GP, GN) from byte 198 on.
  const std::string_view body(payload + 198, size - 198);
  const std::size_t at = body.find("$G");
  if (at == std::string_view::npos) return true;
  const char* begin = payload + 198 + at;
  const char* end = begin;
  while (end < payload + size && *end != '\0' && *end != '\r' && *end != '\n') ++end;
  out.sentence.assign(begin, end);
  // $GPRMC,hhmmss,A|V,...: the status is the third field.
  const std::size_t c1 = out.sentence.find(','), c2 = out.sentence.find(',', c1 + 1);
  out.valid_fix = c1 != std::string::npos && c2 != std::string::npos &&
                  c2 + 1 < out.sentence.size() && out.sentence[c2 + 1] == 'A';
  return true;
}

VelodyneDecoder::VelodyneDecoder(VelodyneCalibration calibration, ReturnMode returns)
    : cal_(std::move(calibration)), model_(cal_.model), returns_(returns) {
  if (model_ == VelodyneModel::Unknown || velodyneLasers(model_) == 0)
    throw UsageError("VelodyneDecoder: the sensor model is unknown");
  if (static_cast<int>(cal_.lasers.size()) != velodyneLasers(model_))
    throw UsageError("VelodyneDecoder: the calibration has " + std::to_string(cal_.lasers.size()) +
                     " lasers, the " + velodyneModelName(model_) + " " +
                     std::to_string(velodyneLasers(model_)));
  for (int kind = 0; kind < 2; ++kind) {
    Channels& c = channels_[kind];
    for (int j = 0; j < kChannels; ++j) {
      const int laser = model_ == VelodyneModel::Vlp16   ? j % 16
                        : model_ == VelodyneModel::Hdl64 ? 32 * kind + j
                                                         : j;
      const LaserCorrection& l = cal_.lasers[static_cast<std::size_t>(laser)];
      const double cv = std::cos(l.vert_deg * kDegToRad), sv = std::sin(l.vert_deg * kDegToRad);
      c.laser[j] = static_cast<std::uint16_t>(laser);
      c.enabled[j] = l.enabled;
      c.dist[j] = static_cast<float>(l.dist_m);
      c.cos_vert[j] = static_cast<float>(cv);
      c.sin_vert[j] = static_cast<float>(sv);
      c.cos_rot[j] = static_cast<float>(std::cos(l.rot_deg * kDegToRad));
      c.sin_rot[j] = static_cast<float>(std::sin(l.rot_deg * kDegToRad));
      c.vert_sin[j] = static_cast<float>(l.vert_offset_m * sv);
      c.vert_cos[j] = static_cast<float>(l.vert_offset_m * cv);
      c.horiz[j] = static_cast<float>(l.horiz_offset_m);
      // The two-point correction as slope and base: (dist - dist_x) (|x| - 2.4) / (25.04
      // - 2.4) + dist_x - dist, the same for y from 1.93 m (HDL-64E S2 manual).
      const double kx = l.two_point ? (l.dist_m - l.dist_x_m) / (25.04 - 2.4) : 0;
      const double ky = l.two_point ? (l.dist_m - l.dist_y_m) / (25.04 - 1.93) : 0;
      c.slope_x[j] = static_cast<float>(kx);
      c.base_x[j] = static_cast<float>(l.two_point ? l.dist_x_m - l.dist_m - 2.4 * kx : 0);
      c.slope_y[j] = static_cast<float>(ky);
      c.base_y[j] = static_cast<float>(l.two_point ? l.dist_y_m - l.dist_m - 1.93 * ky : 0);
      // HDL-64E S2 manual, intensity compensation: 256 (1 - focal distance / 13100)^2.
      const double f = 1.0 - l.focal_distance_cm / 13100.0;
      c.focal_offset[j] = static_cast<float>(256.0 * f * f);
      c.focal_slope[j] = static_cast<float>(l.focal_slope);
      c.min_i[j] = static_cast<float>(l.min_intensity);
      c.max_i[j] = static_cast<float>(l.max_intensity);
    }
  }
  // The firing sequence of a packet, once: each measurement's time after the packet's
  // time stamp and its share of the way to the next firing's azimuth.
  const double column_us = model_ == VelodyneModel::Vlp16 ? 2 * kVlp16SequenceUs : kHdl32FiringUs;
  for (int b = 0; b < kVelodyneBlocks; ++b)
    for (int j = 0; j < kChannels; ++j) {
      const double offset_us = velodyneFiringOffsetUs(model_, returns_, b, j);
      const int col = returns_ == ReturnMode::Dual ? b / 2 : b;
      const double within_us = offset_us - col * column_us;  // since the column's azimuth
      firing_.push_back(
          {static_cast<float>(offset_us * 1e-6),
           model_ == VelodyneModel::Hdl64 ? 0.0f : static_cast<float>(within_us / column_us)});
    }
  cos_az_.resize(36000);
  sin_az_.resize(36000);
  for (int a = 0; a < 36000; ++a) {
    cos_az_[a] = static_cast<float>(std::cos(a * 0.01 * kDegToRad));
    sin_az_[a] = static_cast<float>(std::sin(a * 0.01 * kDegToRad));
  }
}

void VelodyneDecoder::add(const char* payload, std::uint64_t packet, double capture_s,
                          std::vector<LidarFrame>& done) {
  const std::int64_t device_us = le32(payload + 1200);
  const double period_us = velodynePacketPeriodUs(model_, returns_);
  if (!have_time_) {
    have_time_ = true;
    anchor_s_ = capture_s;
    device_us0_ = last_device_us_ = device_us;
  } else {
    std::int64_t d = device_us - last_device_us_;
    if (d < -kHourUs / 2) {  // past the top of the hour
      ++hours_;
      d += kHourUs;
    } else if (d < 0) {
      ++counts_.out_of_order;
      if (counts_.dropped > 0) --counts_.dropped;  // the gap it left was counted as lost
      return;
    }
    if (d > 1.5 * period_us)
      counts_.dropped += static_cast<std::uint64_t>(std::llround(d / period_us)) - 1;
    last_device_us_ = device_us;
  }
  ++counts_.packets;
  // Seconds since the first packet: small, so per-point times keep sub-microsecond
  // precision (an absolute epoch in a double would not).
  const double packet_s = static_cast<double>(hours_ * kHourUs + device_us - device_us0_) * 1e-6;
  const int step = returns_ == ReturnMode::Dual && model_ != VelodyneModel::Hdl64 ? 2 : 1;
  int last_delta = 0;
  for (int b = 0; b < kVelodyneBlocks; ++b) {
    const char* block = payload + b * kBlockBytes;
    const std::uint16_t id = le16(block);
    int base = 0;
    if (id == kLowerBlock && model_ == VelodyneModel::Hdl64) {
      base = 32;
    } else if (id != kUpperBlock) {
      ++counts_.bad_blocks;
      continue;
    }
    // Azimuth advance to the next firing, for the VLP-16 / HDL-32E per-laser azimuths.
    int delta = last_delta;
    if (b + step < kVelodyneBlocks) {
      delta = (le16(payload + (b + step) * kBlockBytes + 2) - le16(block + 2) + 36000) % 36000;
      if (delta > 1000) delta = last_delta;  // a damaged or skipped block: keep the last step
    }
    last_delta = delta;
    column(block, b, base, delta, packet_s, packet, done);
  }
}

void VelodyneDecoder::column(const char* block, int b, int base, int delta, double packet_s,
                             std::uint64_t packet, std::vector<LidarFrame>& done) {
  const int azimuth = le16(block + 2);
  if (azimuth >= 36000) {
    ++counts_.bad_blocks;
    return;
  }
  if (last_azimuth_ >= 0 && azimuth < last_azimuth_) closeFrame(true, done);
  // A head that does not turn never wraps: its frame is cut, incomplete, so that memory
  // stays bounded (about 50 revolutions of an HDL-64E at 5 Hz, 7.7 million measurements).
  if (frame_open_ && frame_.data_packets >= kMaxFramePackets && frame_.last_packet != packet)
    closeFrame(false, done);
  if (!frame_open_) {
    frame_open_ = true;
    frame_.index = frames_;
    frame_.first_packet = packet;
    frame_.start_s = packet_s + velodyneFiringOffsetUs(model_, returns_, b, 0) * 1e-6;
  } else if (last_azimuth_ >= 0) {
    frame_.azimuth_covered_deg += ((azimuth - last_azimuth_ + 36000) % 36000) * 0.01;
  }
  if (frame_.last_packet != packet || frame_.data_packets == 0) {
    frame_.last_packet = packet;
    ++frame_.data_packets;
  }
  last_azimuth_ = azimuth;
  const bool interpolate = model_ != VelodyneModel::Hdl64;
  const std::uint8_t ret = returns_ == ReturnMode::Dual && interpolate ? b % 2 : 0;
  const char* prev_block = ret == 1 ? block - kBlockBytes : nullptr;
  const float lsb = static_cast<float>(cal_.dist_lsb_m);
  const float packet_in_frame_s = static_cast<float>(packet_s - frame_.start_s);
  const Firing* firing = &firing_[static_cast<std::size_t>(b * kChannels)];
  const Channels& C = channels_[base == 32 ? 1 : 0];
  counts_.measurements += kChannels;
  frame_.measurements += kChannels;
  // The block's bytes and azimuths first (table look-ups), then the arithmetic over all
  // 32 channels without a branch, then the returns into the frame.
  float raw[kChannels], ca[kChannels], sa[kChannels], inten[kChannels];
  for (int j = 0; j < kChannels; ++j) {
    const char* m = block + 4 + j * 3;
    raw[j] = le16(m);
    inten[j] = static_cast<std::uint8_t>(m[2]);
    const int az =
        interpolate ? (azimuth + static_cast<int>(delta * firing[j].azimuth_share + 0.5f)) % 36000
                    : azimuth;
    ca[j] = cos_az_[static_cast<std::size_t>(az)];
    sa[j] = sin_az_[static_cast<std::size_t>(az)];
  }
  float px[kChannels], py[kChannels], pz[kChannels], pi[kChannels];
  for (int j = 0; j < kChannels; ++j) {
    // Angle of the laser: azimuth minus the rotational correction, by the difference formula.
    const float cos_a = ca[j] * C.cos_rot[j] + sa[j] * C.sin_rot[j];
    const float sin_a = sa[j] * C.cos_rot[j] - ca[j] * C.sin_rot[j];
    const float d = raw[j] * lsb + C.dist[j];
    // HDL-64E S2 manual / db.xml: the range is corrected along x and y separately
    // (two-point correction, linear between 2.4 / 1.93 m and 25.04 m; slope and base 0
    // without it), then the laser's origin offsets are added.
    const float xy0 = d * C.cos_vert[j] - C.vert_sin[j];
    const float xx = std::abs(xy0 * sin_a - C.horiz[j] * cos_a);
    const float yy = std::abs(xy0 * cos_a + C.horiz[j] * sin_a);
    const float dx = d + xx * C.slope_x[j] + C.base_x[j];
    const float dy = d + yy * C.slope_y[j] + C.base_y[j];
    const float xy_x = dx * C.cos_vert[j] - C.vert_sin[j];
    const float xy_y = dy * C.cos_vert[j] - C.vert_sin[j];
    // Velodyne's frame: y along azimuth 0, x to the right; ours: x forward, y left.
    const float vx = xy_x * sin_a - C.horiz[j] * cos_a;
    px[j] = xy_y * cos_a + C.horiz[j] * sin_a;
    py[j] = -vx;
    pz[j] = dy * C.sin_vert[j] + C.vert_cos[j];
    const float r = 1.0f - raw[j] * (1.0f / 65535.0f);
    const float focal = std::min(
        std::max(inten[j] + C.focal_slope[j] * std::abs(C.focal_offset[j] - 256.0f * r * r),
                 C.min_i[j]),
        C.max_i[j]);
    pi[j] = C.focal_slope[j] != 0 ? focal : inten[j];
  }
  // The returns, compacted, then appended to the frame's channels in one step each.
  Eigen::Vector3f kept_p[kChannels];
  float kept_i[kChannels], kept_t[kChannels];
  std::uint16_t kept_l[kChannels];
  std::size_t n = 0;
  for (int j = 0; j < kChannels; ++j) {
    if (raw[j] == 0 || !C.enabled[j]) continue;  // no return, or a disabled laser
    // A dual-return block repeats the first return when there was only one: keep one.
    if (prev_block && le16(prev_block + 4 + j * 3) == static_cast<std::uint16_t>(raw[j])) continue;
    kept_p[n] = Eigen::Vector3f(px[j], py[j], pz[j]);
    kept_i[n] = pi[j];
    kept_t[n] = packet_in_frame_s + firing[j].offset_s;
    kept_l[n] = C.laser[j];
    ++n;
  }
  frame_.points.insert(frame_.points.end(), kept_p, kept_p + n);
  frame_.intensity.insert(frame_.intensity.end(), kept_i, kept_i + n);
  frame_.time_s.insert(frame_.time_s.end(), kept_t, kept_t + n);
  frame_.laser.insert(frame_.laser.end(), kept_l, kept_l + n);
  frame_.return_index.insert(frame_.return_index.end(), n, ret);
  counts_.returns += n;
  frame_.end_s = packet_s + firing[kChannels - 1].offset_s;
}

void VelodyneDecoder::closeFrame(bool at_wrap, std::vector<LidarFrame>& done) {
  if (!frame_open_) {
    began_at_wrap_ = at_wrap;
    return;
  }
  frame_.complete = began_at_wrap_ && at_wrap;
  if (frame_.end_s < frame_.start_s) frame_.end_s = frame_.start_s;
  frame_.start_s += anchor_s_;  // from the time since the first packet to the capture clock
  frame_.end_s += anchor_s_;
  const std::size_t n = frame_.size();
  done.push_back(std::move(frame_));
  frame_ = std::move(spare_);  // a frame the caller is done with: its memory, not a new one
  spare_ = LidarFrame{};
  frame_.clear();
  frame_.reserve(n + n / 8);
  frame_open_ = false;
  ++frames_;
  began_at_wrap_ = at_wrap;
}

void VelodyneDecoder::finish(std::vector<LidarFrame>& done) { closeFrame(false, done); }

void VelodyneDecoder::recycle(LidarFrame&& used) {
  if (used.points.capacity() > spare_.points.capacity()) spare_ = std::move(used);
}

}  // namespace wl::capture
