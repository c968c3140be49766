#include "widgets/parameter_panel.hpp"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFont>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/common/error.hpp"
#include "widgets/parameter_texts.hpp"

namespace wl::widgets {

// One undoable edit of one parameter: old and new value (nullopt: the default, never set),
// applied through the panel. Command id = 0x5000 + table row, so QUndoStack merges only
// edits of the same key; a reset has no id (-1) and never merges.
class ParameterCommand : public QUndoCommand {
 public:
  using Value = std::optional<nlohmann::json>;
  ParameterCommand(const QString& text, ParameterPanel* panel, int row, std::string key,
                   Value old_value, Value new_value, bool mergeable)
      : QUndoCommand(text),
        panel_(panel),
        row_(row),
        key_(std::move(key)),
        old_(std::move(old_value)),
        new_(std::move(new_value)),
        mergeable_(mergeable) {}
  void redo() override { panel_->apply(key_, new_); }
  void undo() override { panel_->apply(key_, old_); }
  int id() const override { return mergeable_ ? 0x5000 + row_ : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != id()) return false;
    new_ = static_cast<const ParameterCommand*>(other)->new_;
    if (new_ && *new_ == panel_->valueOf(key_, old_)) {  // dragged back to where it started
      panel_->apply(key_, old_);                         // and never set again, when it was not
      setObsolete(true);
    }
    return true;
  }

 private:
  ParameterPanel* panel_;
  int row_;
  std::string key_;
  Value old_, new_;
  bool mergeable_;
};

struct ParameterPanel::Section {
  std::string stage;
  QGroupBox* box = nullptr;
  QLabel* status = nullptr;
  QToolButton* advanced_toggle = nullptr;
  QWidget* advanced_rows = nullptr;
  std::vector<Row*> basic, advanced;
  // Group headings inside the Advanced part, with the rows under each.
  std::vector<std::pair<QLabel*, std::vector<Row*>>> headings;
};

struct ParameterPanel::Row {
  const ParamSpec* spec = nullptr;
  int index = 0;  // table row
  QLabel* label = nullptr;
  QWidget* editor = nullptr;
  QToolButton* reset = nullptr;
  bool matches = true;  // by the filter
};

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// Decimals a spin box needs to show the step, the minimum and the default exactly
// (up to 7: the smallest table value, icp_convergence_m's 1e-7 floor).
int decimalsFor(const ParamSpec& s) {
  auto digits = [](double v) {
    v = std::abs(v);
    if (v == 0) return 0;
    for (int d = 0; d <= 7; ++d) {
      const double scaled = v * std::pow(10.0, d);  // an integer (relatively) at enough digits
      if (std::round(scaled) >= 1 && std::abs(scaled - std::round(scaled)) < 1e-6 * scaled)
        return d;
    }
    return 7;
  };
  int d = std::max({2, digits(s.step), digits(s.min)});
  if (s.default_value.is_number()) d = std::max(d, digits(s.default_value.get<double>()));
  if (s.default_value.is_array())
    for (const auto& v : s.default_value) d = std::max(d, digits(v.get<double>()));
  return std::min(d, 7);
}

QString suffixFor(const ParamSpec& s) {
  return s.unit.empty() ? QString() : QStringLiteral(" ") + qs(s.unit);
}

QString labelText(const ParamSpec& s) {
  QString text = parameterText(s.label);
  if (!s.unit.empty()) text += QStringLiteral(" (%1)").arg(qs(s.unit));
  return text;
}

QString toolTipFor(const ParamSpec& s) {
  return QStringLiteral("<b>%1</b><br><code>%2</code> (%3), %4, %5 %6<br>%7")
      .arg(parameterText(s.label).toHtmlEscaped(), qs(s.key), qs(s.flag()),
           qs(paramRangeText(s)).toHtmlEscaped(),
           QCoreApplication::translate("wl::widgets::ParameterPanel", "default"),
           qs(s.default_value.dump()).toHtmlEscaped(), qs(s.help).toHtmlEscaped());
}

// Whether every word of the filter is in the row's label (translated or English), key,
// flag or help, ignoring case.
bool matchesFilter(const ParamSpec& s, const QStringList& words) {
  const QString text = parameterText(s.label) + QLatin1Char('\n') + qs(s.label) +
                       QLatin1Char('\n') + qs(s.key) + QLatin1Char('\n') + qs(s.flag()) +
                       QLatin1Char('\n') + qs(s.help);
  return std::all_of(words.begin(), words.end(),
                     [&](const QString& w) { return text.contains(w, Qt::CaseInsensitive); });
}

