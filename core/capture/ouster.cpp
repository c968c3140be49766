#include "core/capture/ouster.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/capture/bytes.hpp"
#include "core/common/error.hpp"

namespace wl::capture {
namespace {

using nlohmann::json;

// A key at the top level (firmware 2.x metadata) or under one of the sections later
// SDKs nest it in; nullptr when absent.
const json* find(const json& j, const char* key) {
  if (j.contains(key)) return &j[key];
  for (const char* section : {"beam_intrinsics", "lidar_intrinsics", "lidar_data_format",
                              "data_format", "config_params", "sensor_info"})
    if (j.contains(section) && j[section].is_object() && j[section].contains(key))
      return &j[section][key];
  return nullptr;
}

const json& need(const json& j, const char* key, const std::filesystem::path& file) {
  const json* v = find(j, key);
  if (!v) throw InputError(file, std::string("Ouster metadata without \"") + key + "\"");
  return *v;
}

std::vector<double> numbers(const json& j, const char* key, std::size_t n,
                            const std::filesystem::path& file) {
  const json& v = need(j, key, file);
  if (!v.is_array() || v.size() != n)
    throw InputError(
        file, std::string("key \"") + key + "\": " + std::to_string(n) + " numbers expected");
  std::vector<double> out;
  for (const json& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw InputError(file, std::string("key \"") + key + "\": not a finite number");
    out.push_back(x.get<double>());
  }
  return out;
}

int positive(const json& j, const char* key, const std::filesystem::path& file) {
  const json& v = need(j, key, file);
  if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > 65535)
    throw InputError(file, std::string("key \"") + key + "\": a positive integer expected");
  return v.get<int>();
}

}  // namespace

OusterMetadata parseOusterMetadata(const std::string& text, const std::filesystem::path& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(name, std::string("not JSON: ") + e.what(), e.byte);
  }
  if (!j.is_object()) throw InputError(name, "Ouster metadata is not a JSON object");
  OusterMetadata m;
  m.source = name.string();
  if (const json* p = find(j, "prod_line"); p && p->is_string()) m.product = *p;
  if (const json* p = find(j, "prod_sn"); p && p->is_string()) m.serial = *p;
  if (const json* p = find(j, "initialization_id"); p && p->is_number_unsigned())
    m.initialization_id = *p;
  m.columns_per_frame = positive(j, "columns_per_frame", name);
  m.columns_per_packet = positive(j, "columns_per_packet", name);
  m.pixels_per_column = positive(j, "pixels_per_column", name);
  m.column_first = 0;
  m.column_last = m.columns_per_frame - 1;
  if (const json* w = find(j, "column_window"); w && w->is_array() && w->size() == 2 &&
                                                (*w)[0].is_number_integer() &&
                                                (*w)[1].is_number_integer()) {
    m.column_first = (*w)[0].get<int>();
    m.column_last = (*w)[1].get<int>();
    if (m.column_first < 0 || m.column_last >= m.columns_per_frame ||
        m.column_first > m.column_last)
      throw InputError(name, "key \"column_window\": outside 0 .. columns_per_frame - 1");
  }
  m.profile = "LEGACY";
  if (const json* p = find(j, "udp_profile_lidar"); p && p->is_string()) m.profile = *p;
  if (m.profile == "LEGACY")
    m.kind = OusterProfile::Legacy;
  else if (m.profile == "RNG15_RFL8_NIR8")
    m.kind = OusterProfile::Rng15Rfl8Nir8;
  else if (m.profile == "RNG19_RFL8_SIG16_NIR16")
    m.kind = OusterProfile::Rng19Rfl8Sig16Nir16;
  else
    throw InputError(name, "lidar profile \"" + m.profile +
                               "\" is not read (LEGACY, RNG15_RFL8_NIR8, RNG19_RFL8_SIG16_NIR16)");
  if (const json* p = find(j, "lidar_mode"); p && p->is_string()) {
    const std::string mode = *p;  // "1024x10": columns x rotation rate
    const std::size_t x = mode.find('x');
    if (x != std::string::npos) m.rotation_hz = std::atof(mode.c_str() + x + 1);
    if (!(m.rotation_hz > 0)) m.rotation_hz = 10;
  }
  const auto n = static_cast<std::size_t>(m.pixels_per_column);
  m.beam_altitude_deg = numbers(j, "beam_altitude_angles", n, name);
  m.beam_azimuth_deg = numbers(j, "beam_azimuth_angles", n, name);
  const json& bo = need(j, "lidar_origin_to_beam_origin_mm", name);
  if (!bo.is_number()) throw InputError(name, "key \"lidar_origin_to_beam_origin_mm\": a number");
  m.beam_origin_mm = bo.get<double>();
  const std::vector<double> t = numbers(j, "lidar_to_sensor_transform", 16, name);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.lidar_to_sensor(r, c) = t[static_cast<std::size_t>(r * 4 + c)];
  return m;
}

