#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>

#include "app/cli/command_registry.hpp"

namespace wl::cli {
namespace {

std::atomic<bool>* g_cancel = nullptr;

extern "C" void onSigint(int) {
  if (g_cancel) g_cancel->store(true);
}

class TerminalSink {
 public:
  TerminalSink() : tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const std::string& stage, double fraction, const std::string& msg) {
    std::lock_guard lock(mutex_);
    using clock = std::chrono::steady_clock;
    const auto now = clock::now();
    const bool stage_changed = stage != last_stage_;
    if (fraction >= 0 && !stage_changed && fraction < 1.0 &&
        now - last_ < (tty_ ? std::chrono::milliseconds(100) : std::chrono::seconds(2)))
      return;
    last_ = now;
    last_stage_ = stage;
    if (fraction < 0) {
      std::fprintf(stderr, "%s[%s] %s\n", tty_ ? "\r\033[K" : "", stage.c_str(), msg.c_str());
      return;
    }
    const int pct = static_cast<int>(std::lround(fraction * 100.0));
    if (tty_) {
      const int width = 30;
      const int filled = static_cast<int>(fraction * width);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\r\033[K%-14s [%s] %3d%% %s", stage.c_str(), bar.c_str(), pct,
                   msg.c_str());
      if (fraction >= 1.0) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "%s: %d%% %s\n", stage.c_str(), pct, msg.c_str());
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
  std::mutex mutex_;
  std::string last_stage_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

void reportThirdPartyLog(const std::filesystem::path& log_file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(log_file, ec)) return;
  std::ifstream in(log_file);
  std::size_t lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  std::fprintf(stderr, "third-party libraries printed %zu line%s, kept in %s\n", lines,
               lines == 1 ? "" : "s", std::filesystem::absolute(log_file).c_str());
}

Progress& progress() {
  static Progress p = [] {
    Progress pr;
    auto sink = std::make_shared<TerminalSink>();
    pr.setCallback(
        [sink](const std::string& s, double f, const std::string& m) { (*sink)(s, f, m); });
    return pr;
  }();
  static const bool installed = [] {
    static std::shared_ptr<std::atomic<bool>> keep = p.cancelFlag();
    g_cancel = keep.get();
    struct sigaction sa {};
    sa.sa_handler = onSigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    return true;
  }();
  (void)installed;
  return p;
}

}  // namespace wl::cli