// Editors give up their size hint's width (a spin box's hint fits its whole range at
// every decimal), so the form fits the dock without a horizontal scroll bar.
void fitNarrowDock(QWidget* editor) {
  auto shrink = [](QWidget* w, int min_px) {
    QSizePolicy p = w->sizePolicy();
    p.setHorizontalPolicy(QSizePolicy::Ignored);
    w->setSizePolicy(p);
    w->setMinimumWidth(min_px);
  };
  if (qobject_cast<QCheckBox*>(editor)) return;
  const auto boxes = editor->findChildren<QDoubleSpinBox*>();
  if (boxes.isEmpty()) {
    shrink(editor, 72);
    return;
  }
  for (QDoubleSpinBox* b : boxes) shrink(b, 50);  // a Vec3's three boxes
  shrink(editor, 3 * 50);
}

void setBold(QLabel* label, bool bold) {
  QFont f = label->font();
  if (f.bold() == bold) return;
  f.setBold(bold);
  label->setFont(f);
}

QDoubleSpinBox* makeDoubleSpin(const ParamSpec& s, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setDecimals(decimalsFor(s));
  box->setRange(s.min, s.max);
  box->setSingleStep(s.step > 0 ? s.step : 0.1);
  box->setSuffix(suffixFor(s));
  box->setKeyboardTracking(false);  // typing commits on Enter / focus out, arrows at once
  box->setAccelerated(true);
  return box;
}

std::string listText(const nlohmann::json& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i].get<double>();
  return o.str();
}

}  // namespace

ParameterPanel::ParameterPanel(QUndoStack* stack, QWidget* parent)
    : QWidget(parent), stack_(stack) {
  setObjectName(QStringLiteral("parameterPanel"));
  build();
}

ParameterPanel::~ParameterPanel() = default;

void ParameterPanel::build() {
  filter_ = new QLineEdit(this);
  filter_->setObjectName(QStringLiteral("parameterFilter"));
  filter_->setPlaceholderText(tr("Find a parameter (name, key or help)"));
  filter_->setClearButtonEnabled(true);
  filter_->setToolTip(
      tr("Shows the parameters whose name, key or help text holds every "
         "word typed; Advanced parts open to show their matches"));
  reset_all_ = new QPushButton(tr("Reset all"), this);
  reset_all_->setObjectName(QStringLiteral("resetAllParameters"));
  reset_all_->setToolTip(tr("Every changed parameter back to its default (one undo step)"));
  connect(filter_, &QLineEdit::textChanged, this, [this] { applyFilter(); });
  connect(reset_all_, &QPushButton::clicked, this, [this] { resetAllToDefaults(); });

  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  const auto& table = parameterTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    auto row = std::make_unique<Row>();
    row->spec = &table[i];
    row->index = static_cast<int>(i);
    rows_[table[i].key] = std::move(row);
  }
  for (const std::string& stage : parameterStages()) buildSection(stage, content);
  column->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(content);
  auto* top = new QHBoxLayout;
  top->addWidget(filter_, 1);
  top->addWidget(reset_all_);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addLayout(top);
  outer->addWidget(scroll, 1);
  for (auto& [key, row] : rows_) syncRow(*row);
  applyFilter();
}

