// The parameter panel is generated from wl's parameter table: one editor per row with the
// row's type, range, step, unit suffix and help tool tip; edits go through the undo stack
// as one merged step per drag; undo and redo restore the values and the editors.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QUndoStack>

#include "core/pipeline/parameter_table.hpp"
#include "tests/common/test_support.hpp"
#include "widgets/parameter_panel.hpp"

using wl::ParamType;
using wl::widgets::ParameterPanel;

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
};

QTEST_MAIN(TestParameterPanel)
#include "test_parameter_panel.moc"
