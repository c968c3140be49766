#include "app/gui/project_document.hpp"

#include <algorithm>

#include "app/gui/change_value_command.hpp"
#include "app/gui/measurements.hpp"
#include "app/gui/project_view.hpp"

namespace wl::gui {

ProjectDocument::ProjectDocument(QObject* parent)
    : QObject(parent), measurements_(new MeasurementModel(&undo_, this)) {
  measurements_->setObjectName(QStringLiteral("measurementModel"));
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(forced_modified_ || !clean); });
}

ProjectDocument::~ProjectDocument() {
  // The stack's destructor reports it clean; the members that signal reads are gone by then.
  disconnect(&undo_, nullptr, this, nullptr);
}

void ProjectDocument::open(const std::filesystem::path& input, int first_scan) {
  ScanSequence seq = ScanSequence::open(input);  // throws before anything changes
  Project project = newProject(input, ParameterSet{});
  sequence_ = std::move(seq);
  input_ = input;
  project_ = std::move(project);
  file_.clear();
  forced_modified_ = false;
  view_.current_scan =
      sequence_->empty() ? 0 : std::clamp(first_scan, 0, static_cast<int>(sequence_->size()) - 1);
  undo_.clear();
  measurements_->setFromJson(project_.measurements);
  emit inputChanged();
  emit projectFileChanged();
  emit modifiedChanged(false);
  emit currentScanChanged(view_.current_scan);
  emit viewChanged();
}

void ProjectDocument::openProject(const Project& project, const std::filesystem::path& file) {
  ScanSequence seq = ScanSequence::open(project.input);  // throws before anything changes
  sequence_ = std::move(seq);
  input_ = project.input;
  project_ = project;
  file_ = file;
  view_ = viewFromProject(project.views.front());
  view_.current_scan = sequence_->empty() ? 0
                                          : std::clamp(view_.current_scan, 0,
                                                       static_cast<int>(sequence_->size()) - 1);
  forced_modified_ = false;
  undo_.clear();
  measurements_->setFromJson(project_.measurements);
  emit inputChanged();
  emit projectFileChanged();
  emit modifiedChanged(false);
  emit currentScanChanged(view_.current_scan);
  emit viewChanged();
}

void ProjectDocument::setProjectFile(const std::filesystem::path& file) {
  if (file == file_) return;
  file_ = file;
  emit projectFileChanged();
}

void ProjectDocument::markSaved() {
  const bool was = isModified();
  forced_modified_ = false;
  undo_.setClean();
  if (was) emit modifiedChanged(false);
}

void ProjectDocument::markModified() {
  forced_modified_ = true;
  emit modifiedChanged(true);
}

template <typename T>
void ProjectDocument::change(int id, const QString& text, T ViewParameters::*field, T value) {
  if (view_.*field == value) return;
  auto apply = [this, field](const T& v) {
    view_.*field = v;
    emit viewChanged();
  };
  undo_.push(new ChangeValueCommand<T>(static_cast<ValueId>(id), text, view_.*field, value, apply));
}

void ProjectDocument::setPointSize(double px) {
  change(static_cast<int>(ValueId::PointSize), tr("Change point size"),
         &ViewParameters::point_size_px, std::clamp(px, 1.0, 20.0));
}

void ProjectDocument::setColouring(widgets::CloudColouring c) {
  change(static_cast<int>(ValueId::Colouring), tr("Change colouring"), &ViewParameters::colouring,
         c);
}

void ProjectDocument::setColourMap(widgets::ColourMap m) {
  change(static_cast<int>(ValueId::ColourMap), tr("Change colour map"), &ViewParameters::colour_map,
         m);
}

void ProjectDocument::setAccumulate(bool on) {
  change(static_cast<int>(ValueId::Accumulate), on ? tr("Show all scans") : tr("Show current scan"),
         &ViewParameters::accumulate, on);
}

void ProjectDocument::setCurrentScan(int index) {
  // Navigation, not an edit: it does not go through the undo stack or modify the project.
  if (!sequence_ || sequence_->empty()) return;
  index = std::clamp(index, 0, static_cast<int>(sequence_->size()) - 1);
  if (index == view_.current_scan) return;
  view_.current_scan = index;
  emit currentScanChanged(index);
  emit viewChanged();
}

}  // namespace wl::gui
