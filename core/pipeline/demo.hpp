#pragma once
// The built-in demo mission (docs/contract.md: "waterline --demo opens the demo mission,
// generated on first use into the user cache directory"). One place decides what the
// demo is, for the GUI and for `waterline-cli demo`.
#include <filesystem>

#include "core/common/progress.hpp"

namespace wl::demo {

// $XDG_CACHE_HOME/waterline, else $HOME/.cache/waterline, else the temp directory.
std::filesystem::path cacheDir();

// The demo mission folder; simulated (jetty, 60 s, seed 1, sonar on) the first time,
// re-used afterwards when its mission.json reads back. Returns the mission directory.
std::filesystem::path ensureMission(Progress& progress);

// Where the demo reconstruction is written.
std::filesystem::path resultDir();

}  // namespace wl::demo
