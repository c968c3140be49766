#pragma once
// The open project: its input (a mission or scan folder), the view parameters, edited
// only through typed, mergeable commands on the document's QUndoStack (docs/architecture.md habit
// 10), the project file it was read from or saved to (none: untitled) and the parts of the
// project file the window does not edit itself (core/project/project_file.hpp: mode,
// extrinsic history, result folder). The measurements are its MeasurementModel, edited
// through undo commands on the same stack; the pipeline parameters live in the
// Reconstruct dock's parameter panel, on that stack too. The document is modified
// while the stack is away from its clean index, or after a restore or a migration until
// it is saved.
#include <QObject>
#include <QUndoStack>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/gui/view_parameters.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/project/project_file.hpp"

namespace wl::gui {

class MeasurementModel;

class ProjectDocument : public QObject {
  Q_OBJECT
 public:
  explicit ProjectDocument(QObject* parent = nullptr);
  ~ProjectDocument() override;

  // Opens a mission or scan folder (throws wl::InputError / wl::Error on bad input) as a
  // new, untitled project (wl::newProject: the mission's extrinsics recorded).
  // Clears the undo history: a new input is a new document.
  // first_scan is clamped to the scan range.
  void open(const std::filesystem::path& input, int first_scan = 0);
  // Opens a project's input (as open()) and takes its view and its other parts; `file`
  // is where it was read from (empty: untitled, e.g. a restored autosave of a new project).
  // The parameters are the panel's to apply.
  void openProject(const Project& project, const std::filesystem::path& file);

  // The project file (empty: untitled). Setting it does not save.
  const std::filesystem::path& projectFile() const { return file_; }
  void setProjectFile(const std::filesystem::path& file);
  // The project's parts the window does not edit (its parameters and views are stale
  // here: the window gathers those when it saves).
  const Project& project() const { return project_; }
  Project& project() { return project_; }
  // Saved: the undo stack's clean point, no forced modification.
  void markSaved();
  // Modified without an undo step (a restored autosave, a migrated file).
  void markModified();
  bool hasInput() const { return sequence_.has_value(); }
  const ScanSequence& sequence() const { return *sequence_; }
  const std::filesystem::path& inputPath() const { return input_; }
  std::size_t scanCount() const { return sequence_ ? sequence_->size() : 0; }

  const ViewParameters& view() const { return view_; }
  // The project's measurements (saved from here; project().measurements is what was read).
  MeasurementModel* measurements() const { return measurements_; }
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return forced_modified_ || !undo_.isClean(); }

  // Undoable edits. Consecutive edits of the same value merge into one step.
  void setPointSize(double px);
  void setColouring(widgets::CloudColouring c);
  void setColourMap(widgets::ColourMap m);
  void setAccumulate(bool on);
  // Navigation (not undoable, does not modify): clamped to the scan range.
  void setCurrentScan(int index);

 signals:
  void inputChanged();
  void projectFileChanged();
  void viewChanged();  // any view parameter
  void currentScanChanged(int index);
  void modifiedChanged(bool modified);

 private:
  template <typename T>
  void change(int id, const QString& text, T ViewParameters::*field, T value);

  std::filesystem::path input_;
  std::optional<ScanSequence> sequence_;
  ViewParameters view_;
  QUndoStack undo_;
  std::filesystem::path file_;
  Project project_;
  MeasurementModel* measurements_;
  bool forced_modified_ = false;
};

}  // namespace wl::gui
