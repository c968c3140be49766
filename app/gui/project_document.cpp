#include "app/gui/project_document.hpp"

#include <algorithm>

#include "app/gui/change_value_command.hpp"

namespace wl::gui {

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

ProjectDocument::~ProjectDocument() = default;

void ProjectDocument::open(const std::filesystem::path& input, int first_scan) {
  ScanSequence seq = ScanSequence::open(input);  // throws before anything changes
  sequence_ = std::move(seq);
  input_ = input;
  view_.current_scan =
      sequence_->empty() ? 0 : std::clamp(first_scan, 0, static_cast<int>(sequence_->size()) - 1);
  undo_.clear();
  emit inputChanged();
  emit currentScanChanged(view_.current_scan);
  emit viewChanged();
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
