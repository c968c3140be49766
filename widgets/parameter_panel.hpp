#pragma once
// The reconstruction parameters as a form generated from wl's one parameter table
// (core/pipeline/parameter_table.hpp, docs/architecture.md "Parameters"): one section per
// stage (QGroupBox "stage_<stage>", titled with wl::stageLabel), the seed paper's own
// parameters first and the expert ones (ParamSpec::advanced) under a collapsible Advanced
// part (QToolButton "advanced_<stage>"). Each row is the translated label with its unit
// (QLabel "label_<key>", bold while the value differs from the default), the editor (spin
// box with the unit as suffix, the row's range and step; check box; combo box; three spin
// boxes for a Vec3; a line edit for a list) and a reset button ("reset_<key>", shown while
// the value differs from the default); the key, flag, range, default and help are the
// tool tip. A filter field ("parameterFilter") keeps the rows whose label, key or help
// holds every word typed; "resetAllParameters" resets every changed value. Nothing here
// lists parameters.
//
// Every user edit goes through the QUndoStack given at construction as a typed command
// carrying the old and new value of one key; consecutive edits of the same key merge,
// so a spin-box drag or wheel scroll is one undo step (docs/architecture.md habit 10). A
// reset is its own step (never merged into the edit before it); Reset all is one step.
#include <QHash>
#include <QString>
#include <QWidget>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/pipeline/parameter_set.hpp"

class QColor;
class QLabel;
class QLineEdit;
class QPushButton;
class QToolButton;
class QUndoStack;

namespace wl::widgets {

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  // stack: where edits are pushed (the document's); must outlive the panel.
  explicit ParameterPanel(QUndoStack* stack, QWidget* parent = nullptr);
  ~ParameterPanel() override;

  const ParameterSet& parameters() const { return params_; }
  // Replaces every value without an undo step (opening a project); editors follow.
  void setParameters(const ParameterSet& params);

  // An undoable, validated edit of one key (what the editors call). Returns false and
  // leaves everything unchanged when the value is invalid (the editor is reset).
  bool edit(const std::string& key, const nlohmann::json& value);
  // The values this input gives the keys the user leaves unset (effectiveParameters of an
  // empty set: a mission's sonar extrinsics), so that the editors show what a run will use
  // and "modified" and "reset" mean against it; keys it leaves at the table's default
  // keep that. Without an undo step; editors follow.
  void setInputDefaults(const ParameterSet& input_defaults);
  // The value a key has when unset: the input's, else the table's default.
  const nlohmann::json& defaultOf(const std::string& key) const;
  // The value shown and run: the one set, else defaultOf(key).
  const nlohmann::json& shownValue(const std::string& key) const;
  // Whether the key's shown value differs from defaultOf(key).
  bool isModified(const std::string& key) const;
  // Back to the default, as if never set (an undoable step; nothing when not modified).
  void resetToDefault(const std::string& key);
  // Every modified key back to its default, one undoable step.
  void resetAllToDefaults();

  // The editor widget of a key (QDoubleSpinBox, QSpinBox, QCheckBox, QComboBox, a
  // QWidget holding three QDoubleSpinBoxes, or a QLineEdit); nullptr for unknown keys.
  // Its objectName is the key.
  QWidget* editor(const std::string& key) const;
  // Keys shown (all rows of the table, in table order).
  QStringList keys() const;
  // The section (QGroupBox) of a table stage; nullptr when no row names it.
  QWidget* stageSection(const std::string& stage) const;
  // The status line under a section's title (QLabel "stageStatus_<stage>": up to date,
  // stale and why, running), drawn in `colour`; an empty text hides it.
  void setStageStatus(const std::string& stage, const QString& text, const QColor& colour,
                      const QString& tool_tip = QString());

 signals:
  // A value changed (edit, undo, redo or setParameters); key "" after setParameters.
  void parameterChanged(const QString& key);

 private:
  struct Row;
  struct Section;
  void build();
  void buildSection(const std::string& stage, QWidget* content);
  QWidget* makeEditor(const ParamSpec& spec);
  // Applies a value (from a command's redo/undo): no validation, no undo step.
  // nullopt: back to the default (ParameterSet::reset).
  void apply(const std::string& key, const std::optional<nlohmann::json>& value);
  void syncEditor(const std::string& key);
  // The value of key as a command remembers it: nullopt while never set.
  std::optional<nlohmann::json> storedValue(const std::string& key) const;
  // The value a remembered one stands for (nullopt: the default).
  nlohmann::json valueOf(const std::string& key, const std::optional<nlohmann::json>& stored) const;
  void push(const std::string& key, std::optional<nlohmann::json> value, bool mergeable);
  void applyFilter();
  void syncRow(Row& row);
  void syncSection(Section& section);

  QUndoStack* stack_;
  ParameterSet params_;
  std::map<std::string, nlohmann::json> input_defaults_;  // only keys off the table default
  QHash<QString, QWidget*> editors_;
  QLineEdit* filter_ = nullptr;
  QPushButton* reset_all_ = nullptr;
  std::map<std::string, std::unique_ptr<Row>> rows_;  // by key
  std::vector<std::unique_ptr<Section>> sections_;    // in display order
  friend class ParameterCommand;
};

}  // namespace wl::widgets
