// waterline-cli info INPUT [--json] [--sample N]: what a mission, scan folder, cloud
// file, sonar file (Oculus capture, ARIS frame) or LiDAR packet capture (pcap, pcapng;
// app/cli/info_capture.cpp) holds (docs/contract.md, docs/cli.md). Reads every scan,
// ping and packet by default, with progress.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "app/cli/capture_options.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/info_capture.hpp"
#include "core/capture/pcap.hpp"
#include "core/common/error.hpp"
#include "core/io/read_cloud.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/sonar/mission_ping.hpp"
#include "core/sonar/sonar_file.hpp"

namespace {

namespace fs = std::filesystem;
namespace sonar = wl::sonar;

struct Options {
  std::string input;
  bool json = false;
  std::size_t sample = 0;  // 0: read every scan
  // Header-less ARIS frames: what the payload does not say.
  int ping_mode = 0;                // 0: from size and content
  std::string aris_order;           // "", "sent" or "reordered"
  std::vector<double> aris_window;  // start, length (m)
  double aris_sound_speed = 1500;
  wl::cli::CaptureOptions capture;  // packet captures: what the packets may not say
  bool arisGiven() const { return ping_mode != 0 || !aris_order.empty() || !aris_window.empty(); }
};

const char* timeSourceName(wl::ScanSequence::TimeSource s) {
  switch (s) {
    case wl::ScanSequence::TimeSource::Mission:
      return "mission.json";
    case wl::ScanSequence::TimeSource::SideFile:
      return "timestamps.txt";
    case wl::ScanSequence::TimeSource::FileName:
      return "file names";
    case wl::ScanSequence::TimeSource::Rate:
      return "index / 10 Hz";
    case wl::ScanSequence::TimeSource::Capture:
      return "the capture's packet times";
  }
  return "?";
}

nlohmann::json vec(const Eigen::Vector3f& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

// Which scans to read: all, or `sample` evenly spaced ones (first and last included).
std::vector<std::size_t> scansToRead(std::size_t n, std::size_t sample) {
  std::vector<std::size_t> which;
  if (sample == 0 || sample >= n) {
    for (std::size_t i = 0; i < n; ++i) which.push_back(i);
  } else {
    for (std::size_t k = 0; k < sample; ++k)
      which.push_back(sample == 1 ? 0 : k * (n - 1) / (sample - 1));
    which.erase(std::unique(which.begin(), which.end()), which.end());
  }
  return which;
}

// What `info` reports about an input.
struct InputSummary {
  std::size_t scans = 0, scans_read = 0, pings = 0;
  std::uint64_t min_pts = 0, max_pts = 0, total = 0, dropped = 0;
  double median_pts = 0, duration_s = 0;
  wl::Bounds3f bounds;
  std::string formats, sonar_model;
  std::optional<wl::sonar::Ping> first_ping;  // the mission's first ping, in the ping model
  bool background = false;                    // the mission's background ping was read
  bool sampled() const { return scans_read < scans; }
};

// Reads the chosen scans (with progress): their point counts, bounds and formats.
void readScans(const wl::ScanSequence& seq, const std::vector<std::size_t>& which,
               InputSummary& s) {
  auto& progress = wl::cli::progress();
  progress.setStage("info");
  std::vector<std::uint64_t> counts;
  for (std::size_t k = 0; k < which.size(); ++k) {
    progress.update(k, which.size(), seq.file(which[k]).filename().string());
    wl::ReadStats stats;
    const wl::PointCloud c = seq.load(which[k], stats);
    counts.push_back(c.size());
    s.total += c.size();
    s.dropped += stats.dropped_non_finite;
    s.bounds.extend(c.bounds());
    if (s.formats.find(stats.format) == std::string::npos)
      s.formats += (s.formats.empty() ? "" : ", ") + stats.format;
  }
  progress.update(which.size(), which.size(), "done");
  std::sort(counts.begin(), counts.end());
  if (const std::size_t ns = counts.size(); ns > 0) {
    s.min_pts = counts[0];
    s.max_pts = counts[ns - 1];
    const std::size_t m = ns / 2;
    s.median_pts = ns % 2 ? static_cast<double>(counts[m])
                          : 0.5 * static_cast<double>(counts[m - 1] + counts[m]);
  }
}

// The sonar pings and the span of every time stamp, scans and pings together.
void readTimes(const wl::ScanSequence& seq, InputSummary& s) {
  const std::size_t n = seq.size();
  double t0 = n ? seq.timestamp(0) : 0, t1 = n ? seq.timestamp(n - 1) : 0;
  if (seq.mission() && seq.mission()->sonar) {
    const auto& sonar = *seq.mission()->sonar;
    s.pings = sonar.pings.size();
    s.sonar_model = sonar.model;
    if (!sonar.pings.empty()) {
      t0 = n ? std::min(t0, sonar.pings.front().t) : sonar.pings.front().t;
      t1 = n ? std::max(t1, sonar.pings.back().t) : sonar.pings.back().t;
    }
  }
  s.duration_s = t1 - t0;
}

// The sonar geometry through the ping model: the first ping and the background, which
// also checks that their size agrees with mission.json.
void readSonarGeometry(const wl::ScanSequence& seq, InputSummary& s) {
  if (!seq.mission() || !seq.mission()->sonar) return;
  const wl::Mission& m = *seq.mission();
  if (!m.sonar->pings.empty()) s.first_ping = sonar::readMissionPing(m, 0);
  if (!m.sonar->background.empty()) {
    sonar::readMissionBackground(m);
    s.background = true;
  }
}

nlohmann::json pingGeometryJson(const sonar::Ping& p) {
  const sonar::BearingSpan b = sonar::bearingSpan(p);
  return {{"beams", p.beams},
          {"bins", p.bins},
          {"bearing_deg", {{"min", b.min_deg}, {"max", b.max_deg}, {"uniform", b.uniform}}},
          {"range_start_m", p.range_start_m},
          {"range_resolution_m", p.bin_size_m},
          {"range_max_m", p.rangeMax()},
          {"sound_speed_mps", p.sound_speed_mps},
          {"beam_width_deg", p.beam_width_deg},
          {"bit_depth", p.bit_depth}};
}

std::string pingGeometryText(const sonar::Ping& p) {
  const sonar::BearingSpan b = sonar::bearingSpan(p);
  std::ostringstream os;
  os << std::setprecision(6) << p.beams << " beams, " << b.min_deg << " to " << b.max_deg
     << " deg (" << (b.uniform ? "uniform" : "not uniform") << "), " << p.bins << " bins x "
     << p.bin_size_m << " m, " << p.range_start_m << " to " << p.rangeMax() << " m, "
     << p.sound_speed_mps << " m/s, " << p.bit_depth << "-bit";
  return os.str();
}

void printJson(const Options& opt, const wl::ScanSequence& seq, const InputSummary& s) {
  nlohmann::json j;
  j["input"] = opt.input;
  j["sensor"] = seq.sensor();
  j["scans"] = s.scans;
  j["scans_read"] = s.scans_read;
  j["sampled"] = s.sampled();
  j["points_per_scan"] = {{"min", s.min_pts}, {"median", s.median_pts}, {"max", s.max_pts}};
  j["points_read"] = s.total;
  j["dropped_non_finite"] = s.dropped;
  j["pings"] = s.pings;
  if (!s.sonar_model.empty()) j["sonar"] = s.sonar_model;
  if (s.first_ping) {
    j["sonar_geometry"] = pingGeometryJson(*s.first_ping);
    j["sonar_background"] = s.background;
  }
  j["duration_s"] = s.duration_s;
  j["time_source"] = timeSourceName(seq.timeSource());
  j["formats"] = s.formats;
  if (s.bounds.valid())
    j["bounds_m"] = {{"min", vec(s.bounds.min)}, {"max", vec(s.bounds.max)}};
  else
    j["bounds_m"] = nullptr;
  if (seq.mission()) j["truth"] = seq.mission()->hasTruth();
  std::cout << j.dump(2) << "\n";
}

void printText(const Options& opt, const wl::ScanSequence& seq, const InputSummary& s) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "input            " << opt.input << "\n"
     << "sensor           " << seq.sensor() << (s.formats.empty() ? "" : " (" + s.formats + ")")
     << "\n"
     << "scans            " << s.scans;
  if (s.sampled()) os << " (statistics from a sample of " << s.scans_read << ")";
  os << "\npoints per scan  min " << s.min_pts << ", median " << s.median_pts << ", max "
     << s.max_pts << "\n"
     << "points read      " << s.total << " (" << s.dropped << " non-finite points dropped)\n"
     << "pings            " << s.pings << (s.sonar_model.empty() ? "" : " (" + s.sonar_model + ")")
     << "\n";
  if (s.first_ping)
    os << "sonar geometry   " << pingGeometryText(*s.first_ping)
       << (s.background ? "; background ping read" : "; no background ping") << "\n";
  os << "duration         " << s.duration_s << " s (timestamps from "
     << timeSourceName(seq.timeSource()) << ")\n";
  if (s.bounds.valid()) {
    const wl::Bounds3f& b = s.bounds;
    os << "bounds (m)       min [" << b.min.x() << ", " << b.min.y() << ", " << b.min.z() << "]\n"
       << "                 max [" << b.max.x() << ", " << b.max.y() << ", " << b.max.z() << "]\n"
       << "extent (m)       " << b.size().x() << " x " << b.size().y() << " x " << b.size().z()
       << "\n";
  } else {
    os << "bounds (m)       none (no points)\n";
  }
  if (seq.mission())
    os << "ground truth     " << (seq.mission()->hasTruth() ? "yes (truth/)" : "no") << "\n";
  std::cout << os.str();
}

// ---- Sonar files (Oculus captures, header-less ARIS frames) ----

bool isScanExtension(const fs::path& p) { return wl::cloudFormatOf(p) != wl::CloudFormat::Unknown; }

// Which sonar format the input is, if any: an Oculus capture by its message header, an
// ARIS frame when ARIS options are given or when a file that is not a scan file has a
// frame's size. A file that is none of these (nor a scan file) is an error.
sonar::SonarFileKind sonarKind(const Options& opt) {
  const fs::path in = opt.input;
  std::error_code ec;
  if (!fs::is_regular_file(in, ec)) return sonar::SonarFileKind::None;
  const sonar::SonarFileKind kind = sonar::detectSonarFile(in);
  if (kind == sonar::SonarFileKind::Oculus) return kind;
  if (opt.arisGiven()) return sonar::SonarFileKind::ArisFrame;
  if (isScanExtension(in)) return sonar::SonarFileKind::None;
  if (kind == sonar::SonarFileKind::None)
    throw wl::InputError(in,
                         "neither an Oculus capture (no \"SO\" message header at byte 0) nor a "
                         "header-less ARIS frame (the size is not 48, 64, 96 or 128 beams x "
                         "200-4000 samples) nor a scan file (.pcd, .ply, .bin)",
                         0);
  return kind;
}

sonar::ArisFrameOptions arisOptions(const Options& opt) {
  sonar::ArisFrameOptions o;
  o.ping_mode = opt.ping_mode;
  if (opt.aris_order == "sent") o.order = sonar::ArisOrder::AsSent;
  if (opt.aris_order == "reordered") o.order = sonar::ArisOrder::Reordered;
  if (opt.aris_window.size() == 2) {
    o.window.start_m = opt.aris_window[0];
    o.window.length_m = opt.aris_window[1];
  }
  o.window.sound_speed_mps = opt.aris_sound_speed;
  return o;
}

// "415323-415325 (consecutive)" or the first ids.
std::string idsText(const std::vector<std::uint64_t>& ids) {
  if (ids.empty()) return "none";
  bool consecutive = true;
  for (std::size_t i = 1; i < ids.size(); ++i)
    consecutive = consecutive && ids[i] == ids[i - 1] + 1;
  std::ostringstream os;
  if (consecutive && ids.size() > 1) {
    os << ids.front() << "-" << ids.back() << " (consecutive)";
    return os.str();
  }
  for (std::size_t i = 0; i < ids.size() && i < 8; ++i) os << (i ? ", " : "") << ids[i];
  if (ids.size() > 8) os << ", ... " << ids.back();
  return os.str();
}

nlohmann::json sonarJson(const Options& opt, const sonar::SonarFileSummary& s) {
  nlohmann::json j = {{"input", opt.input},
                      {"sensor", s.format},
                      {"format", s.format},
                      {"scans", 0},
                      {"pings", s.pings},
                      {"beams", s.beams},
                      {"bins", s.bins},
                      {"bearing_deg",
                       {{"min", s.bearings.min_deg},
                        {"max", s.bearings.max_deg},
                        {"uniform", s.bearings.uniform},
                        {"max_step_deviation_deg", s.bearings.max_step_deviation_deg}}},
                      {"range_start_m", s.range_start_m},
                      {"range_resolution_m", s.range_resolution_m},
                      {"range_max_m", s.range_max_m},
                      {"sound_speed_mps", s.sound_speed_mps},
                      {"beam_width_deg", s.beam_width_deg},
                      {"bit_depth", s.bit_depth},
                      {"gain_sent", s.gain_sent},
                      {"geometry_varies", s.geometry_varies},
                      {"ping_ids", s.ping_ids}};
  // The keys every info --json has (docs/contract.md): a sonar file has no points.
  j["points_per_scan"] = {{"min", 0}, {"median", 0}, {"max", 0}};
  j["duration_s"] = s.duration_s;
  j["bounds_m"] = nullptr;
  if (s.oculus_version)
    j["oculus"] = {{"version", s.oculus_version},
                   {"frequency_hz", s.frequency_hz},
                   {"skipped_messages", s.skipped_messages}};
  if (s.aris)
    j["aris"] = {{"ping_mode", s.aris->ping_mode},
                 {"samples_per_beam", s.aris->samples_per_beam},
                 {"order", sonar::arisOrderName(s.aris->order)},
                 {"ping_mode_inferred", s.aris->ping_mode_inferred},
                 {"order_inferred", s.aris->order_inferred},
                 {"roughness", s.aris->roughness},
                 {"runner_up_roughness", s.aris->runner_up_roughness}};
  return j;
}

std::string sensorText(const sonar::SonarFileSummary& s) {
  std::ostringstream os;
  os << s.format;
  if (s.oculus_version)
    os << " v" << s.oculus_version << " (" << s.skipped_messages << " other messages skipped)";
  if (s.aris) {
    const sonar::ArisLayout& a = *s.aris;
    os << ", ping mode " << a.ping_mode << " (" << s.beams << " beams), "
       << sonar::arisOrderName(a.order);
    if (a.ping_mode_inferred || a.order_inferred)
      os << "; " << (a.ping_mode_inferred ? "ping mode" : "")
         << (a.ping_mode_inferred && a.order_inferred ? " and " : "")
         << (a.order_inferred ? "order" : "") << " inferred from size and content";
  }
  return os.str();
}

void printSonarText(const Options& opt, const sonar::SonarFileSummary& s) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "input            " << opt.input << "\n"
     << "sensor           " << sensorText(s) << "\n"
     << "pings            " << s.pings << ", ids " << idsText(s.ping_ids) << "\n"
     << "beams            " << s.beams << ", bearings " << s.bearings.min_deg << " to "
     << s.bearings.max_deg << " deg (" << (s.bearings.uniform ? "uniform" : "not uniform") << ")\n"
     << "range bins       " << s.bins << " x " << s.range_resolution_m << " m, " << s.range_start_m
     << " to " << s.range_max_m << " m"
     << (s.aris ? " (window assumed: a header-less frame has none)" : "") << "\n"
     << "sound speed      " << s.sound_speed_mps << " m/s (as the sonar assumed it)\n"
     << "samples          " << s.bit_depth << "-bit, gain sent: " << (s.gain_sent ? "yes" : "no")
     << "\n"
     << "beam width       " << s.beam_width_deg << " deg across the fan\n";
  if (s.oculus_version) os << "frequency        " << s.frequency_hz / 1e6 << " MHz\n";
  if (s.geometry_varies) os << "note             later pings change the geometry\n";
  std::cout << os.str();
}

