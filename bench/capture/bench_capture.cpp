// bench_capture [--seconds S] [--runs R] [--out FILE.json]
// Decodes packet captures to frames with core/capture, each R times after one warm-up
// run (page cache warm), on one thread: a synthetic HDL-64E S2 capture of S seconds of
// sensor time (3472 packets/s, every laser returning, the two-point correction on every
// point) and the real Velodyne and Ouster captures of ../shared/data. Reports the median
// time, packets and points per second, and the ratio to the sensor's own packet rate
// (how many times faster than real time).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/capture/capture_reader.hpp"
#include "core/common/version.hpp"

namespace fs = std::filesystem;
namespace cap = wl::capture;

namespace {

void put(std::string& b, std::uint64_t v, int n, bool big = false) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<char>(v >> (big ? 8 * (n - 1 - i) : 8 * i)));
}

// A 64-laser db.xml with corrections of the size real units have.
std::string dbXml() {
  std::string x = "<DB><distLSB_>0.2</distLSB_><points_>";
  for (int i = 0; i < 64; ++i) {
    auto num = [](double v) { return std::to_string(v); };
    x += "<item><px><id_>" + std::to_string(i) + "</id_><rotCorrection_>" + num(-5 + 0.16 * i) +
         "</rotCorrection_><vertCorrection_>" + num(2 - 0.42 * i) +
         "</vertCorrection_><distCorrection_>" + num(110 + std::sin(i)) +
         "</distCorrection_><distCorrectionX_>" + num(115 + std::cos(i)) +
         "</distCorrectionX_><distCorrectionY_>" + num(108 + std::sin(2 * i)) +
         "</distCorrectionY_><vertOffsetCorrection_>" + num(19 + 0.1 * i) +
         "</vertOffsetCorrection_><horizOffsetCorrection_>" + (i % 2 ? "2.6" : "-2.6") +
         "</horizOffsetCorrection_><focalDistance_>" + num(1500 + 10 * i) +
         "</focalDistance_><focalSlope_>1.2</focalSlope_></px></item>";
  }
  return x + "</points_></DB>";
}

// `packets` HDL-64E S2 packets (6 columns of upper + lower blocks at 0.0864 degree steps,
// 288 us apart) in a classic pcap file.
void writeHdl64Capture(const fs::path& file, std::size_t packets) {
  std::ofstream out(file, std::ios::binary);
  std::string h;
  put(h, 0xa1b2c3d4, 4);
  put(h, 0x00040002, 4);
  put(h, 0, 8);
  put(h, 65535, 4);
  put(h, 1, 4);
  out << h;
  std::string rec;
  for (std::size_t k = 0; k < packets; ++k) {
    rec.clear();
    const std::uint64_t t_us = 1000000000ull * 1000000 / 1000000 + k * 288;
    put(rec, t_us / 1000000, 4);
    put(rec, t_us % 1000000, 4);
    put(rec, 1248, 4);
    put(rec, 1248, 4);
    rec += std::string(12, '\x11');
    put(rec, 0x0800, 2, true);
    put(rec, 0x4500, 2, true);
    put(rec, 1234, 2, true);
    put(rec, 0, 4, true);
    put(rec, 0x4011, 2, true);
    put(rec, 0, 2, true);
    put(rec, 0xC0A801C8, 4, true);
    put(rec, 0xFFFFFFFF, 4, true);
    put(rec, 2368, 2, true);
    put(rec, 2368, 2, true);
    put(rec, 1214, 2, true);
    put(rec, 0, 2, true);
    for (int b = 0; b < 12; ++b) {
      put(rec, b % 2 ? 0xDDFF : 0xEEFF, 2);
      put(rec, static_cast<std::uint64_t>(std::llround((k * 6 + b / 2) * 8.64)) % 36000, 2);
      for (int j = 0; j < 32; ++j) {
        put(rec, 1000 + (k * 7 + b * 13 + j * 29) % 30000, 2);  // 2 to 62 m
        put(rec, static_cast<std::uint64_t>(j * 8), 1);
      }
    }
    put(rec, k * 288 % 3600000000ull, 4);
    put(rec, 0xA0, 1);
    put(rec, 0x11, 1);
    out << rec;
  }
}

struct Case {
  std::string name, sensor;
  fs::path file, calibration;
  double sensor_packet_rate = 0;
};

struct Run {
  std::uint64_t packets = 0, points = 0, frames = 0;
  double rate = 0;
  std::string sensor;
};

