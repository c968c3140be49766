#pragma once
// A time-ordered list of LiDAR scan files that streams from disk: open() lists files and
// timestamps only (it never reads point data); load(i) reads one file.
//
// Timestamps, first source that applies (docs/formats.md): the mission's file list;
// a side file `timestamps.txt` in the scan folder (one number per line, in file order);
// a number in each file name (the last run of digits, with an optional fraction, read
// as seconds, or nanoseconds / microseconds when it is that large); else index / 10 Hz.
//
// A sequence can also be backed by a ScanSource instead of one file per scan: the
// complete frames of a packet capture (core/capture/capture_scans.hpp), every file(i)
// then being the capture itself.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/io/mission.hpp"
#include "core/io/read_stats.hpp"

namespace wl {

// Scans that are not one file each. load() must be safe to call from several threads.
class ScanSource {
 public:
  virtual ~ScanSource() = default;
  virtual PointCloud load(std::size_t i, ReadStats& stats) const = 0;
  // What besides the file's size and time decides the scans (options, calibration
  // files): part of the pipeline's input fingerprint.
  virtual std::string fingerprint() const = 0;
  // What report.json says about how the scans were read (frames read and skipped).
  virtual nlohmann::json report() const = 0;
};

class ScanSequence {
 public:
  enum class TimeSource { Mission, SideFile, FileName, Rate, Capture };

  static ScanSequence open(const std::filesystem::path& mission_dir_or_scan_folder);
  // `times_s.size()` scans of `file` loaded by `source`.
  static ScanSequence fromSource(const std::filesystem::path& file, std::vector<double> times_s,
                                 std::string sensor, TimeSource time_source,
                                 std::shared_ptr<const ScanSource> source);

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
  const ScanSource* source() const { return source_.get(); }  // null: one file per scan

 private:
  std::filesystem::path root_;
  std::vector<std::filesystem::path> files_;
  std::vector<double> times_s_;
  std::string sensor_;
  std::optional<Mission> mission_;
  TimeSource time_source_ = TimeSource::Rate;
  std::shared_ptr<const ScanSource> source_;
};

}  // namespace wl
