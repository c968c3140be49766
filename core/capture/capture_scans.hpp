#pragma once
// A packet capture as a ScanSequence (docs/formats.md "Captures as scan sequences"):
// every complete frame is one scan, in the sensor frame, time-stamped with its first
// firing; partial frames (cut by the start or end of the capture, or by lost packets) are
// skipped and counted. Opening streams the capture once and keeps only an index (time,
// point count and resume point of each complete frame); load(i) resumes a reader at the
// frame's resume point and decodes that frame alone, so memory never grows with the
// capture and random access costs one frame's packets plus the reader's probe.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/capture/capture_reader.hpp"
#include "core/io/scan_sequence.hpp"

namespace wl::capture {

struct CaptureFrameEntry {
  std::uint64_t frame = 0;  // index among all the capture's frames, partial ones included
  double time_s = 0;        // capture clock of its first firing
  std::uint64_t first_packet = 0, resume_offset = 0, resume_packet = 0;
  std::uint64_t points = 0;
};

struct CaptureIndex {
  std::string sensor, model, how, calibration;
  std::vector<CaptureFrameEntry> frames;  // the complete frames, the scans
  std::uint64_t frames_read = 0;          // every frame decoded, partial ones included
  // Partial frames by where they are: before the first complete frame (the capture began
  // mid-revolution), after the last (it ended mid-revolution), between (packets lost).
  std::uint64_t skipped_first = 0, skipped_last = 0, skipped_between = 0;
  CaptureStats stats;
};

using CaptureProgress = std::function<void(std::uint64_t bytes_done, std::uint64_t bytes_total)>;

class CaptureScans : public ScanSource {
 public:
  // Reads the whole capture once (InputError as CaptureReader throws them, or when no
  // frame is complete).
  CaptureScans(const std::filesystem::path& file, const CaptureOptions& options,
               const CaptureProgress& progress = {});

  PointCloud load(std::size_t i, ReadStats& stats) const override;
  std::string fingerprint() const override;
  nlohmann::json report() const override;

  // Scan i's frame with every channel (per-point times, lasers, returns).
  LidarFrame frame(std::size_t i) const;
  const CaptureIndex& index() const { return index_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  CaptureOptions given_, resolved_;  // as the user gave them; as the full read decided
  CaptureIndex index_;
};

// The capture's scans as a sequence (TimeSource::Capture).
ScanSequence openCaptureSequence(const std::filesystem::path& file, const CaptureOptions& options,
                                 const CaptureProgress& progress = {});

// A regular file that holds a pcap / pcapng capture, or is named .pcap / .pcapng.
bool isCaptureInput(const std::filesystem::path& input);

// openCaptureSequence for a capture, ScanSequence::open for anything else.
ScanSequence openScanInput(const std::filesystem::path& input, const CaptureOptions& options,
                           const CaptureProgress& progress = {});

}  // namespace wl::capture