void ParameterPanel::buildSection(const std::string& stage, QWidget* content) {
  auto section = std::make_unique<Section>();
  section->stage = stage;
  for (const ParamSpec& s : parameterTable())
    if (s.stage == stage)
      (s.advanced ? section->advanced : section->basic).push_back(rows_[s.key].get());
  section->box = new QGroupBox(parameterText(stageLabel(stage)), content);
  section->box->setObjectName(qs("stage_" + stage));
  auto* layout = new QVBoxLayout(section->box);
  section->status = new QLabel(section->box);
  section->status->setObjectName(qs("stageStatus_" + stage));
  section->status->setWordWrap(true);
  section->status->hide();
  layout->addWidget(section->status);
  // One row: label, editor, reset button in a grid (the labels line up).
  auto addRow = [this](QGridLayout* grid, QWidget* parent, Row* row) {
    const ParamSpec& s = *row->spec;
    const int r = grid->rowCount();
    row->editor = makeEditor(s);
    row->editor->setParent(parent);
    row->editor->setObjectName(qs(s.key));
    row->editor->setToolTip(toolTipFor(s));
    editors_.insert(qs(s.key), row->editor);
    fitNarrowDock(row->editor);
    row->label = new QLabel(labelText(s), parent);
    row->label->setWordWrap(true);  // long labels take two lines in a narrow dock
    row->label->setObjectName(qs("label_" + s.key));
    row->label->setToolTip(row->editor->toolTip());
    row->label->setBuddy(row->editor);
    row->reset = new QToolButton(parent);
    row->reset->setObjectName(qs("reset_" + s.key));
    row->reset->setText(QStringLiteral("\u21ba"));  // anticlockwise open circle arrow
    row->reset->setToolTip(tr("Back to the default, %1").arg(qs(s.default_value.dump())));
    row->reset->setAutoRaise(true);
    QSizePolicy keep = row->reset->sizePolicy();
    keep.setRetainSizeWhenHidden(true);  // the editors do not jump when it shows
    row->reset->setSizePolicy(keep);
    const std::string key = s.key;
    connect(row->reset, &QToolButton::clicked, this, [this, key] { resetToDefault(key); });
    syncEditor(s.key);
    grid->addWidget(row->label, r, 0);
    grid->addWidget(row->editor, r, 1);
    grid->addWidget(row->reset, r, 2);
  };
  auto newGrid = [](QWidget* parent) {
    auto* grid = new QGridLayout(parent);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setColumnStretch(1, 1);
    return grid;
  };
  if (!section->basic.empty()) {
    auto* basic = new QWidget(section->box);
    QGridLayout* grid = newGrid(basic);
    for (Row* row : section->basic) addRow(grid, basic, row);
    layout->addWidget(basic);
  }
  if (!section->advanced.empty()) {
    section->advanced_toggle = new QToolButton(section->box);
    section->advanced_toggle->setObjectName(qs("advanced_" + stage));
    section->advanced_toggle->setCheckable(true);
    section->advanced_toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    section->advanced_toggle->setArrowType(Qt::RightArrow);
    section->advanced_toggle->setAutoRaise(true);
    section->advanced_toggle->setToolTip(tr("Show or hide the expert parameters of this stage"));
    section->advanced_rows = new QWidget(section->box);
    section->advanced_rows->setObjectName(qs("advancedRows_" + stage));
    QGridLayout* grid = newGrid(section->advanced_rows);
    // Group headings where the stage's rows span several table groups (registration:
    // Registration, Rejection, Merged map, Tracking).
    std::vector<std::string> groups;
    for (Row* row : section->advanced)
      if (std::find(groups.begin(), groups.end(), row->spec->group) == groups.end())
        groups.push_back(row->spec->group);
    for (Row* row : section->advanced) {
      if (groups.size() > 1 &&
          (section->headings.empty() ||
           row->spec->group != section->headings.back().second.front()->spec->group)) {
        auto* heading = new QLabel(
            QStringLiteral("<i>%1</i>").arg(parameterText(row->spec->group).toHtmlEscaped()),
            section->advanced_rows);
        grid->addWidget(heading, grid->rowCount(), 0, 1, 3);
        section->headings.push_back({heading, {}});
      }
      if (!section->headings.empty()) section->headings.back().second.push_back(row);
      addRow(grid, section->advanced_rows, row);
    }
    layout->addWidget(section->advanced_toggle);
    layout->addWidget(section->advanced_rows);
    Section* raw = section.get();
    connect(section->advanced_toggle, &QToolButton::toggled, this, [this, raw](bool open) {
      raw->advanced_toggle->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
      syncSection(*raw);
    });
  }
  content->layout()->addWidget(section->box);
  sections_.push_back(std::move(section));
}