Run decode(const Case& c) {
  cap::CaptureOptions o;
  o.calibration = c.calibration;
  cap::CaptureReader r(c.file, o);
  cap::LidarFrame f;
  Run run;
  while (r.next(f)) {
    run.points += f.size();
    ++run.frames;
  }
  run.packets = r.stats().data_packets;
  run.rate = r.packetRateHz();
  run.sensor = r.sensor();
  return run;
}

// CPU time of this thread: the decoding's cost on one core even when other processes
// share the machine (wall time then includes their turns).
double threadCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Waterline capture decoding benchmark: packets per second against the sensor's"};
  double seconds = 10;
  int runs = 7;
  std::string out = std::string(WATERLINE_SOURCE_DIR) + "/bench/results/capture.json";
  std::string data = WATERLINE_DATA_DIR;
  app.add_option("--seconds", seconds, "sensor time of the synthetic HDL-64E capture");
  app.add_option("--runs", runs, "timed runs per capture (median reported)");
  app.add_option("--data", data, "the shared data folder");
  app.add_option("--out", out, "JSON result file");
  CLI11_PARSE(app, argc, argv);

  const fs::path dir =
      fs::temp_directory_path() / ("waterline-bench-capture-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::size_t hdl64_packets = static_cast<std::size_t>(seconds * 1e6 / 288);
  writeHdl64Capture(dir / "hdl64.pcap", hdl64_packets);
  std::ofstream(dir / "db.xml") << dbXml();
  std::vector<Case> cases = {
      {"synthetic HDL-64E S2, db.xml", "HDL-64E", dir / "hdl64.pcap", dir / "db.xml"}};
  const fs::path d(data);
  for (const auto& [rel, name] : std::vector<std::pair<std::string, std::string>>{
           {"velodyne_pcap_veloview/monterey-first-100-packets_HDL-32E.pcap", "real HDL-32E"},
           {"velodyne_pcap_veloview/vlp-16-test-90deg-1-50-frames_VLP-16.pcap", "real VLP-16"},
           {"ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3.pcap", "real Ouster OS-1-128"}})
    if (fs::exists(d / rel)) cases.push_back({name, "", d / rel, {}});

  nlohmann::json results = nlohmann::json::array();
  for (const Case& c : cases) {
    Run run = decode(c);  // warm-up
    std::vector<double> t, cpu;
    for (int i = 0; i < runs; ++i) {
      const double c0 = threadCpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      run = decode(c);
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      cpu.push_back(threadCpuSeconds() - c0);
    }
    std::sort(t.begin(), t.end());
    std::sort(cpu.begin(), cpu.end());
    const double med = t[t.size() / 2], cpu_med = cpu[cpu.size() / 2];
    const double pps = static_cast<double>(run.packets) / med;
    const double ratio = pps / run.rate;
    const double cpu_ratio = static_cast<double>(run.packets) / cpu_med / run.rate;
    std::printf(
        "%-30s %-44s %7zu packets %9.0f packets/s %6.1f Mpoints/s  x%.0f real time "
        "(x%.0f by CPU time)  median %.4f s (min %.4f, max %.4f), CPU %.4f s\n",
        c.name.c_str(), run.sensor.c_str(), static_cast<std::size_t>(run.packets), pps,
        static_cast<double>(run.points) / med / 1e6, ratio, cpu_ratio, med, t.front(), t.back(),
        cpu_med);
    results.push_back({{"capture", c.name},
                       {"file", c.file.filename().string()},
                       {"sensor", run.sensor},
                       {"packets", run.packets},
                       {"frames", run.frames},
                       {"points", run.points},
                       {"median_s", med},
                       {"min_s", t.front()},
                       {"max_s", t.back()},
                       {"packets_per_s", pps},
                       {"points_per_s", static_cast<double>(run.points) / med},
                       {"sensor_packets_per_s", run.rate},
                       {"real_time_ratio", ratio},
                       {"cpu_median_s", cpu_med},
                       {"real_time_ratio_cpu", cpu_ratio}});
  }
  double load[1] = {0};
  if (::getloadavg(load, 1) != 1) load[0] = -1;
  nlohmann::json j{
      {"benchmark", "capture"},
      {"load_average_1min", load[0]},
      {"cores", ::sysconf(_SC_NPROCESSORS_ONLN)},
      {"waterline_version", wl::kVersion},
      {"threads", 1},
      {"runs", runs},
      {"statistic",
       "median of runs after one warm-up run; page cache warm; wall and thread CPU time"},
      {"what", "file to frames: pcap records, UDP, decoder, frame assembly"},
      {"results", results}};
  fs::remove_all(dir);
  if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
  std::ofstream(out) << j.dump(2) << "\n";
  std::cout << "wrote " << out << "\n";
  return 0;
}
