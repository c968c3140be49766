#pragma once
// Elapsed wall time since a steady_clock time point, for stage and step timings in
// reports (report.json's wall_s, ScanRecord::wall_ms).
#include <chrono>

namespace wl {

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace wl