QWidget* ParameterPanel::makeEditor(const ParamSpec& s) {
  const std::string key = s.key;
  switch (s.type) {
    case ParamType::Double: {
      auto* box = makeDoubleSpin(s, this);
      connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
              [this, key](double v) { edit(key, v); });
      return box;
    }
    case ParamType::Int: {
      auto* box = new QSpinBox(this);
      box->setRange(static_cast<int>(s.min), static_cast<int>(s.max));
      box->setSingleStep(std::max(1, static_cast<int>(s.step)));
      box->setSuffix(suffixFor(s));
      box->setKeyboardTracking(false);
      box->setAccelerated(true);
      connect(box, qOverload<int>(&QSpinBox::valueChanged), this,
              [this, key](int v) { edit(key, v); });
      return box;
    }
    case ParamType::Bool: {
      auto* box = new QCheckBox(this);
      connect(box, &QCheckBox::toggled, this, [this, key](bool v) { edit(key, v); });
      return box;
    }
    case ParamType::Choice: {
      auto* box = new QComboBox(this);
      for (const auto& c : s.choices) box->addItem(qs(c), qs(c));
      connect(box, qOverload<int>(&QComboBox::activated), this,
              [this, key, box](int i) { edit(key, box->itemData(i).toString().toStdString()); });
      return box;
    }
    case ParamType::Vec3: {
      auto* holder = new QWidget(this);
      auto* row = new QHBoxLayout(holder);
      row->setContentsMargins(0, 0, 0, 0);
      for (int i = 0; i < 3; ++i) {
        auto* box = makeDoubleSpin(s, holder);
        box->setObjectName(qs(key + "_" + std::to_string(i)));
        row->addWidget(box);
        connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                [this, key, i](double v) {
                  nlohmann::json value = shownValue(key);  // the other two as shown
                  value[static_cast<std::size_t>(i)] = v;
                  edit(key, value);
                });
      }
      return holder;
    }
    case ParamType::DoubleList: {
      auto* line = new QLineEdit(this);
      line->setPlaceholderText(tr("comma-separated values") + suffixFor(s));
      connect(line, &QLineEdit::editingFinished, this, [this, key, line] {
        nlohmann::json list = nlohmann::json::array();
        bool ok = true;
        for (const QString& part : line->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
          const double v = part.trimmed().toDouble(&ok);
          if (!ok) break;
          list.push_back(v);
        }
        if (!ok || !edit(key, list)) syncEditor(key);
      });
      return line;
    }
    case ParamType::String: {
      auto* line = new QLineEdit(this);
      connect(line, &QLineEdit::editingFinished, this, [this, key, line] {
        if (!edit(key, line->text().trimmed().toStdString())) syncEditor(key);
      });
      return line;
    }
  }
  return new QWidget(this);
}

bool ParameterPanel::edit(const std::string& key, const nlohmann::json& value) {
  const ParamSpec* spec = findParameterSpec(key);
  if (!spec) return false;
  nlohmann::json normalised;
  try {
    normalised = validateParameter(*spec, value);
  } catch (const Error&) {
    syncEditor(key);  // show the value that stays
    return false;
  }
  if (normalised == shownValue(key)) return true;
  push(key, normalised, /*mergeable=*/true);
  return true;
}

void ParameterPanel::setInputDefaults(const ParameterSet& input_defaults) {
  input_defaults_.clear();
  for (const ParamSpec& s : parameterTable())
    if (input_defaults.value(s.key) != s.default_value)
      input_defaults_[s.key] = input_defaults.value(s.key);
  for (const ParamSpec& s : parameterTable()) syncEditor(s.key);
  for (auto& [key, row] : rows_) syncRow(*row);
  emit parameterChanged(QString());
}

const nlohmann::json& ParameterPanel::defaultOf(const std::string& key) const {
  if (auto it = input_defaults_.find(key); it != input_defaults_.end()) return it->second;
  return parameterSpec(key).default_value;
}

const nlohmann::json& ParameterPanel::shownValue(const std::string& key) const {
  return params_.isSet(key) ? params_.value(key) : defaultOf(key);
}

bool ParameterPanel::isModified(const std::string& key) const {
  return findParameterSpec(key) && shownValue(key) != defaultOf(key);
}

void ParameterPanel::resetToDefault(const std::string& key) {
  if (isModified(key)) push(key, std::nullopt, /*mergeable=*/false);
}

void ParameterPanel::resetAllToDefaults() {
  std::vector<std::string> keys;
  for (const ParamSpec& s : parameterTable())
    if (isModified(s.key)) keys.push_back(s.key);
  if (keys.empty()) return;
  stack_->beginMacro(tr("Reset all parameters"));
  for (const std::string& key : keys) push(key, std::nullopt, /*mergeable=*/false);
  stack_->endMacro();
}

nlohmann::json ParameterPanel::valueOf(const std::string& key,
                                       const std::optional<nlohmann::json>& stored) const {
  return stored ? *stored : defaultOf(key);
}

std::optional<nlohmann::json> ParameterPanel::storedValue(const std::string& key) const {
  if (!params_.isSet(key)) return std::nullopt;
  return params_.value(key);
}

void ParameterPanel::push(const std::string& key, std::optional<nlohmann::json> value,
                          bool mergeable) {
  const Row& row = *rows_.at(key);
  const QString label = parameterText(row.spec->label);
  const QString text = value ? tr("Change %1").arg(label) : tr("Reset %1").arg(label);
  stack_->push(new ParameterCommand(text, this, row.index, key, storedValue(key), std::move(value),
                                    mergeable));
}

