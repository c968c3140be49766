#pragma once
// The reconstruction parameters as a form generated from wl's one parameter table
// (core/pipeline/parameter_table.hpp, docs/architecture.md "Parameters"): one editor per row
// (spin box with the unit as suffix, the row's range and step; check box; combo box;
// three spin boxes for a Vec3; a line edit for a list), its help text as tool tip, the
// rows grouped by their table group. Nothing here lists parameters.
//
// Every user edit goes through the QUndoStack given at construction as a typed command
// carrying the old and new value of one key; consecutive edits of the same key merge,
// so a spin-box drag or wheel scroll is one undo step (docs/architecture.md habit 10).
#include <QHash>
#include <QString>
#include <QWidget>
#include <nlohmann/json.hpp>

#include "core/pipeline/parameter_set.hpp"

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

  // The editor widget of a key (QDoubleSpinBox, QSpinBox, QCheckBox, QComboBox, a
  // QWidget holding three QDoubleSpinBoxes, or a QLineEdit); nullptr for unknown keys.
  // Its objectName is the key.
  QWidget* editor(const std::string& key) const;
  // Keys shown (all rows of the table, in table order).
  QStringList keys() const;

 signals:
  // A value changed (edit, undo, redo or setParameters); key "" after setParameters.
  void parameterChanged(const QString& key);

 private:
  void build();
  QWidget* makeEditor(const ParamSpec& spec);
  // Applies a value (from a command's redo/undo): no validation, no undo step.
  void apply(const std::string& key, const nlohmann::json& value);
  void syncEditor(const std::string& key);

  QUndoStack* stack_;
  ParameterSet params_;
  QHash<QString, QWidget*> editors_;
  friend class ParameterCommand;
};

}  // namespace wl::widgets
