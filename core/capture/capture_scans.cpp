#include "core/capture/capture_scans.hpp"

#include <algorithm>
#include <cctype>

#include "core/capture/pcap.hpp"
#include "core/common/error.hpp"

namespace wl::capture {
namespace {

namespace fs = std::filesystem;

std::string fileStamp(const fs::path& f) {
  std::error_code ec;
  if (f.empty()) return "none";
  return fs::absolute(f, ec).lexically_normal().string() + ":" +
         std::to_string(fs::file_size(f, ec)) + ":" +
         std::to_string(fs::last_write_time(f, ec).time_since_epoch().count());
}

}  // namespace

CaptureScans::CaptureScans(const fs::path& file, const CaptureOptions& options,
                           const CaptureProgress& progress)
    : path_(file), given_(options), resolved_(options) {
  CaptureReader reader(file, options);
  index_.sensor = reader.sensor();
  index_.model = reader.model();
  index_.how = reader.how();
  index_.calibration = reader.calibrationSource();
  // What the resumed readers of load() are told, so that their probe of a few packets
  // cannot decide another model, return mode or metadata than this full read did.
  const bool ouster = index_.sensor.rfind("Ouster", 0) == 0;
  resolved_.model = ouster ? "Ouster" : index_.model;
  std::error_code ec;
  if (ouster) resolved_.calibration = index_.calibration;
  if (!resolved_.calibration.empty())
    resolved_.calibration = fs::absolute(resolved_.calibration, ec).lexically_normal();
  resolved_.metadata_beside = false;

  LidarFrame f;
  std::uint64_t partial_since_complete = 0;
  while (reader.next(f)) {
    ++index_.frames_read;
    if (progress && index_.frames_read % 16 == 0)
      progress(reader.pcap().bytesRead(), reader.pcap().fileSize());
    if (!f.complete) {
      if (index_.frames.empty())
        ++index_.skipped_first;
      else
        ++partial_since_complete;
      continue;
    }
    index_.skipped_between += partial_since_complete;
    partial_since_complete = 0;
    index_.frames.push_back(
        {f.index, f.start_s, f.first_packet, f.resume_offset, f.resume_packet, f.size()});
  }
  index_.skipped_last = partial_since_complete;
  index_.stats = reader.stats();
  if (progress) progress(reader.pcap().fileSize(), reader.pcap().fileSize());
  if (index_.frames.empty())
    throw InputError(file, "no complete frame in " + std::to_string(index_.frames_read) +
                               " frames of " + std::to_string(index_.stats.data_packets) +
                               " data packets (" + index_.sensor +
                               "): the capture holds less than one revolution");
}

LidarFrame CaptureScans::frame(std::size_t i) const {
  if (i >= index_.frames.size())
    throw UsageError("CaptureScans::frame: index " + std::to_string(i) + " out of range (" +
                     std::to_string(index_.frames.size()) + " complete frames)");
  const CaptureFrameEntry& e = index_.frames[i];
  CaptureOptions o = resolved_;
  o.resume_offset = e.resume_offset;
  o.resume_packet = e.resume_packet;
  CaptureReader reader(path_, o);
  LidarFrame f;
  while (reader.next(f)) {
    if (f.first_packet == e.first_packet && f.complete) return f;
    if (f.first_packet > e.first_packet) break;
  }
  throw InputError(path_, "frame " + std::to_string(e.frame) + " (packet " +
                              std::to_string(e.first_packet) +
                              ") no longer decodes whole: has the file changed since it was "
                              "opened?");
}

PointCloud CaptureScans::load(std::size_t i, ReadStats& stats) const {
  const LidarFrame f = frame(i);
  stats.points_in_file = f.measurements;
  stats.dropped_non_finite = 0;
  stats.format = "packet capture (" + index_.model + ")";
  PointCloud c = f.toCloud();
  c.timestamp_s = index_.frames[i].time_s;
  return c;
}

std::string CaptureScans::fingerprint() const {
  std::string s = "capture model=" + given_.model + " calibration=" + fileStamp(given_.calibration);
  s += " metadata=" + fileStamp(resolved_.calibration) + " ports=";
  for (auto p : given_.ports) s += std::to_string(p) + ",";
  return s;
}

nlohmann::json CaptureScans::report() const {
  const CaptureIndex& x = index_;
  return {{"file", fs::absolute(path_).lexically_normal().string()},
          {"sensor", x.sensor},
          {"model_decided_by", x.how},
          {"calibration", x.calibration},
          {"scan_time", "first firing of the frame"},
          {"data_packets", x.stats.data_packets},
          {"frames",
           {{"read", x.frames_read},
            {"scans", x.frames.size()},
            {"skipped",
             {{"partial_at_start", x.skipped_first},
              {"partial_at_end", x.skipped_last},
              {"partial_between", x.skipped_between}}}}}};
}

ScanSequence openCaptureSequence(const fs::path& file, const CaptureOptions& options,
                                 const CaptureProgress& progress) {
  auto scans = std::make_shared<const CaptureScans>(file, options, progress);
  std::vector<double> times;
  times.reserve(scans->index().frames.size());
  for (const auto& e : scans->index().frames) times.push_back(e.time_s);
  const std::string sensor = scans->index().sensor;
  return ScanSequence::fromSource(file, std::move(times), sensor, ScanSequence::TimeSource::Capture,
                                  std::move(scans));
}

bool isCaptureInput(const fs::path& input) {
  std::error_code ec;
  if (!fs::is_regular_file(input, ec)) return false;
  std::string ext = input.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".pcap" || ext == ".pcapng" || looksLikeCaptureFile(input);
}

ScanSequence openScanInput(const fs::path& input, const CaptureOptions& options,
                           const CaptureProgress& progress) {
  if (isCaptureInput(input)) return openCaptureSequence(input, options, progress);
  return ScanSequence::open(input);
}

}  // namespace wl::capture
