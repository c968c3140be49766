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

int run(const Options& opt) {
  const auto seq = wl::ScanSequence::open(opt.input);
  const std::size_t n = seq.size();
  // Which scans to read: all, or `sample` evenly spaced ones (first and last included).
  std::vector<std::size_t> which;
  if (opt.sample == 0 || opt.sample >= n) {
    for (std::size_t i = 0; i < n; ++i) which.push_back(i);
  } else {
    for (std::size_t k = 0; k < opt.sample; ++k)
      which.push_back(opt.sample == 1 ? 0 : k * (n - 1) / (opt.sample - 1));
    which.erase(std::unique(which.begin(), which.end()), which.end());
  }
  auto& progress = wl::cli::progress();
  progress.setStage("info");
  std::vector<std::uint64_t> counts;
  std::uint64_t total = 0, dropped = 0;
  wl::Bounds3f bounds;
  std::string formats;
  for (std::size_t k = 0; k < which.size(); ++k) {
    progress.update(k, which.size(), seq.file(which[k]).filename().string());
    wl::ReadStats stats;
    const wl::PointCloud c = seq.load(which[k], stats);
    counts.push_back(c.size());
    total += c.size();
    dropped += stats.dropped_non_finite;
    bounds.extend(c.bounds());
    if (formats.find(stats.format) == std::string::npos)
      formats += (formats.empty() ? "" : ", ") + stats.format;
  }
  progress.update(which.size(), which.size(), "done");

  std::vector<std::uint64_t> sorted = counts;
  std::sort(sorted.begin(), sorted.end());
  std::uint64_t min_pts = 0, max_pts = 0;
  double median_pts = 0;
  if (const std::size_t ns = sorted.size(); ns > 0) {
    min_pts = sorted[0];
    max_pts = sorted[ns - 1];
    const std::size_t m = ns / 2;
    median_pts = sorted.size() % 2 ? static_cast<double>(sorted[m])
                                   : 0.5 * static_cast<double>(sorted[m - 1] + sorted[m]);
  }
  std::size_t pings = 0;
  double t0 = n ? seq.timestamp(0) : 0, t1 = n ? seq.timestamp(n - 1) : 0;
  std::string sonar_model;
  if (seq.mission() && seq.mission()->sonar) {
    const auto& s = *seq.mission()->sonar;
    pings = s.pings.size();
    sonar_model = s.model;
    if (!s.pings.empty()) {
      t0 = n ? std::min(t0, s.pings.front().t) : s.pings.front().t;
      t1 = n ? std::max(t1, s.pings.back().t) : s.pings.back().t;
    }
  }
  const double duration_s = t1 - t0;
  const bool sampled = which.size() < n;

  if (opt.json) {
    nlohmann::json j;
    j["input"] = opt.input;
    j["sensor"] = seq.sensor();
    j["scans"] = n;
    j["scans_read"] = which.size();
    j["sampled"] = sampled;
    j["points_per_scan"] = {{"min", min_pts}, {"median", median_pts}, {"max", max_pts}};
    j["points_read"] = total;
    j["dropped_non_finite"] = dropped;
    j["pings"] = pings;
    if (!sonar_model.empty()) j["sonar"] = sonar_model;
    j["duration_s"] = duration_s;
    j["time_source"] = timeSourceName(seq.timeSource());
    j["formats"] = formats;
    if (bounds.valid())
      j["bounds_m"] = {{"min", vec(bounds.min)}, {"max", vec(bounds.max)}};
    else
      j["bounds_m"] = nullptr;
    if (seq.mission()) j["truth"] = seq.mission()->hasTruth();
    std::cout << j.dump(2) << "\n";
    return wl::cli::kOk;
  }
  std::ostringstream os;
  os << std::setprecision(6);
  os << "input            " << opt.input << "\n"
     << "sensor           " << seq.sensor() << (formats.empty() ? "" : " (" + formats + ")") << "\n"
     << "scans            " << n;
  if (sampled) os << " (statistics from a sample of " << which.size() << ")";
  os << "\npoints per scan  min " << min_pts << ", median " << median_pts << ", max " << max_pts
     << "\n"
     << "points read      " << total << " (" << dropped << " non-finite points dropped)\n"
     << "pings            " << pings << (sonar_model.empty() ? "" : " (" + sonar_model + ")")
     << "\n"
     << "duration         " << duration_s << " s (timestamps from "
     << timeSourceName(seq.timeSource()) << ")\n";
  if (bounds.valid()) {
    os << "bounds (m)       min [" << bounds.min.x() << ", " << bounds.min.y() << ", "
       << bounds.min.z() << "]\n"
       << "                 max [" << bounds.max.x() << ", " << bounds.max.y() << ", "
       << bounds.max.z() << "]\n"
       << "extent (m)       " << bounds.size().x() << " x " << bounds.size().y() << " x "
       << bounds.size().z() << "\n";
  } else {
    os << "bounds (m)       none (no points)\n";
  }
  if (seq.mission())
    os << "ground truth     " << (seq.mission()->hasTruth() ? "yes (truth/)" : "no") << "\n";
  std::cout << os.str();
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
