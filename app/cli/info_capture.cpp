#include "app/cli/info_capture.hpp"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/command_registry.hpp"
#include "core/capture/capture_summary.hpp"

namespace wl::cli {
namespace {

namespace cap = wl::capture;

nlohmann::json toJson(const CaptureInfoOptions& opt, const cap::CaptureSummary& s) {
  const cap::CaptureStats& st = s.stats;
  const cap::UdpCounts& u = st.udp;
  nlohmann::json j;
  j["input"] = opt.input;
  j["sensor"] = s.sensor;
  j["format"] = s.format;
  // The keys every info --json has (docs/contract.md): a capture's scans are its frames.
  j["scans"] = s.frames;
  j["points_per_scan"] = {
      {"min", s.points_min}, {"median", s.points_median}, {"max", s.points_max}};
  j["duration_s"] = s.duration_s;
  j["bounds_m"] = nullptr;
  j["pings"] = 0;
  j["capture"] = {
      {"model", s.model},
      {"return_mode", s.return_mode},
      {"lasers", s.lasers},
      {"model_decided_by", s.how},
      {"calibration", s.calibration},
      {"frames",
       {{"total", s.frames}, {"complete", s.complete_frames}, {"partial", s.partial_frames}}},
      {"points_per_frame", s.points_per_frame},
      {"measurements_per_frame_median", s.measurements_median},
      {"rotation_hz", s.rotation_hz},
      {"packet_rate_hz", s.packet_rate_hz},
      {"nominal_packet_rate_hz", s.nominal_packet_rate_hz},
      {"ranges_m", {{"min", s.range_min_m}, {"median", s.range_median_m}, {"max", s.range_max_m}}},
      {"packets",
       {{"total", st.capture_packets},
        {"data", st.data_packets},
        {"position", st.position_packets},
        {"other_ports", st.other_ports},
        {"wrong_size", st.wrong_size},
        {"dropped", st.dropped},
        {"out_of_order", st.out_of_order},
        {"not_ip", u.not_ip},
        {"not_udp", u.not_udp},
        {"snapped", u.snapped},
        {"malformed", u.malformed},
        {"ip_length_repaired", u.ip_length_repaired},
        {"fragments", u.fragments},
        {"reassembled", u.reassembled},
        {"fragment_drops", u.fragment_drops},
        {"truncated_at_end", st.truncated_at_end},
        {"time_backwards", st.time_backwards}}},
      {"positions",
       {{"packets", st.position_packets},
        {"fixes", s.position_fixes},
        {"first", s.first_position}}},
      {"measurements", st.measurements},
      {"returns", st.returns}};
  return j;
}

// "name N" pairs of the non-zero counts, comma separated ("" when all are zero).
std::string nonZero(const std::vector<std::pair<const char*, std::uint64_t>>& counts) {
  std::ostringstream os;
  for (const auto& [name, n] : counts)
    if (n > 0) os << (os.tellp() > 0 ? ", " : "") << name << " " << n;
  return os.str();
}

void printText(const CaptureInfoOptions& opt, const cap::CaptureSummary& s) {
  const cap::CaptureStats& st = s.stats;
  const cap::UdpCounts& u = st.udp;
  std::ostringstream os;
  os << std::setprecision(6);
  os << "input            " << opt.input << "\n"
     << "format           " << s.format << "\n"
     << "sensor           " << s.sensor << "\n"
     << "decided by       " << s.how << "\n"
     << "calibration      " << s.calibration << "\n"
     << "packets          " << st.capture_packets << ": " << st.data_packets << " data, "
     << st.position_packets << " position/IMU, " << st.other_ports << " to other ports\n";
  const std::string skipped = nonZero({{"wrong size", st.wrong_size},
                                       {"not IPv4", u.not_ip},
                                       {"not UDP", u.not_udp},
                                       {"cut by the snap length", u.snapped},
                                       {"malformed", u.malformed},
                                       {"fragmented datagrams lost", u.fragment_drops},
                                       {"record cut by the end of the file", st.truncated_at_end}});
  os << "skipped          " << (skipped.empty() ? "none" : skipped) << "\n";
  const std::string notes = nonZero({{"IP length repaired from UDP", u.ip_length_repaired},
                                     {"reassembled from fragments", u.reassembled},
                                     {"capture time went backwards", st.time_backwards}});
  if (!notes.empty()) os << "notes            " << notes << "\n";
  os << "lost / late      " << st.dropped << " dropped, " << st.out_of_order
     << " out of order (from the sensor's time stamps)\n"
     << "frames           " << s.frames << ": " << s.complete_frames << " complete, "
     << s.partial_frames << " partial (cut by the start or end of the capture)\n"
     << "points per frame min " << s.points_min << ", median " << s.points_median << ", max "
     << s.points_max << " (" << (s.complete_frames ? "complete frames" : "all frames")
     << "; median " << s.measurements_median << " measurements with or without a return)\n"
     << "rotation         " << s.rotation_hz << " Hz\n"
     << "packet rate      " << s.packet_rate_hz
     << " /s (the sensor's own: " << s.nominal_packet_rate_hz << " /s)\n"
     << "ranges           " << s.range_min_m << " to " << s.range_max_m << " m, median "
     << s.range_median_m << " m\n"
     << "duration         " << s.duration_s << " s\n";
  const bool ouster = s.sensor.rfind("Ouster", 0) == 0;
  if (ouster && st.position_packets > 0)
    os << "IMU packets      " << st.position_packets << " (port 7503; contents not read)\n";
  else if (st.position_packets > 0)
    os << "positions        " << st.position_packets << " packets, " << s.position_fixes
       << " with a GPS fix" << (s.first_position.empty() ? "" : "; first: " + s.first_position)
       << "\n";
  std::cout << os.str();
}

}  // namespace

int runCaptureInfo(const CaptureInfoOptions& opt) {
  auto& bar = progress();
  bar.setStage("info");
  cap::CaptureOptions o;
  o.calibration = opt.calibration;
  o.model = opt.model;
  o.ports = opt.ports;
  const cap::CaptureSummary s = cap::summarizeCapture(
      opt.input, o,
      [&](std::uint64_t done, std::uint64_t total) { bar.update(done, total, "frames"); });
  bar.update(1, 1, "done");
  if (opt.json)
    std::cout << toJson(opt, s).dump(2) << "\n";
  else
    printText(opt, s);
  return kOk;
}

}  // namespace wl::cli