OusterMetadata readOusterMetadata(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open the Ouster metadata");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseOusterMetadata(ss.str(), file);
}

namespace {
std::size_t pixelBytes(OusterProfile p) { return p == OusterProfile::Rng15Rfl8Nir8 ? 4 : 12; }
std::size_t columnHeader(OusterProfile p) { return p == OusterProfile::Legacy ? 16 : 12; }
std::size_t columnFooter(OusterProfile p) { return p == OusterProfile::Legacy ? 4 : 0; }
std::size_t packetHeader(OusterProfile p) { return p == OusterProfile::Legacy ? 0 : 32; }
std::size_t packetFooter(OusterProfile p) { return p == OusterProfile::Legacy ? 0 : 32; }
std::size_t columnBytes(const OusterMetadata& m) {
  return columnHeader(m.kind) + pixelBytes(m.kind) * static_cast<std::size_t>(m.pixels_per_column) +
         columnFooter(m.kind);
}
}  // namespace

std::size_t ousterPacketBytes(const OusterMetadata& m) {
  return packetHeader(m.kind) + columnBytes(m) * static_cast<std::size_t>(m.columns_per_packet) +
         packetFooter(m.kind);
}

OusterDecoder::OusterDecoder(OusterMetadata metadata) : meta_(std::move(metadata)) {
  packet_bytes_ = ousterPacketBytes(meta_);
  const int w = meta_.columns_per_frame, h = meta_.pixels_per_column;
  direction_.resize(static_cast<std::size_t>(w * h));
  offset_.resize(direction_.size());
  const Eigen::Matrix3d rot = meta_.lidar_to_sensor.topLeftCorner<3, 3>();
  const Eigen::Vector3d trans_m = meta_.lidar_to_sensor.topRightCorner<3, 1>() * 1e-3;
  const double n_m = meta_.beam_origin_mm * 1e-3;
  // Ouster software user manual, "Lidar range data to XYZ": encoder angle
  // 2 pi (1 - m / W), beam azimuth subtracted, the beam origin n along the encoder ray:
  //   p = (r - n) [cos(enc + az) cos(alt), sin(enc + az) cos(alt), sin(alt)] + n [cos enc, sin enc,
  //   0]
  // so p = r d + o with d the unit direction and o = n ([cos enc, sin enc, 0] - d).
  // Sines and cosines once per beam and per column; cos(enc + az) and sin(enc + az) by
  // the sum formulas (the table has columns x beams entries: 131,072 for an OS-1-128).
  std::vector<double> cos_az(static_cast<std::size_t>(h)), sin_az(cos_az.size()),
      cos_alt(cos_az.size()), sin_alt(cos_az.size());
  for (std::size_t b = 0; b < cos_az.size(); ++b) {
    const double az = -meta_.beam_azimuth_deg[b] * M_PI / 180;
    const double alt = meta_.beam_altitude_deg[b] * M_PI / 180;
    cos_az[b] = std::cos(az);
    sin_az[b] = std::sin(az);
    cos_alt[b] = std::cos(alt);
    sin_alt[b] = std::sin(alt);
  }
  for (int c = 0; c < w; ++c) {
    const double enc = 2 * M_PI * (1.0 - static_cast<double>(c) / w);
    const double ce = std::cos(enc), se = std::sin(enc);
    for (int b = 0; b < h; ++b) {
      const auto bi = static_cast<std::size_t>(b);
      const double c_sum = ce * cos_az[bi] - se * sin_az[bi];
      const double s_sum = se * cos_az[bi] + ce * sin_az[bi];
      const Eigen::Vector3d d(c_sum * cos_alt[bi], s_sum * cos_alt[bi], sin_alt[bi]);
      const Eigen::Vector3d o = n_m * (Eigen::Vector3d(ce, se, 0) - d);
      const std::size_t k = static_cast<std::size_t>(c * h + b);
      direction_[k] = (rot * d).cast<float>();
      offset_[k] = (rot * o + trans_m).cast<float>();
    }
  }
}

