#pragma once
// What `waterline --demo` opens. One function, so the demo input changes in one place:
// the simulated demo mission of wl::demo (core/pipeline/demo.hpp).
#include <filesystem>

namespace wl::gui {

// Throws wl::UsageError naming the path when the demo input cannot be found.
std::filesystem::path demoInput();

// ../shared/data: the WATERLINE_DATA_DIR environment variable, else the configured path.
std::filesystem::path dataDir();

}  // namespace wl::gui
