#pragma once
// What a packet capture holds, read through once (waterline-cli info; docs/cli.md
// "info"): the sensor and how it was decided, packets by kind, frames complete and
// partial, points per frame, rotation and packet rates against the sensor's own,
// duration, lost and late packets, ranges, and the position (GPRMC) packets.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/capture/capture_reader.hpp"

namespace wl::capture {

struct CaptureSummary {
  std::string format;  // "pcap (little-endian, microsecond time stamps)", "pcapng ..."
  std::string sensor, how, calibration;
  std::string model, return_mode;  // "VLP-16", "strongest"
  int lasers = 0;
  CaptureStats stats;
  std::uint64_t frames = 0, complete_frames = 0, partial_frames = 0;
  // Over the complete frames (all frames when none is complete).
  std::uint64_t points_min = 0, points_max = 0;
  double points_median = 0, measurements_median = 0;
  double rotation_hz = 0;             // complete frames per second of their own span
  double duration_s = 0;              // first to last record
  double packet_rate_hz = 0;          // data packets per second measured
  double nominal_packet_rate_hz = 0;  // the sensor's own for its model and mode
  double range_min_m = 0, range_median_m = 0, range_max_m = 0;
  std::uint64_t position_fixes = 0;             // position packets with a valid GPRMC fix
  std::string first_position;                   // the first GPRMC sentence ("" none)
  std::vector<std::uint64_t> points_per_frame;  // every frame, in order
  std::vector<bool> frame_complete;
};

// `progress` (optional) is called with the bytes read so far and the file's size.
CaptureSummary summarizeCapture(
    const std::filesystem::path& file, const CaptureOptions& options,
    const std::function<void(std::uint64_t, std::uint64_t)>& progress = {});

}  // namespace wl::capture