void OusterDecoder::add(const char* payload, std::size_t size, std::uint64_t packet,
                        double capture_s, std::vector<LidarFrame>& done) {
  if (size != packet_bytes_) return;
  ++counts_.packets;
  const OusterProfile kind = meta_.kind;
  const std::size_t col_bytes = columnBytes(meta_);
  const int h = meta_.pixels_per_column, w = meta_.columns_per_frame;
  for (int k = 0; k < meta_.columns_per_packet; ++k) {
    const char* col = payload + packetHeader(kind) + static_cast<std::size_t>(k) * col_bytes;
    const std::uint64_t ts = le64(col);
    const int m = le16(col + 8);
    const int fid = kind == OusterProfile::Legacy ? le16(col + 10) : le16(payload + 2);
    const bool valid = kind == OusterProfile::Legacy
                           ? le32(col + columnHeader(kind) + pixelBytes(kind) * h) == 0xFFFFFFFFu
                           : (le16(col + 10) & 1) != 0;
    if (m >= w) {
      ++counts_.invalid_columns;
      continue;
    }
    if (!valid) {  // a column outside the window or not measured
      ++counts_.invalid_columns;
      continue;
    }
    if (open_ && fid != frame_id_) {
      const int ahead = (fid - frame_id_ + 65536) % 65536;
      if (ahead > 32768) {  // an older frame id: a late packet
        ++counts_.out_of_order;
        continue;
      }
      closeFrame(done);
    }
    if (open_ && m <= last_column_) {
      ++counts_.out_of_order;
      continue;
    }
    if (!have_time_) {
      have_time_ = true;
      anchor_s_ = capture_s;
      ts0_ns_ = ts;
    }
    // Seconds since the first column (small: per-point times keep their precision).
    const double t = static_cast<double>(static_cast<std::int64_t>(ts - ts0_ns_)) * 1e-9;
    if (!open_) {
      open_ = true;
      frame_id_ = fid;
      frame_.index = frames_;
      frame_.first_packet = packet;
      frame_.start_s = t;
      seen_.assign(static_cast<std::size_t>(w), 0);
    }
    if (frame_.last_packet != packet || frame_.data_packets == 0) {
      frame_.last_packet = packet;
      ++frame_.data_packets;
    }
    last_column_ = m;
    seen_[static_cast<std::size_t>(m)] = 1;
    frame_.end_s = t;
    const char* px = col + columnHeader(kind);
    for (int b = 0; b < h; ++b, px += pixelBytes(kind)) {
      ++counts_.measurements;
      ++frame_.measurements;
      double range_m = 0;
      float refl = 0;
      if (kind == OusterProfile::Rng15Rfl8Nir8) {
        range_m = (le16(px) & 0x7FFF) * 0.008;
        refl = static_cast<float>(u8(px + 2));
      } else if (kind == OusterProfile::Legacy) {
        range_m = (le32(px) & 0xFFFFF) * 0.001;
        refl = static_cast<float>(le16(px + 4));
      } else {
        range_m = (le32(px) & 0x7FFFF) * 0.001;
        refl = static_cast<float>(u8(px + 4));
      }
      if (range_m == 0) continue;
      const std::size_t i = static_cast<std::size_t>(m * h + b);
      frame_.points.push_back(static_cast<float>(range_m) * direction_[i] + offset_[i]);
      frame_.intensity.push_back(refl);
      frame_.time_s.push_back(static_cast<float>(t - frame_.start_s));
      frame_.laser.push_back(static_cast<std::uint16_t>(b));
      frame_.return_index.push_back(0);
      ++counts_.returns;
    }
  }
}

void OusterDecoder::closeFrame(std::vector<LidarFrame>& done) {
  if (!open_) return;
  std::size_t have = 0, want = 0, gaps = 0;
  int first = -1, last = -1;
  for (int c = meta_.column_first; c <= meta_.column_last; ++c) {
    ++want;
    const bool got = seen_[static_cast<std::size_t>(c)] != 0;
    have += got;
    if (got && first < 0) first = c;
    if (got) last = c;
  }
  for (int c = first; c >= 0 && c <= last; ++c) gaps += seen_[static_cast<std::size_t>(c)] == 0;
  frame_.complete = have == want;
  frame_.start_s += anchor_s_;  // to the capture clock
  frame_.end_s += anchor_s_;
  frame_.azimuth_covered_deg = 360.0 * static_cast<double>(have) / meta_.columns_per_frame;
  // Columns missing inside the frame are lost packets; those before the first or after
  // the last are where the capture started or stopped.
  counts_.dropped += gaps / static_cast<std::size_t>(meta_.columns_per_packet);
  const std::size_t n = frame_.size();
  done.push_back(std::move(frame_));
  frame_ = std::move(spare_);  // a frame the caller is done with: its memory, not a new one
  spare_ = LidarFrame{};
  frame_.clear();
  frame_.reserve(n);
  open_ = false;
  last_column_ = -1;
  ++frames_;
}

void OusterDecoder::finish(std::vector<LidarFrame>& done) { closeFrame(done); }

void OusterDecoder::recycle(LidarFrame&& used) {
  if (used.points.capacity() > spare_.points.capacity()) spare_ = std::move(used);
}

}  // namespace wl::capture
