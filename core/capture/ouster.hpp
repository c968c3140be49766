#pragma once
// Ouster OS-series lidar packets to time-stamped frames (docs/formats.md "Ouster
// packets"), with the sensor metadata JSON the sensor reports and the SDK saves beside
// a capture (flat keys as firmware 2.x writes them, or the nested beam_intrinsics /
// lidar_intrinsics / lidar_data_format / config_params of later SDKs). Profiles: LEGACY
// (12 bytes a pixel, 20-bit range in mm, per-column status word after the pixels),
// RNG15_RFL8_NIR8 ("low bandwidth": a 32-byte packet header, 12-byte column headers,
// 4 bytes a pixel with a 15-bit range in units of 8 mm, a 32-byte footer) and
// RNG19_RFL8_SIG16_NIR16 (12 bytes a pixel, 19-bit range in mm). Frames are cut where
// the frame id changes; a frame is complete when every column of the window arrived.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/capture/lidar_frame.hpp"

namespace wl::capture {

inline constexpr std::uint16_t kOusterLidarPort = 7502;
inline constexpr std::uint16_t kOusterImuPort = 7503;

enum class OusterProfile { Legacy, Rng15Rfl8Nir8, Rng19Rfl8Sig16Nir16 };

struct OusterMetadata {
  std::string source;   // the JSON's path
  std::string product;  // prod_line, e.g. "OS-1-128"
  std::string profile;  // as given in the JSON
  OusterProfile kind = OusterProfile::Legacy;
  int columns_per_frame = 0, columns_per_packet = 16, pixels_per_column = 0;
  int column_first = 0, column_last = 0;  // column_window
  double rotation_hz = 10;                // from lidar_mode "1024x10"
  std::vector<double> beam_altitude_deg, beam_azimuth_deg;
  double beam_origin_mm = 0;                                      // lidar_origin_to_beam_origin_mm
  Eigen::Matrix4d lidar_to_sensor = Eigen::Matrix4d::Identity();  // translation in mm
  std::uint64_t initialization_id = 0;
  std::string serial;
};

// InputError naming the file and the key when a required key is missing or wrong.
OusterMetadata readOusterMetadata(const std::filesystem::path& file);
OusterMetadata parseOusterMetadata(const std::string& json, const std::filesystem::path& name);
// The lidar packet size the metadata implies.
std::size_t ousterPacketBytes(const OusterMetadata& m);

struct OusterCounts {
  std::uint64_t packets = 0, out_of_order = 0, dropped = 0, invalid_columns = 0;
  std::uint64_t measurements = 0, returns = 0;
};

class OusterDecoder {
 public:
  explicit OusterDecoder(OusterMetadata metadata);
  bool accepts(std::size_t size) const { return size == packet_bytes_; }
  void add(const char* payload, std::size_t size, std::uint64_t packet, double capture_s,
           std::vector<LidarFrame>& done);
  void finish(std::vector<LidarFrame>& done);
  const OusterCounts& counts() const { return counts_; }
  const OusterMetadata& metadata() const { return meta_; }
  void recycle(LidarFrame&& used);  // its buffers hold the next frame

 private:
  void closeFrame(std::vector<LidarFrame>& done);

  OusterMetadata meta_;
  std::size_t packet_bytes_ = 0;
  std::vector<Eigen::Vector3f> direction_, offset_;  // per column x beam, metres (sensor frame)
  OusterCounts counts_;
  LidarFrame frame_, spare_;
  bool open_ = false;
  int frame_id_ = -1, last_column_ = -1;
  std::vector<std::uint8_t> seen_;  // columns of the open frame
  std::uint64_t frames_ = 0;
  bool have_time_ = false;
  double anchor_s_ = 0;
  std::uint64_t ts0_ns_ = 0;
};

}  // namespace wl::capture
