#pragma once
// What `waterline --demo` opens. One function, so the demo input changes in one place:
// until the simulator's demo mission lands it is the real PCL test scans in
// ../shared/data/pcl_testdata (WATERLINE_DATA_DIR).
#include <filesystem>

namespace wl::gui {

// Throws wl::UsageError naming the path when the demo input cannot be found.
std::filesystem::path demoInput();

// ../shared/data: the WATERLINE_DATA_DIR environment variable, else the configured path.
std::filesystem::path dataDir();

}  // namespace wl::gui
