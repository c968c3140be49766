#include "core/common/third_party_output.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string_view>
#include <thread>

namespace wl {
namespace {

// The messages known to come from a library, by how they start. A message may follow
// Waterline's own text on one line (a progress bar ends without a newline): those marked
// `anywhere` are looked for inside a line too; " done." only where a line starts.
struct Known {
  std::string_view start;
  std::string_view source;
  bool anywhere;
};
constexpr std::array<Known, 5> kKnown{{
    {"Vertex pair not in list", "PCL Poisson", true},             // poisson4 marching cubes
    {"[WARNING] Initial residual too low", "PCL Poisson", true},  // poisson4 conjugate gradients
    {"Writing ", "OctoMap", true},  // "Writing N nodes to output stream... done." (writeBinary)
    {" done.", "OctoMap", false},   // its second half, when the first came on its own
    {"Warning: Input filestream", "OctoMap", true},
}};

// Where in text the first thing that is, or may still become, a known message starts
// (npos: none). A tail of text that is the beginning of a known start counts, so a
// message split across two writes is not passed on by halves.
std::size_t firstKnown(std::string_view text) {
  std::size_t first = std::string_view::npos;
  for (const Known& k : kKnown) {
    if (!k.anywhere) {
      if (text.starts_with(k.start) || k.start.starts_with(text)) return 0;
      continue;
    }
    first = std::min(first, text.find(k.start));
    for (std::size_t len = std::min(k.start.size() - 1, text.size()); len > 0; --len)
      if (text.ends_with(k.start.substr(0, len))) {
        first = std::min(first, text.size() - len);
        break;
      }
  }
  return first;
}

std::string_view stripEnd(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  return line;
}

void writeAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the terminal went away: nothing left to tell it
    data.remove_prefix(std::size_t(n));
  }
}

struct State {
  std::mutex mutex;  // scope count, start and stop
  int scopes = 0;
  int saved[2] = {-1, -1};  // the original stdout and stderr
  int pipe_read[2] = {-1, -1};
  std::thread forwarder;

  std::mutex log_mutex;
  std::filesystem::path log_file;
  std::atomic<std::size_t> caught{0};

  void keep(std::string_view line, std::string_view source) {
    ++caught;
    std::lock_guard lock(log_mutex);
    if (log_file.empty()) return;
    std::ofstream out(log_file, std::ios::app);
    out << '[' << source << "] " << stripEnd(line) << '\n';
  }

  // One descriptor's bytes: text before anything that may be a known message passes on
  // at once; a known message is kept once its line is complete; a line that started like
  // one but is not (our "Writing the tree") passes on whole.
  void take(int k, std::string& pending, bool at_end) {
    while (!pending.empty()) {
      const std::size_t at = firstKnown(pending);
      if (at == std::string::npos) {
        writeAll(saved[k], pending);
        pending.clear();
        return;
      }
      if (at > 0) {
        writeAll(saved[k], std::string_view(pending).substr(0, at));
        pending.erase(0, at);
      }
      const std::size_t nl = pending.find('\n');
      if (nl == std::string::npos && !at_end) return;  // wait for the end of the line
      const std::size_t len = nl == std::string::npos ? pending.size() : nl + 1;
      const std::string line = pending.substr(0, len);
      const std::string source = thirdPartySource(line);
      if (source.empty())
        writeAll(saved[k], line);
      else
        keep(line, source);
      pending.erase(0, len);
    }
  }

  void forward() {
    std::string pending[2];
    bool open[2] = {true, true};
    char buf[8192];
    while (open[0] || open[1]) {
      pollfd fds[2];
      for (int k = 0; k < 2; ++k) fds[k] = {open[k] ? pipe_read[k] : -1, POLLIN, 0};
      if (::poll(fds, 2, -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (int k = 0; k < 2; ++k) {
        if (!open[k] || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = ::read(pipe_read[k], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {  // every writer closed: the last scope ended
          take(k, pending[k], true);
          open[k] = false;
          continue;
        }
        pending[k].append(buf, std::size_t(n));
        take(k, pending[k], false);
      }
    }
  }

  bool start() {
    std::fflush(nullptr);
    std::cout.flush();
    int made[2][2] = {{-1, -1}, {-1, -1}};
    for (int k = 0; k < 2; ++k) {
      saved[k] = ::dup(k + 1);
      if (saved[k] < 0 || ::pipe(made[k]) != 0) {
        undo(made);
        return false;
      }
    }
    for (int k = 0; k < 2; ++k) {
      pipe_read[k] = made[k][0];
      ::dup2(made[k][1], k + 1);
      ::close(made[k][1]);
    }
    forwarder = std::thread([this] { forward(); });
    return true;
  }

  void undo(int made[2][2]) {
    for (int k = 0; k < 2; ++k) {
      for (int e = 0; e < 2; ++e)
        if (made[k][e] >= 0) ::close(made[k][e]);
      if (saved[k] >= 0) ::close(saved[k]);
      saved[k] = -1;
    }
  }

  void stop() {
    std::cout.flush();
    std::fflush(nullptr);  // what stdio still buffers goes through the filter too
    for (int k = 0; k < 2; ++k) ::dup2(saved[k], k + 1);  // closes the pipes' write ends
    forwarder.join();
    for (int k = 0; k < 2; ++k) {
      ::close(pipe_read[k]);
      ::close(saved[k]);
      pipe_read[k] = saved[k] = -1;
    }
  }
};

State& state() {
  static State* s = new State;  // never destroyed: scopes may end during static destruction
  return *s;
}

}  // namespace

std::string thirdPartySource(const std::string& text) {
  const std::string_view line = stripEnd(text);
  for (const Known& k : kKnown) {
    if (!line.starts_with(k.start)) continue;
    // OctoMap's first half names what it writes; any other "Writing ..." line is not its.
    if (k.start == "Writing " && line.find(" nodes to output stream") == std::string_view::npos)
      continue;
    return std::string(k.source);
  }
  return {};
}

ThirdPartyOutputScope::ThirdPartyOutputScope() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  if (s.scopes == 0 && !s.start()) return;  // no descriptors left: output stays as it is
  ++s.scopes;
  active_ = true;
}

ThirdPartyOutputScope::~ThirdPartyOutputScope() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  if (!active_) return;
  if (--s.scopes == 0) s.stop();
}

ThirdPartyLogScope::ThirdPartyLogScope(std::filesystem::path file) {
  State& s = state();
  std::lock_guard lock(s.log_mutex);
  previous_ = std::move(s.log_file);
  s.log_file = std::move(file);
}

ThirdPartyLogScope::~ThirdPartyLogScope() {
  State& s = state();
  std::lock_guard lock(s.log_mutex);
  s.log_file = std::move(previous_);
}

std::size_t thirdPartyLinesCaught() { return state().caught.load(); }

}  // namespace wl