int runSonar(const Options& opt, sonar::SonarFileKind kind) {
  auto& progress = wl::cli::progress();
  progress.setStage("info");
  progress.update(0, 1, fs::path(opt.input).filename().string());
  sonar::SonarFileSummary s;
  try {
    s = kind == sonar::SonarFileKind::Oculus
            ? sonar::summarizeOculusFile(opt.input)
            : sonar::summarizeArisFrame(opt.input, arisOptions(opt));
  } catch (const wl::InputError& e) {
    if (kind != sonar::SonarFileKind::ArisFrame || e.reason().find("give the") == std::string::npos)
      throw;
    throw wl::InputError(e.file(), e.reason() + " (--ping-mode, --aris-order)", e.byteOffset(),
                         e.record());
  }
  progress.update(1, 1, "done");
  if (opt.json)
    std::cout << sonarJson(opt, s).dump(2) << "\n";
  else
    printSonarText(opt, s);
  return wl::cli::kOk;
}

bool isCapture(const Options& opt) {
  std::error_code ec;
  return fs::is_regular_file(opt.input, ec) && wl::capture::looksLikeCaptureFile(opt.input);
}

int run(const Options& opt) {
  if (isCapture(opt)) {
    if (opt.arisGiven())
      throw wl::UsageError("--ping-mode, --aris-order and --aris-window apply to ARIS frames only");
    return wl::cli::runCaptureInfo(
        {opt.input, opt.json, opt.capture.calibration, opt.capture.model, opt.capture.ports});
  }
  if (opt.capture.given())
    throw wl::UsageError("--calibration, --model and --port apply to packet captures only");
  if (const sonar::SonarFileKind kind = sonarKind(opt); kind != sonar::SonarFileKind::None)
    return runSonar(opt, kind);
  if (opt.arisGiven())
    throw wl::UsageError("--ping-mode, --aris-order and --aris-window apply to ARIS frames only");
  const auto seq = wl::ScanSequence::open(opt.input);
  const std::vector<std::size_t> which = scansToRead(seq.size(), opt.sample);
  InputSummary s;
  s.scans = seq.size();
  s.scans_read = which.size();
  readScans(seq, which, s);
  readTimes(seq, s);
  readSonarGeometry(seq, s);
  if (opt.json)
    printJson(opt, seq, s);
  else
    printText(opt, seq, s);
  return wl::cli::kOk;
}

