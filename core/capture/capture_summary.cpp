#include "core/capture/capture_summary.hpp"

#include <algorithm>
#include <cmath>

namespace wl::capture {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  if (v.size() % 2) return v[m];
  const double hi = v[m];
  return 0.5 * (*std::max_element(v.begin(), v.begin() + m) + hi);
}

std::string formatText(const PcapReader& r) {
  std::string s = r.format() == CaptureFormat::Pcap ? "pcap" : "pcapng";
  s += r.bigEndian() ? " (big-endian" : " (little-endian";
  if (r.format() == CaptureFormat::Pcap)
    s += r.nanosecond() ? ", nanosecond time stamps)" : ", microsecond time stamps)";
  else
    s += ")";
  return s;
}

}  // namespace

CaptureSummary summarizeCapture(const std::filesystem::path& file, const CaptureOptions& options,
                                const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  CaptureReader reader(file, options);
  CaptureSummary s;
  s.sensor = reader.sensor();
  s.how = reader.how();
  s.model = reader.model();
  s.return_mode = reader.returnMode();
  s.lasers = reader.lasers();
  s.calibration = reader.calibrationSource();
  s.nominal_packet_rate_hz = reader.packetRateHz();
  std::vector<double> complete_points, complete_meas, all_points, all_meas, ranges;
  double complete_span_s = 0;
  LidarFrame f;
  while (reader.next(f)) {
    if (progress) progress(reader.pcap().bytesRead(), reader.pcap().fileSize());
    ++s.frames;
    s.points_per_frame.push_back(f.size());
    s.frame_complete.push_back(f.complete);
    all_points.push_back(static_cast<double>(f.size()));
    all_meas.push_back(static_cast<double>(f.measurements));
    if (f.complete) {
      ++s.complete_frames;
      complete_points.push_back(static_cast<double>(f.size()));
      complete_meas.push_back(static_cast<double>(f.measurements));
      // A revolution lasts from its first firing to the next revolution's first; the
      // last firing is one firing short of that, made up by the covered azimuth.
      if (f.azimuth_covered_deg > 0)
        complete_span_s += (f.end_s - f.start_s) * 360.0 / f.azimuth_covered_deg;
    } else {
      ++s.partial_frames;
    }
    // Every 16th point's range: plenty for the extremes and the median of a revolution.
    for (std::size_t i = 0; i < f.points.size(); i += 16) ranges.push_back(f.points[i].norm());
    for (const auto& p : f.points) {
      const double r = p.norm();
      s.range_min_m = s.range_max_m == 0 ? r : std::min(s.range_min_m, r);
      s.range_max_m = std::max(s.range_max_m, r);
    }
  }
  s.format = formatText(reader.pcap());
  s.stats = reader.stats();
  const std::vector<double>& pts = complete_points.empty() ? all_points : complete_points;
  const std::vector<double>& meas = complete_meas.empty() ? all_meas : complete_meas;
  if (!pts.empty()) {
    s.points_min = static_cast<std::uint64_t>(*std::min_element(pts.begin(), pts.end()));
    s.points_max = static_cast<std::uint64_t>(*std::max_element(pts.begin(), pts.end()));
    s.points_median = median(pts);
    s.measurements_median = median(meas);
  }
  if (complete_span_s > 0) s.rotation_hz = static_cast<double>(s.complete_frames) / complete_span_s;
  s.duration_s = s.stats.last_s - s.stats.first_s;
  if (s.duration_s > 0) s.packet_rate_hz = static_cast<double>(s.stats.data_packets) / s.duration_s;
  s.range_median_m = median(ranges);
  for (const PositionRecord& p : reader.positions()) {
    s.position_fixes += p.valid_fix;
    if (s.first_position.empty()) s.first_position = p.sentence;
  }
  return s;
}

}  // namespace wl::capture
