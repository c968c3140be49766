// The parameter panel is generated from wl's parameter table: one editor per row with the
// row's type, range, step, unit suffix and help tool tip; edits go through the undo stack
// as one merged step per drag; undo and redo restore the values and the editors. Rows show
// the table's labels (translatable: every one has a German entry), the seed paper's own
// parameters first and the expert ones under each stage's Advanced part; the filter field
// hides what does not match; a changed value is bold with a reset button, and resets (one
// by one or all) are undoable steps.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>
#include <set>

#include "core/pipeline/parameter_table.hpp"
#include "tests/common/test_support.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/parameter_texts.hpp"

using wl::ParamType;
using wl::widgets::ParameterPanel;

namespace {

template <class T>
T* find(const QWidget& root, const std::string& name) {
  T* w = root.findChild<T*>(QString::fromStdString(name));
  if (!w) qFatal("no widget named %s", name.c_str());
  return w;
}

bool shown(const ParameterPanel& panel, const std::string& key) {
  return panel.editor(key)->isVisibleTo(&panel);
}

}  // namespace

class TestParameterPanel : public QObject {
  Q_OBJECT
 private slots:
  void oneEditorPerRowWithTheTablesRangeStepUnitAndHelp() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    QCOMPARE(panel.keys().size(), static_cast<qsizetype>(wl::parameterTable().size()));
    for (const wl::ParamSpec& s : wl::parameterTable()) {
      const QString key = QString::fromStdString(s.key);
      QWidget* w = panel.editor(s.key);
      QVERIFY2(w, qPrintable("no editor for " + key));
      QCOMPARE(w->objectName(), key);
      QVERIFY2(w->toolTip().contains(QString::fromStdString(s.help).toHtmlEscaped()),
               qPrintable(key));
      const QString suffix = s.unit.empty() ? QString() : " " + QString::fromStdString(s.unit);
      switch (s.type) {
        case ParamType::Double: {
          auto* box = qobject_cast<QDoubleSpinBox*>(w);
          QVERIFY2(box, qPrintable(key));
          QCOMPARE(box->minimum(), s.min);
          QCOMPARE(box->maximum(), s.max);
          QCOMPARE(box->singleStep(), s.step);
          QCOMPARE(box->suffix(), suffix);
          // The default shows exactly (no rounding by too few decimals).
          QCOMPARE(box->value(), s.default_value.get<double>());
          break;
        }
        case ParamType::Int: {
          auto* box = qobject_cast<QSpinBox*>(w);
          QVERIFY2(box, qPrintable(key));
          QCOMPARE(box->minimum(), static_cast<int>(s.min));
          QCOMPARE(box->maximum(), static_cast<int>(s.max));
          QCOMPARE(box->value(), s.default_value.get<int>());
          break;
        }
        case ParamType::Bool:
          QVERIFY2(qobject_cast<QCheckBox*>(w), qPrintable(key));
          QCOMPARE(qobject_cast<QCheckBox*>(w)->isChecked(), s.default_value.get<bool>());
          break;
        case ParamType::Choice: {
          auto* box = qobject_cast<QComboBox*>(w);
          QVERIFY2(box, qPrintable(key));
          QCOMPARE(box->count(), static_cast<int>(s.choices.size()));
          for (int i = 0; i < box->count(); ++i)
            QCOMPARE(box->itemData(i).toString().toStdString(),
                     s.choices[static_cast<std::size_t>(i)]);
          QCOMPARE(box->currentData().toString().toStdString(), s.default_value.get<std::string>());
          break;
        }
        case ParamType::Vec3:
          QCOMPARE(w->findChildren<QDoubleSpinBox*>().size(), 3);
          break;
        case ParamType::DoubleList:
          QVERIFY2(qobject_cast<QLineEdit*>(w), qPrintable(key));
          break;
        case ParamType::String:
          QVERIFY2(qobject_cast<QLineEdit*>(w), qPrintable(key));
          QCOMPARE(qobject_cast<QLineEdit*>(w)->text().toStdString(),
                   s.default_value.get<std::string>());
          break;
      }
    }
  }

  void aSpinDragIsOneUndoStep() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    QSignalSpy changed(&panel, &ParameterPanel::parameterChanged);
    auto* cell = qobject_cast<QDoubleSpinBox*>(panel.editor("cell_size_m"));
    QVERIFY(cell);
    const wl::ParamSpec& cs = wl::parameterSpec("cell_size_m");
    const double d = cs.default_value.get<double>(), moved = d + 5 * cs.step;
    for (int i = 0; i < 5; ++i) cell->stepBy(1);  // five arrow presses: 0.18 -> 0.23 m
    QCOMPARE(stack.count(), 1);
    QCOMPARE(changed.count(), 5);
    QVERIFY(std::abs(panel.parameters().getDouble("cell_size_m") - moved) < 1e-9);
    auto* iters = qobject_cast<QSpinBox*>(panel.editor("icp_max_iterations"));
    const int iters_default = wl::parameterSpec("icp_max_iterations").default_value.get<int>();
    iters->setValue(iters_default + 10);
    QCOMPARE(stack.count(), 2);  // another key: its own step
    stack.undo();
    QCOMPARE(panel.parameters().getInt("icp_max_iterations"), iters_default);
    QCOMPARE(iters->value(), iters_default);
    stack.undo();
    QCOMPARE(panel.parameters().getDouble("cell_size_m"), d);
    QCOMPARE(cell->value(), d);
    stack.redo();
    QVERIFY(std::abs(cell->value() - moved) < 1e-9);
  }

  void choicesBoolsAndListsGoThroughTheStackToo() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    auto* mesher = qobject_cast<QComboBox*>(panel.editor("mesher"));
    mesher->setCurrentIndex(mesher->findData(QStringLiteral("bpa")));
    emit mesher->activated(mesher->currentIndex());
    QCOMPARE(panel.parameters().getString("mesher"), std::string("bpa"));
    auto* cv = qobject_cast<QCheckBox*>(panel.editor("constant_velocity"));
    cv->setChecked(false);
    QCOMPARE(panel.parameters().getBool("constant_velocity"), false);
    auto* radii = qobject_cast<QLineEdit*>(panel.editor("bpa_radii_m"));
    radii->setText(QStringLiteral("0.2, 0.4"));
    emit radii->editingFinished();
    QCOMPARE(panel.parameters().getList("bpa_radii_m"), (std::vector<double>{0.2, 0.4}));
    QCOMPARE(stack.count(), 3);
    // Out of the table's range [0.001, 10] m: refused, nothing pushed, editor reset.
    radii->setText(QStringLiteral("0.2, 99"));
    emit radii->editingFinished();
    QCOMPARE(stack.count(), 3);
    QCOMPARE(radii->text(), QStringLiteral("0.2, 0.4"));
    QVERIFY(!panel.edit("voxel_m", 7.0));  // table range [0.01, 2] m
    QCOMPARE(stack.count(), 3);
    stack.undo();
    stack.undo();
    stack.undo();
    QCOMPARE(panel.parameters().getString("mesher"), std::string("poisson"));
    QCOMPARE(mesher->currentData().toString(), QStringLiteral("poisson"));
    QCOMPARE(cv->isChecked(), true);
  }

  void draggingBackToTheStartLeavesNoStep() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    auto* dt = qobject_cast<QDoubleSpinBox*>(panel.editor("dt_s"));
    dt->stepBy(3);
    dt->stepBy(-3);
    QCOMPARE(stack.count(), 0);  // the merged command became obsolete
    QVERIFY(stack.isClean());
  }

  void setParametersReplacesValuesWithoutAStep() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    wl::ParameterSet p;
    p.set("voxel_m", 0.12);
    p.set("icp_metric", "point_to_point");
    panel.setParameters(p);
    QCOMPARE(stack.count(), 0);
    QCOMPARE(qobject_cast<QDoubleSpinBox*>(panel.editor("voxel_m"))->value(), 0.12);
    QCOMPARE(qobject_cast<QComboBox*>(panel.editor("icp_metric"))->currentData().toString(),
             QStringLiteral("point_to_point"));
  }

  void rowsShowTheLabelWithItsUnitAndTheKeyInTheToolTip() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    QCOMPARE(find<QLabel>(panel, "label_cell_size_m")->text(), QStringLiteral("Cell size (m)"));
    QCOMPARE(find<QLabel>(panel, "label_occupancy_threshold")->text(),
             QStringLiteral("Occupancy threshold"));
    for (const wl::ParamSpec& s : wl::parameterTable()) {
      auto* label = find<QLabel>(panel, "label_" + s.key);
      QVERIFY2(label->text().startsWith(QString::fromStdString(s.label)), s.key.c_str());
      QVERIFY2(label->text() != QString::fromStdString(s.key) + ':', s.key.c_str());
      QVERIFY2(label->toolTip().contains(QString::fromStdString(s.key)), s.key.c_str());
      QVERIFY2(label->toolTip().contains(QString::fromStdString(s.flag())), s.key.c_str());
    }
  }

  void everyLabelHasATranslationEntry() {
    // lupdate reads the table's texts from widgets/parameter_texts.cpp (core has no Qt):
    // that list and the table hold the same texts ...
    std::set<std::string> table, listed;
    for (const wl::ParamSpec& s : wl::parameterTable()) {
      table.insert(s.label);
      table.insert(s.group);
      table.insert(wl::stageLabel(s.stage));
    }
    for (const char* t : wl::widgets::parameterTexts()) QVERIFY2(listed.insert(t).second, t);
    for (const auto& t : table)
      QVERIFY2(listed.count(t),
               qPrintable("not in widgets/parameter_texts.cpp: " + QString::fromStdString(t)));
    for (const auto& t : listed)
      QVERIFY2(table.count(t), qPrintable("no longer in the table: " + QString::fromStdString(t)));
    // ... and the German catalogue translates each (translations_complete keeps it so).
    QTranslator de;
    QVERIFY(de.load(QStringLiteral(WATERLINE_BINARY_DIR "/app/gui/waterline_de.qm")));
    for (const auto& t : table)
      QVERIFY2(!de.translate("wl::params", t.c_str()).isEmpty(),
               qPrintable("no German entry: " + QString::fromStdString(t)));
    QCoreApplication::installTranslator(&de);
    QVERIFY(wl::widgets::parameterText("Cell size") != QStringLiteral("Cell size"));
    QCoreApplication::removeTranslator(&de);
  }

  void thePapersParametersComeFirstTheExpertOnesUnderAdvanced() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    auto* registration = panel.stageSection(wl::kStageRegistration);
    QVERIFY(registration);
    QCOMPARE(registration->objectName(), QStringLiteral("stage_registration"));
    QVERIFY(shown(panel, "cell_size_m"));
    QVERIFY(shown(panel, "dt_s"));
    QVERIFY(shown(panel, "occupancy_threshold"));
    QVERIFY(shown(panel, "sonar_to_lidar_rpy_deg"));
    // Expert rows: hidden in a closed Advanced part, shown when it is opened.
    QVERIFY(!shown(panel, "coarse_prior_sigma_m"));
    auto* advanced = find<QToolButton>(panel, "advanced_registration");
    QVERIFY(advanced->isVisibleTo(&panel));
    QVERIFY(advanced->text().contains(QStringLiteral("Advanced")));
    advanced->click();
    QVERIFY(shown(panel, "coarse_prior_sigma_m"));
    QVERIFY(!shown(panel, "prob_miss"));  // another stage's part stays closed
    advanced->click();
    QVERIFY(!shown(panel, "coarse_prior_sigma_m"));
    // In each section the paper's rows sit above the Advanced button.
    auto* cell = panel.editor("cell_size_m");
    QVERIFY(cell->mapTo(registration, QPoint()).y() < advanced->mapTo(registration, QPoint()).y());
  }

  void theFilterFieldHidesRowsThatDoNotMatch() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    auto* filter = find<QLineEdit>(panel, "parameterFilter");
    QTest::keyClicks(filter, QStringLiteral("threshold"));  // a label
    QVERIFY(shown(panel, "occupancy_threshold"));
    QVERIFY(!shown(panel, "cell_size_m"));
    QVERIFY(!panel.stageSection(wl::kStageRegistration)->isVisibleTo(&panel));
    filter->setText(QStringLiteral("prob_miss"));  // a key: an expert row shows at once
    QVERIFY(shown(panel, "prob_miss"));
    QVERIFY(shown(panel, "sonar_prob_miss"));  // its key holds prob_miss too
    QVERIFY(!shown(panel, "prob_hit"));
    filter->setText(QStringLiteral("sky-looking"));  // help text
    QVERIFY(shown(panel, "min_points_per_scan"));
    QVERIFY(!shown(panel, "dt_s"));
    filter->setText(QStringLiteral("sonar range"));  // every word
    QVERIFY(shown(panel, "sonar_min_range_m"));
    QVERIFY(!shown(panel, "min_range_m"));
    QVERIFY(!shown(panel, "sonar_clock_offset_s"));
    filter->clear();
    QVERIFY(shown(panel, "cell_size_m"));
    QVERIFY(!shown(panel, "prob_miss"));  // its Advanced part is closed again
    for (const wl::ParamSpec& s : wl::parameterTable())
      QVERIFY(panel.stageSection(s.stage)->isVisibleTo(&panel));
  }

  void aChangedValueIsMarkedAndResetIsAnUndoableStep() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    auto* label = find<QLabel>(panel, "label_cell_size_m");
    auto* reset = find<QToolButton>(panel, "reset_cell_size_m");
    auto* reset_all = find<QPushButton>(panel, "resetAllParameters");
    QVERIFY(!label->font().bold());
    QVERIFY(!reset->isVisibleTo(&panel));
    QVERIFY(!reset_all->isEnabled());
    const double d = wl::parameterSpec("cell_size_m").default_value.get<double>();
    auto* cell = qobject_cast<QDoubleSpinBox*>(panel.editor("cell_size_m"));
    cell->setValue(0.3);
    QVERIFY(panel.isModified("cell_size_m"));
    QVERIFY(label->font().bold());
    QVERIFY(reset->isVisibleTo(&panel));
    QVERIFY(reset_all->isEnabled());
    reset->click();
    QCOMPARE(stack.count(), 2);  // the edit and the reset: never merged
    QCOMPARE(panel.parameters().getDouble("cell_size_m"), d);
    QCOMPARE(cell->value(), d);
    QVERIFY(!panel.parameters().isSet("cell_size_m"));
    QVERIFY(!label->font().bold());
    QVERIFY(!reset->isVisibleTo(&panel));
    stack.undo();  // the edit is back
    QCOMPARE(panel.parameters().getDouble("cell_size_m"), 0.3);
    QCOMPARE(cell->value(), 0.3);
    QVERIFY(label->font().bold());
    stack.redo();
    QCOMPARE(cell->value(), d);
  }

  void resetAllIsOneStep() {
    QUndoStack stack;
    ParameterPanel panel(&stack);
    panel.edit("voxel_m", 0.12);
    panel.edit("mesher", "bpa");
    panel.edit("sonar_to_lidar_rpy_deg", nlohmann::json::array({1.0, 2.0, 3.0}));
    QCOMPARE(stack.count(), 3);
    find<QPushButton>(panel, "resetAllParameters")->click();
    QCOMPARE(stack.count(), 4);
    for (const wl::ParamSpec& s : wl::parameterTable()) QVERIFY(!panel.isModified(s.key));
    // Reset extrinsics are unset again: the mission's own apply (effectiveParameters).
    QVERIFY(!panel.parameters().isSet("sonar_to_lidar_rpy_deg"));
    QVERIFY(!find<QPushButton>(panel, "resetAllParameters")->isEnabled());
    stack.undo();
    QCOMPARE(panel.parameters().getDouble("voxel_m"), 0.12);
    QCOMPARE(panel.parameters().getString("mesher"), std::string("bpa"));
    QCOMPARE(panel.parameters().getVec3("sonar_to_lidar_rpy_deg").z(), 3.0);
    QVERIFY(find<QLabel>(panel, "label_voxel_m")->font().bold());
    stack.undo();  // the extrinsics' edit: back to never set
    QVERIFY(!panel.parameters().isSet("sonar_to_lidar_rpy_deg"));
  }

  void unsetKeysShowTheInputsValueAndResetReturnsToIt() {
    // A mission with sonar gives the extrinsics their values when the user sets none
    // (effectiveParameters): the editors show those, not the table's [0, 0, 0], and
    // "modified" and "reset" are against them.
    QUndoStack stack;
    ParameterPanel panel(&stack);
    wl::ParameterSet mission;
    mission.set("sonar_to_lidar_translation_m", nlohmann::json::array({0.3, 0.25, 1.45}));
    mission.set("sonar_to_lidar_rpy_deg", nlohmann::json::array({180.0, -20.0, 90.0}));
    QSignalSpy changed(&panel, &ParameterPanel::parameterChanged);
    panel.setInputDefaults(mission);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(stack.count(), 0);
    const auto boxes = [&](const char* key) {
      return panel.editor(key)->findChildren<QDoubleSpinBox*>();
    };
    QCOMPARE(boxes("sonar_to_lidar_translation_m").at(2)->value(), 1.45);
    QCOMPARE(boxes("sonar_to_lidar_rpy_deg").at(1)->value(), -20.0);
    QVERIFY(!panel.isModified("sonar_to_lidar_translation_m"));
    QVERIFY(!find<QLabel>(panel, "label_sonar_to_lidar_translation_m")->font().bold());
    QVERIFY(!find<QPushButton>(panel, "resetAllParameters")->isEnabled());
    QVERIFY(!panel.parameters().isSet("sonar_to_lidar_translation_m"));  // still the input's
    QCOMPARE(panel.shownValue("sonar_to_lidar_translation_m"),
             mission.value("sonar_to_lidar_translation_m"));
    // Keys the input leaves at the table's default keep it.
    QCOMPARE(panel.defaultOf("cell_size_m"), wl::parameterSpec("cell_size_m").default_value);
    // Setting the input's own value is no change.
    QVERIFY(panel.edit("sonar_to_lidar_translation_m", nlohmann::json::array({0.3, 0.25, 1.45})));
    QCOMPARE(stack.count(), 0);
    // An edit of one component, then reset: back to the input's value, unset again.
    boxes("sonar_to_lidar_translation_m").at(0)->setValue(0.5);
    QCOMPARE(stack.count(), 1);
    QVERIFY(panel.isModified("sonar_to_lidar_translation_m"));
    QCOMPARE(panel.parameters().getVec3("sonar_to_lidar_translation_m").x(), 0.5);
    QCOMPARE(panel.parameters().getVec3("sonar_to_lidar_translation_m").z(), 1.45);
    auto* reset = find<QToolButton>(panel, "reset_sonar_to_lidar_translation_m");
    QVERIFY(reset->toolTip().contains("1.45"));
    reset->click();
    QVERIFY(!panel.parameters().isSet("sonar_to_lidar_translation_m"));
    QCOMPARE(boxes("sonar_to_lidar_translation_m").at(0)->value(), 0.3);
    QVERIFY(!panel.isModified("sonar_to_lidar_translation_m"));
    stack.undo();
    QCOMPARE(boxes("sonar_to_lidar_translation_m").at(0)->value(), 0.5);
    // Another input without sonar: the table's defaults again.
    panel.setInputDefaults(wl::ParameterSet{});
    QCOMPARE(panel.defaultOf("sonar_to_lidar_rpy_deg"),
             wl::parameterSpec("sonar_to_lidar_rpy_deg").default_value);
    QCOMPARE(boxes("sonar_to_lidar_rpy_deg").at(1)->value(), 0.0);
  }
};

QTEST_MAIN(TestParameterPanel)
#include "test_parameter_panel.moc"
