#include "app/gui/session_lock.hpp"

#include <unistd.h>

#include <QStandardPaths>
#include <algorithm>
#include <atomic>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/io/json_file.hpp"

namespace wl::gui {
namespace {

namespace fs = std::filesystem;

// The markers this process holds: another window's marker of this process is not stale.
std::mutex g_mutex;
std::set<fs::path> g_live;

bool processAlive(long pid) { return pid > 0 && fs::exists("/proc/" + std::to_string(pid)); }

}  // namespace

fs::path SessionLock::folder() {
  return fs::path(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
         "sessions";
}

SessionLock::SessionLock() {
  static std::atomic<int> counter{0};
  std::error_code ec;
  fs::create_directories(folder(), ec);
  file_ = folder() / (std::to_string(::getpid()) + "-" + std::to_string(++counter) + ".json");
  {
    const std::lock_guard<std::mutex> lock(g_mutex);
    g_live.insert(file_);
  }
  write();
}

SessionLock::~SessionLock() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_live.erase(file_);
}

void SessionLock::update(const fs::path& project, const fs::path& autosave) {
  if (project == project_ && autosave == autosave_) return;
  project_ = project;
  autosave_ = autosave;
  write();
}

void SessionLock::write() {
  if (released_) return;
  try {
    writeJsonFile(file_, {{"pid", static_cast<long>(::getpid())},
                          {"project", project_.string()},
                          {"autosave", autosave_.string()}});
  } catch (const std::exception&) {
    // No marker (read-only home): the session runs, only its crash recovery is lost.
  }
}

void SessionLock::release() {
  std::error_code ec;
  fs::remove(file_, ec);
  released_ = true;
}

std::vector<StaleSession> SessionLock::stale() {
  std::vector<std::pair<fs::file_time_type, StaleSession>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder(), ec)) {
    if (e.path().extension() != ".json") continue;
    {
      const std::lock_guard<std::mutex> lock(g_mutex);
      if (g_live.count(e.path())) continue;
    }
    try {
      const nlohmann::json j = readJsonFile(e.path());
      const long pid = j.value("pid", 0L);
      if (pid != static_cast<long>(::getpid()) && processAlive(pid)) continue;  // still running
      StaleSession s;
      s.lock_file = e.path();
      s.project = j.value("project", std::string());
      s.autosave = j.value("autosave", std::string());
      found.emplace_back(fs::last_write_time(e.path(), ec), s);
    } catch (const std::exception&) {
      // A marker cut short by the crash itself: nothing to offer.
      fs::remove(e.path(), ec);
    }
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<StaleSession> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

}  // namespace wl::gui
