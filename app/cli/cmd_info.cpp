// waterline-cli info INPUT [--json] [--sample N]: what a mission, scan folder or cloud
// file holds (docs/contract.md). Reads every scan by default, with progress.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/io/read_cloud.hpp"
#include "core/io/scan_sequence.hpp"

namespace {

struct Options {
  std::string input;
  bool json = false;
  std::size_t sample = 0;  // 0: read every scan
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
     << "\n"
     << "duration         " << s.duration_s << " s (timestamps from "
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

int run(const Options& opt) {
  const auto seq = wl::ScanSequence::open(opt.input);
  const std::vector<std::size_t> which = scansToRead(seq.size(), opt.sample);
  InputSummary s;
  s.scans = seq.size();
  s.scans_read = which.size();
  readScans(seq, which, s);
  readTimes(seq, s);
  if (opt.json)
    printJson(opt, seq, s);
  else
    printText(opt, seq, s);
  return wl::cli::kOk;
}

const bool registered = wl::cli::registerCommand(
    {"info", "What a mission, scan folder or cloud file holds (scans, points, duration, extent)",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("input", opt->input,
                      "Mission directory, folder of scans (.pcd .ply .bin) or one cloud file")
           ->required();
       sub.add_flag("--json", opt->json, "Print one JSON object instead of text");
       sub.add_option("--sample", opt->sample,
                      "Read only N evenly spaced scans for the point statistics (default: all)");
       return [opt] { return run(*opt); };
     }});

}  // namespace
