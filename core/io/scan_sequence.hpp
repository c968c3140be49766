#pragma once
// A time-ordered list of LiDAR scan files that streams from disk: open() lists files and
// timestamps only (it never reads point data); load(i) reads one file.
//
// Timestamps, first source that applies (docs/formats.md): the mission's file list;
// a side file `timestamps.txt` in the scan folder (one number per line, in file order);
// a number in each file name (the last run of digits, with an optional fraction, read
// as seconds, or nanoseconds / microseconds when it is that large); else index / 10 Hz.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/io/mission.hpp"
#include "core/io/read_stats.hpp"

namespace wl {

class ScanSequence {
 public:
  enum class TimeSource { Mission, SideFile, FileName, Rate };

  static ScanSequence open(const std::filesystem::path& mission_dir_or_scan_folder);

  std::size_t size() const { return files_.size(); }
  bool empty() const { return files_.empty(); }
  double timestamp(std::size_t i) const;
  const std::filesystem::path& file(std::size_t i) const;  // absolute
  PointCloud load(std::size_t i) const;                    // reads that one file (timestamp_s set)
  PointCloud load(std::size_t i, ReadStats& stats) const;
  const std::string& sensor() const { return sensor_; }
  const std::optional<Mission>& mission() const { return mission_; }
  TimeSource timeSource() const { return time_source_; }
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
  std::vector<std::filesystem::path> files_;
  std::vector<double> times_s_;
  std::string sensor_;
  std::optional<Mission> mission_;
  TimeSource time_source_ = TimeSource::Rate;
};

}  // namespace wl