void ParameterPanel::apply(const std::string& key, const std::optional<nlohmann::json>& value) {
  if (value)
    params_.set(key, *value);
  else
    params_.reset(key);
  syncEditor(key);
  syncRow(*rows_.at(key));
  emit parameterChanged(qs(key));
}

void ParameterPanel::setParameters(const ParameterSet& params) {
  params_ = params;
  for (const ParamSpec& s : parameterTable()) syncEditor(s.key);
  for (auto& [key, row] : rows_) syncRow(*row);
  emit parameterChanged(QString());
}

void ParameterPanel::syncRow(Row& row) {
  const bool modified = isModified(row.spec->key);
  if (row.label) {
    setBold(row.label, modified);
    row.label->setVisible(row.matches);
    row.editor->setVisible(row.matches);
    row.reset->setVisible(row.matches && modified);
    row.reset->setToolTip(tr("Back to the default, %1").arg(qs(defaultOf(row.spec->key).dump())));
  }
  reset_all_->setEnabled(std::any_of(rows_.begin(), rows_.end(),
                                     [this](const auto& r) { return isModified(r.first); }));
}

void ParameterPanel::applyFilter() {
  const QStringList words = filter_->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
  for (auto& [key, row] : rows_) {
    row->matches = matchesFilter(*row->spec, words);
    syncRow(*row);
  }
  for (auto& section : sections_) syncSection(*section);
}

void ParameterPanel::syncSection(Section& section) {
  const bool filtering = !filter_->text().trimmed().isEmpty();
  auto matching = [](const std::vector<Row*>& rows) {
    return std::count_if(rows.begin(), rows.end(), [](const Row* r) { return r->matches; });
  };
  const auto basic = matching(section.basic), advanced = matching(section.advanced);
  section.box->setVisible(basic + advanced > 0);
  if (!section.advanced_toggle) return;
  section.advanced_toggle->setVisible(advanced > 0);
  section.advanced_toggle->setText(
      filtering ? tr("Advanced (%1 of %2)").arg(advanced).arg(section.advanced.size())
                : tr("Advanced (%1)").arg(section.advanced.size()));
  // While filtering, the matches show without opening the part by hand.
  section.advanced_rows->setVisible(advanced > 0 &&
                                    (section.advanced_toggle->isChecked() || filtering));
  for (auto& [heading, rows] : section.headings) heading->setVisible(matching(rows) > 0);
}

void ParameterPanel::syncEditor(const std::string& key) {
  QWidget* w = editor(key);
  if (!w) return;
  const nlohmann::json& v = shownValue(key);
  if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) {
    const QSignalBlocker block(d);
    d->setValue(v.get<double>());
  } else if (auto* i = qobject_cast<QSpinBox*>(w)) {
    const QSignalBlocker block(i);
    i->setValue(v.get<int>());
  } else if (auto* c = qobject_cast<QCheckBox*>(w)) {
    const QSignalBlocker block(c);
    c->setChecked(v.get<bool>());
  } else if (auto* b = qobject_cast<QComboBox*>(w)) {
    const QSignalBlocker block(b);
    b->setCurrentIndex(b->findData(qs(v.get<std::string>())));
  } else if (auto* l = qobject_cast<QLineEdit*>(w)) {
    l->setText(qs(v.is_string() ? v.get<std::string>() : listText(v)));
  } else {
    const auto boxes = w->findChildren<QDoubleSpinBox*>();
    for (int k = 0; k < boxes.size() && k < 3; ++k) {
      const QSignalBlocker block(boxes[k]);
      boxes[k]->setValue(v[static_cast<std::size_t>(k)].get<double>());
    }
  }
}

QWidget* ParameterPanel::editor(const std::string& key) const {
  return editors_.value(qs(key), nullptr);
}

QWidget* ParameterPanel::stageSection(const std::string& stage) const {
  for (const auto& section : sections_)
    if (section->stage == stage) return section->box;
  return nullptr;
}

void ParameterPanel::setStageStatus(const std::string& stage, const QString& text,
                                    const QColor& colour, const QString& tool_tip) {
  for (const auto& section : sections_) {
    if (section->stage != stage) continue;
    section->status->setText(text);
    section->status->setToolTip(tool_tip);
    QPalette pal = section->status->palette();
    pal.setColor(QPalette::WindowText, colour);
    section->status->setPalette(pal);
    section->status->setVisible(!text.isEmpty());
  }
}

QStringList ParameterPanel::keys() const {
  QStringList out;
  for (const ParamSpec& s : parameterTable()) out << qs(s.key);
  return out;
}

}  // namespace wl::widgets
