#pragma once
// The marker that tells the next start whether this process exited cleanly: a small JSON
// file per running window, <AppDataLocation>/sessions/<pid>-<n>.json, naming the process,
// the project file (empty: untitled) and its autosave file. A clean exit removes it; one
// left behind by a process that is gone is a crash, and its autosave is offered back
// (ProjectSession::offerRecovery).
#include <QString>
#include <filesystem>
#include <vector>

namespace wl::gui {

struct StaleSession {
  std::filesystem::path lock_file;
  std::filesystem::path project;   // empty: the project was untitled
  std::filesystem::path autosave;  // the autosave it wrote (may be missing)
};

class SessionLock {
 public:
  SessionLock();   // writes the marker
  ~SessionLock();  // leaves it: only release() (a clean exit) removes it
  SessionLock(const SessionLock&) = delete;
  SessionLock& operator=(const SessionLock&) = delete;

  // Records what this session would lose in a crash.
  void update(const std::filesystem::path& project, const std::filesystem::path& autosave);
  void release();  // clean exit: removes the marker
  const std::filesystem::path& file() const { return file_; }

  // Markers of sessions that did not exit cleanly: their process is gone (or it is this
  // process, which holds no such marker any more), oldest first.
  static std::vector<StaleSession> stale();
  // Where markers and untitled projects' autosaves live.
  static std::filesystem::path folder();

 private:
  void write();
  std::filesystem::path file_, project_, autosave_;
  bool released_ = false;
};

}  // namespace wl::gui
