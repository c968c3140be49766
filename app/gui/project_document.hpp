#pragma once
// The open project: its input (a mission or scan folder) and the view parameters, edited
// only through typed, mergeable commands on the document's QUndoStack (docs/architecture.md habit
// 10). The document is modified while the stack is away from its clean index. Results and pipeline
// parameters join here as the reconstruction issues land.
#include <QObject>
#include <QUndoStack>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/gui/view_parameters.hpp"
#include "core/io/scan_sequence.hpp"

namespace wl::gui {

class ProjectDocument : public QObject {
  Q_OBJECT
 public:
  explicit ProjectDocument(QObject* parent = nullptr);
  ~ProjectDocument() override;

  // Opens a mission or scan folder (throws wl::InputError / wl::Error on bad input).
  // Clears the undo history: a new input is a new document.
  // first_scan is clamped to the scan range.
  void open(const std::filesystem::path& input, int first_scan = 0);
  bool hasInput() const { return sequence_.has_value(); }
  const ScanSequence& sequence() const { return *sequence_; }
  const std::filesystem::path& inputPath() const { return input_; }
  std::size_t scanCount() const { return sequence_ ? sequence_->size() : 0; }

  const ViewParameters& view() const { return view_; }
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return !undo_.isClean(); }

  // Undoable edits. Consecutive edits of the same value merge into one step.
  void setPointSize(double px);
  void setColouring(widgets::CloudColouring c);
  void setColourMap(widgets::ColourMap m);
  void setAccumulate(bool on);
  // Navigation (not undoable, does not modify): clamped to the scan range.
  void setCurrentScan(int index);

 signals:
  void inputChanged();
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
};

}  // namespace wl::gui
