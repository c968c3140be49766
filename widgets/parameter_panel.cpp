#include "widgets/parameter_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/common/error.hpp"

namespace wl::widgets {

// One undoable edit of one parameter: old and new value, applied through the panel.
// Command id = 0x5000 + table row, so QUndoStack merges only edits of the same key.
class ParameterCommand : public QUndoCommand {
 public:
  ParameterCommand(ParameterPanel* panel, int row, std::string key, nlohmann::json old_value,
                   nlohmann::json new_value)
      : QUndoCommand(QCoreApplication::translate("wl::widgets::ParameterPanel", "Change %1")
                         .arg(QString::fromStdString(key))),
        panel_(panel),
        row_(row),
        key_(std::move(key)),
        old_(std::move(old_value)),
        new_(std::move(new_value)) {}
  void redo() override { panel_->apply(key_, new_); }
  void undo() override { panel_->apply(key_, old_); }
  int id() const override { return 0x5000 + row_; }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != id()) return false;
    new_ = static_cast<const ParameterCommand*>(other)->new_;
    if (new_ == old_) setObsolete(true);  // dragged back to where it started
    return true;
  }

 private:
  ParameterPanel* panel_;
  int row_;
  std::string key_;
  nlohmann::json old_, new_;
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

QString toolTipFor(const ParamSpec& s) {
  return QStringLiteral("<b>%1</b> (%2, %3)<br>%4")
      .arg(qs(s.key), qs(s.flag()), qs(paramRangeText(s)).toHtmlEscaped(),
           qs(s.help).toHtmlEscaped());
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
  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  std::map<std::string, QFormLayout*> forms;
  for (const ParamSpec& s : parameterTable()) {
    QFormLayout*& form = forms[s.group];
    if (!form) {
      auto* box =
          new QGroupBox(QCoreApplication::translate("wl::params", s.group.c_str()), content);
      box->setObjectName(qs("group_" + s.group));
      form = new QFormLayout(box);
      form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
      column->addWidget(box);
    }
    QWidget* editor = makeEditor(s);
    editor->setObjectName(qs(s.key));
    editor->setToolTip(toolTipFor(s));
    editors_.insert(qs(s.key), editor);
    auto* label = new QLabel(qs(s.key) + QLatin1Char(':'), form->parentWidget());
    label->setToolTip(editor->toolTip());
    label->setBuddy(editor);
    form->addRow(label, editor);
    syncEditor(s.key);
  }
  column->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(content);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);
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
                  nlohmann::json value = params_.value(key);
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
  const auto& table = parameterTable();
  const auto it =
      std::find_if(table.begin(), table.end(), [&](const ParamSpec& s) { return s.key == key; });
  if (it == table.end()) return false;
  nlohmann::json normalised;
  try {
    normalised = validateParameter(*it, value);
  } catch (const Error&) {
    syncEditor(key);  // show the value that stays
    return false;
  }
  const nlohmann::json old = params_.value(key);
  if (normalised == old) return true;
  stack_->push(
      new ParameterCommand(this, static_cast<int>(it - table.begin()), key, old, normalised));
  return true;
}

void ParameterPanel::apply(const std::string& key, const nlohmann::json& value) {
  params_.set(key, value);
  syncEditor(key);
  emit parameterChanged(qs(key));
}

void ParameterPanel::setParameters(const ParameterSet& params) {
  params_ = params;
  for (const ParamSpec& s : parameterTable()) syncEditor(s.key);
  emit parameterChanged(QString());
}

void ParameterPanel::syncEditor(const std::string& key) {
  QWidget* w = editor(key);
  if (!w) return;
  const nlohmann::json& v = params_.value(key);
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

QStringList ParameterPanel::keys() const {
  QStringList out;
  for (const ParamSpec& s : parameterTable()) out << qs(s.key);
  return out;
}

}  // namespace wl::widgets
