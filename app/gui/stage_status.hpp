#pragma once
// Whether each stage of the next reconstruction is up to date, stale (and which edit made
// it so) or running, shown in the parameter panel's stage sections. The truth is the
// pipeline's stage cache: Pipeline::plan computes the hashes the next run would have and
// whether OUT/.cache holds them, so "up to date" means exactly "Reconstruct re-uses it"
// and a stale stage is one Reconstruct runs again. Re-computed after every parameter edit
// (undo and redo included), target change and finished run; while a job runs, its
// progress names the running stage.
#include <QObject>
#include <QString>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/scan_sequence.hpp"
#include "core/pipeline/pipeline.hpp"

namespace wl::widgets {
class ParameterPanel;
}

namespace wl::gui {

class ReconstructJob;

enum class StageState {
  Unknown,    // no input, or it cannot be read
  NotRun,     // not in this folder's cache yet
  UpToDate,   // the shown result is made of it (the cache holds it)
  Cached,     // differs from the shown result, but the cache holds it: Reconstruct re-uses it
  Stale,      // Reconstruct runs it again
  Running,    // the job runs it now
  NotInMode,  // the run skips it (offline mode: sonar; mesher = none: mesh)
};

class StageStatus : public QObject {
  Q_OBJECT
 public:
  // Shows the states in panel's sections; follows job's progress. Both must outlive this.
  StageStatus(widgets::ParameterPanel* panel, ReconstructJob* job, QObject* parent = nullptr);
  ~StageStatus() override;

  // What the next run is: its input (opened here; empty: none), output folder and mode.
  void setTarget(const std::filesystem::path& input, const std::filesystem::path& out_dir,
                 ReconstructMode mode);

  StageState state(const std::string& stage) const;
  // The keys whose edits made the stage stale, in edit order (empty unless Stale or
  // Cached).
  std::vector<std::string> staleBecause(const std::string& stage) const;
  // The stages the next run runs (not cached), in pipeline order.
  std::vector<std::string> staleStages() const;
  // Whether the result shown differs from what Reconstruct would give now (a stage is
  // Stale, Cached or not run).
  bool outOfDate() const;

 signals:
  // The states changed (after an edit, a run, a target change); edited_key: the
  // parameter whose edit caused it, empty otherwise.
  void changed(const QString& edited_key);

 private:
  void refresh(const std::string& edited_key);
  void readShownResult();
  void show();
  // The labels of the edits that made the stage stale, joined: "Occupancy threshold".
  QString reasons(const std::string& stage) const;
  void onProgress(const QString& stage);

  widgets::ParameterPanel* panel_;
  ReconstructJob* job_;
  Pipeline pipeline_;
  std::filesystem::path input_, out_dir_;
  ReconstructMode mode_ = ReconstructMode::Offline;
  std::optional<ScanSequence> seq_;
  std::vector<StagePlan> plan_;
  std::map<std::string, std::string> shown_;  // stage -> hash, from OUT/report.json
  std::map<std::string, StageState> states_;
  std::map<std::string, std::vector<std::string>> because_;
  std::string running_;
};

}  // namespace wl::gui
