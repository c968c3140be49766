#pragma once
// The Extrinsics dock (docs/user-guide.md "Tuning the sonar extrinsics"): the
// sonar-to-LiDAR translation x, y, z (m), roll, pitch, yaw (degrees) and the sonar clock
// offset (s), each a slider and a spin box. While one moves, the combined result's sonar
// detections are placed again with the values (core/pipeline/extrinsics_tuning.hpp),
// the "Sonar (tuning)" layer moves in place and the consistency score with its parts
// (median residual, matched points) follows. Slider events are coalesced: a
// re-projection runs once per pass of the event loop with the latest values, never
// queued.
//
// Two sets, A and B: "Store as B" copies the set shown into B, "Show B" / "Show A" flips
// between them (the sliders edit the set shown), and the score of each is shown. Every
// change is an undo step on the document's stack (a slider drag or a spin-box edit is one
// step; undo restores the values and the view). Apply writes the set shown into the
// pipeline parameters (sonar_to_lidar_translation_m, sonar_to_lidar_rpy_deg,
// sonar_clock_offset_s) and records it in the project's extrinsics history as "hand",
// one undo step; the sonar stage then shows stale.
//
// "Refine automatically" runs the calibration (RefineJob: `waterline-cli calibrate`'s fit)
// in the background from the set shown, with progress and Cancel, and shows each value
// with its sigma and the directions the data could not constrain; "Apply refined" moves
// the set shown to the fit and applies it, recorded as "refined".
//
// The dock is enabled for a result with a sonar stage whose cache holds the detections
// and the trajectory; otherwise its status line says why.
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/pipeline/extrinsics_tuning.hpp"
#include "core/sonar/calibration.hpp"

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTimer;
class QUndoStack;

namespace wl::widgets {
class ParameterPanel;
}

namespace wl::gui {

class ProjectDocument;
class RefineJob;
class ReconstructionLayers;
struct ReconstructionResult;

// What the tuning commands remember: both sets and which is shown.
struct TuningState {
  std::array<sonar::Extrinsics, 2> sets;  // A, B
  bool has_b = false;
  int shown = 0;  // 0: A, 1: B
};

class ExtrinsicsPanel : public QWidget {
  Q_OBJECT
 public:
  // The seven values in slider order: x, y, z, roll, pitch, yaw, clock offset.
  static constexpr int kValues = 7;

  ExtrinsicsPanel(QUndoStack* stack, widgets::ParameterPanel* parameters, ProjectDocument* doc,
                  ReconstructionLayers* layers, QWidget* parent = nullptr);
  ~ExtrinsicsPanel() override;

  // Tunes this result (the Layers dock's): loads its sonar cache, or says why it cannot.
  void setResult(const std::shared_ptr<const ReconstructionResult>& result);
  bool isTuning() const { return tuning_ != nullptr; }
  // Why the dock is disabled (empty while tuning).
  QString reason() const;

  // The set shown and its score (the last re-projection).
  const sonar::Extrinsics& extrinsics() const { return state_.sets[state_.shown]; }
  const TuningState& state() const { return state_; }
  std::optional<TuningScore> score(int set) const { return scores_[set]; }
  // One value (index as kValues) of the set shown, as an undoable edit; merge: part of
  // the edit in progress (a drag), else a step of its own.
  void setValue(int index, double value, bool merge = false);
  // Re-projects now when an update is pending (the coalescing timer's work, for callers
  // that cannot wait for the event loop).
  void flush();

  // Apply, Store as B, Show A/B, Refine, Apply refined: the buttons' actions.
  void apply();
  bool refine();  // false when no result is tuned or a refinement runs
  void applyRefined();
  RefineJob* refineJob() const { return refine_job_; }
  // The last refinement's fit (nullopt: none since the result was opened).
  const std::optional<sonar::CalibrationResult>& refined() const { return refined_; }
  void storeAsB();
  void toggleAB();

  // The commands' way back in: sets the state and schedules the re-projection.
  void applyState(const TuningState& s);

 signals:
  // After each re-projection: the layer moved and the score labels changed.
  void reprojected();

 private:
  void build();
  void syncWidgets();
  void scheduleUpdate();
  void reproject();
  void showScores();
  void setEnabledTuning(bool on);
  sonar::Extrinsics currentParameters() const;
  double valueOf(const sonar::Extrinsics& e, int index) const;
  void setValueOf(sonar::Extrinsics& e, int index, double v) const;
  void recentre(int index);
  // Apply and Apply refined: the parameters and a history record `how`, one undo step
  // (with the move of the set shown to e when it differs).
  void applyValues(const sonar::Extrinsics& e, const std::string& how, const QString& text);
  void showRefined(const sonar::CalibrationResult& r);

  QUndoStack* stack_;
  widgets::ParameterPanel* parameters_;
  ProjectDocument* doc_;
  ReconstructionLayers* layers_;
  std::unique_ptr<ExtrinsicsTuning> tuning_;
  QString reason_;
  TuningState state_;
  std::array<std::optional<TuningScore>, 2> scores_;
  std::array<std::optional<sonar::Extrinsics>, 2> scored_;  // what scores_ were computed for
  std::vector<Eigen::Vector3f> points_, scratch_;
  int drag_ = 0;                          // edits with the same number merge into one undo step
  std::array<double, kValues> centre_{};  // the value at each slider's middle
  std::array<QSlider*, kValues> sliders_{};
  std::array<QDoubleSpinBox*, kValues> spins_{};
  QLabel* status_ = nullptr;
  QLabel* score_ = nullptr;
  QLabel* ab_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* store_b_ = nullptr;
  QPushButton* toggle_ = nullptr;
  QPushButton* refine_ = nullptr;
  QPushButton* cancel_refine_ = nullptr;
  QPushButton* apply_refined_ = nullptr;
  QProgressBar* refine_progress_ = nullptr;
  QLabel* refine_result_ = nullptr;
  RefineJob* refine_job_ = nullptr;
  std::optional<sonar::CalibrationResult> refined_;
  QWidget* controls_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace wl::gui