const bool registered = wl::cli::registerCommand(
    {"info",
     "What a mission, scan folder, cloud file, sonar file or LiDAR packet capture holds (scans, "
     "points, pings, frames, duration, extent, sonar geometry, sensor model)",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("input", opt->input,
                      "Mission directory, folder of scans (.pcd .ply .bin), one cloud file, an "
                      "Oculus capture, a header-less ARIS frame or a Velodyne / Ouster packet "
                      "capture (.pcap, .pcapng)")
           ->required();
       sub.add_flag("--json", opt->json, "Print one JSON object instead of text");
       sub.add_option("--sample", opt->sample,
                      "Read only N evenly spaced scans for the point statistics (default: all)");
       sub.add_option("--ping-mode", opt->ping_mode,
                      "ARIS frame: ping mode (default: from the size and the content)")
           ->check(CLI::IsMember({1, 3, 6, 9}));
       sub.add_option("--aris-order", opt->aris_order,
                      "ARIS frame: samples as sent by the sonar or reordered as in .aris files "
                      "(default: from the content)")
           ->check(CLI::IsMember({"sent", "reordered"}));
       sub.add_option("--aris-window", opt->aris_window,
                      "ARIS frame: range window START LENGTH in metres (default 1 10: a "
                      "header-less frame does not say)")
           ->expected(2);
       sub.add_option("--aris-sound-speed", opt->aris_sound_speed,
                      "ARIS frame: sound speed of the window, m/s (default 1500)")
           ->check(CLI::Range(1300.0, 1700.0));
       wl::cli::addCaptureOptions(sub, opt->capture);
       return [opt] { return run(*opt); };
     }});

}  // namespace
