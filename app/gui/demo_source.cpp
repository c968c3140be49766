#include "app/gui/demo_source.hpp"

#include <cstdlib>

#include "core/common/error.hpp"

#ifndef WATERLINE_DATA_DIR
#define WATERLINE_DATA_DIR "../shared/data"
#endif

namespace wl::gui {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WATERLINE_DATA_DIR"); env && *env) return env;
  return WATERLINE_DATA_DIR;
}

std::filesystem::path demoInput() {
  const std::filesystem::path scans = dataDir() / "pcl_testdata";
  if (!std::filesystem::is_directory(scans))
    throw UsageError("demo input not found: " + scans.string() +
                     " (set WATERLINE_DATA_DIR to the shared data folder)");
  return scans;
}

}  // namespace wl::gui
