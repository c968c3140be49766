#include "core/pipeline/demo.hpp"

#include <cstdlib>

#include "core/common/error.hpp"
#include "core/io/mission.hpp"
#include "core/sim/simulator.hpp"

namespace wl::demo {
namespace {
constexpr double kDemoDurationS = 60.0;
constexpr const char* kDemoName = "demo-jetty-60s-seed1";

bool missionReadsBack(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir / "mission.json")) return false;
  try {
    const Mission m = readMission(dir);
    return !m.scans.empty();
  } catch (const Error&) {
    return false;
  }
}
}  // namespace

std::filesystem::path cacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "waterline";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "waterline";
  return std::filesystem::temp_directory_path() / "waterline-cache";
}

std::filesystem::path resultDir() { return cacheDir() / (std::string(kDemoName) + "-result"); }

std::filesystem::path ensureMission(Progress& progress) {
  const std::filesystem::path dir = cacheDir() / kDemoName;
  if (missionReadsBack(dir)) return dir;
  // A half-written earlier attempt (cancelled) is removed and simulated again.
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  sim::SimOptions o;
  o.scene = "jetty";
  o.duration_s = kDemoDurationS;
  o.seed = 1;
  o.sonar = true;
  o.out = dir;
  progress.setStage("simulate");
  sim::simulateMission(o, progress);
  return dir;
}

}  // namespace wl::demo
