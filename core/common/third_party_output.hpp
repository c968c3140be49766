#pragma once
// Third-party libraries that print straight to the process's stdout and stderr (PCL's
// Poisson reconstruction: "Vertex pair not in list", "[WARNING] Initial residual too
// low"; OctoMap's "Writing N nodes to output stream... done.") are caught at the file
// descriptors while a ThirdPartyOutputScope lives, so a terminal shows only Waterline's
// own progress and results:
//  - a line that matches one of those known messages is kept out of the terminal: it is
//    appended to the log file set by ThirdPartyLogScope (one line per message, with the
//    library's name) and counted;
//  - every other byte passes through to the original descriptor unchanged and at once
//    (Waterline's progress lines, anything unknown), so nothing is hidden that nobody
//    asked to hide.
// Scopes nest and may overlap from several threads: the descriptors are redirected once,
// while at least one scope lives. Output written through the C stdio buffers is flushed
// when the last scope ends, so a buffered message is classified too.
#include <cstddef>
#include <filesystem>
#include <string>

namespace wl {

class ThirdPartyOutputScope {
 public:
  ThirdPartyOutputScope();
  ~ThirdPartyOutputScope();
  ThirdPartyOutputScope(const ThirdPartyOutputScope&) = delete;
  ThirdPartyOutputScope& operator=(const ThirdPartyOutputScope&) = delete;

 private:
  bool active_ = false;  // false when the descriptors could not be redirected
};

// Where the caught lines go while this scope lives (the previous target afterwards);
// without one they are counted and dropped. The file is created on the first caught line.
class ThirdPartyLogScope {
 public:
  explicit ThirdPartyLogScope(std::filesystem::path file);
  ~ThirdPartyLogScope();
  ThirdPartyLogScope(const ThirdPartyLogScope&) = delete;
  ThirdPartyLogScope& operator=(const ThirdPartyLogScope&) = delete;

 private:
  std::filesystem::path previous_;
};

// Lines caught since the process started.
std::size_t thirdPartyLinesCaught();

// The library a line of output is known to come from ("PCL Poisson", "OctoMap"), or ""
// when it is not a known third-party message (exposed for the tests).
std::string thirdPartySource(const std::string& line);

}  // namespace wl
