#pragma once
// The Reconstruct dock's content: the parameter panel generated from the
// pipeline's parameter table, the Reconstruct action, a progress bar with the running
// stage, Cancel, and the last run's summary (which stages ran, which came from the
// cache). It owns the ReconstructJob and the StageStatus that marks each stage section of
// the panel up to date, stale or running; Auto-update re-runs the cheap stages after an
// edit. Results leave through resultReady().
#include <QString>
#include <QWidget>
#include <filesystem>
#include <memory>
#include <string>

#include "app/gui/reconstruct_job.hpp"

class QAction;
class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;
class QUndoStack;

namespace wl::widgets {
class ParameterPanel;
}

namespace wl::gui {

class StageStatus;

// The stages Auto-update runs by itself: seconds, never ICP or the fusion.
bool isCheapStage(const std::string& stage);

class ReconstructPanel : public QWidget {
  Q_OBJECT
 public:
  // stack: the document's undo stack (parameter edits are undoable).
  explicit ReconstructPanel(QUndoStack* stack, QWidget* parent = nullptr);
  ~ReconstructPanel() override;

  // What Reconstruct runs on. demo: the demo mission (results in demo::resultDir()).
  // An empty input disables the action.
  void setInput(const std::filesystem::path& input, bool demo = false);
  const std::filesystem::path& input() const { return input_; }
  // Where results go; empty: the job's default for the input.
  void setOutputDir(const std::filesystem::path& dir);
  // Where the next run writes: the folder set, else the job's default (the demo's result
  // folder for the demo, ReconstructJob::defaultOutputDir otherwise); empty without input.
  std::filesystem::path outputDir() const;
  // The mode Reconstruct runs (a project's; offline by default).
  void setMode(ReconstructMode mode);
  ReconstructMode mode() const { return mode_; }

  // Starts a run with the panel's parameters; false when one is running or no input.
  bool startReconstruction();
  void cancel();
  bool isRunning() const { return job_->isRunning(); }

  QAction* reconstructAction() const { return reconstruct_action_; }
  widgets::ParameterPanel* parameterPanel() const { return params_; }
  ReconstructJob* job() const { return job_; }
  QProgressBar* progressBar() const { return progress_; }
  QPushButton* reconstructButton() const { return run_button_; }
  QPushButton* cancelButton() const { return cancel_button_; }
  QLabel* statusLabel() const { return status_; }
  // Whether each stage is up to date, stale or running (shown in the parameter panel).
  StageStatus* stageStatus() const { return stages_; }
  // Auto-update: after an edit that leaves only cheap stages stale (occupancy export,
  // mesh), Reconstruct runs by itself (QSettings "reconstruct/autoUpdate").
  QCheckBox* autoUpdateBox() const { return auto_update_; }

 signals:
  void resultReady(std::shared_ptr<const wl::gui::ReconstructionResult> result);
  void runningChanged(bool running);
  // For the status bar: "Reconstructing: registration...", "Cancelled", errors.
  void statusMessage(const QString& text);

 private:
  void syncEnabled();
  void syncTarget();
  void onProgress(double fraction, const QString& stage, const QString& message);
  // After an edit: starts the auto-update timer when only cheap stages are stale.
  void maybeAutoUpdate();

  ReconstructJob* job_;
  widgets::ParameterPanel* params_;
  QAction* reconstruct_action_;
  QPushButton* run_button_;
  QPushButton* cancel_button_;
  QProgressBar* progress_;
  QLabel* status_;
  StageStatus* stages_;
  QCheckBox* auto_update_;
  QTimer* auto_timer_;
  bool auto_pending_ = false;  // the timer fired during a run: try again after it
  std::filesystem::path input_, out_dir_;
  bool demo_ = false;
  ReconstructMode mode_ = ReconstructMode::Offline;
};

}  // namespace wl::gui
