#include "app/gui/measurements_panel.hpp"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/measurements.hpp"
#include "widgets/measurement_overlay.hpp"

namespace wl::gui {

MeasurementsPanel::MeasurementsPanel(MeasurementModel* model, widgets::MeasurementOverlay* overlay,
                                     QWidget* parent)
    : QWidget(parent),
      model_(model),
      overlay_(overlay),
      table_(new QTableView(this)),
      delete_(new QPushButton(tr("&Delete"), this)),
      copy_(new QPushButton(tr("&Copy"), this)) {
  setObjectName(QStringLiteral("measurementsPanel"));
  table_->setObjectName(QStringLiteral("measurementTable"));
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setWordWrap(false);
  delete_->setObjectName(QStringLiteral("deleteMeasurement"));
  delete_->setToolTip(tr("Delete the selected measurements (Delete)"));
  copy_->setObjectName(QStringLiteral("copyMeasurements"));
  copy_->setToolTip(tr("Copy the selected measurements (all when none is selected) as text"));

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(delete_);
  buttons->addWidget(copy_);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);

  auto* del = new QAction(this);
  del->setShortcut(QKeySequence::Delete);
  del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(del, &QAction::triggered, this, &MeasurementsPanel::deleteSelected);
  table_->addAction(del);
  auto* copy = new QAction(this);
  copy->setShortcut(QKeySequence::Copy);
  copy->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(copy, &QAction::triggered, this, &MeasurementsPanel::copySelected);
  table_->addAction(copy);

  connect(delete_, &QPushButton::clicked, this, &MeasurementsPanel::deleteSelected);
  connect(copy_, &QPushButton::clicked, this, &MeasurementsPanel::copySelected);
  connect(model_, &MeasurementModel::measurementsChanged, this, &MeasurementsPanel::syncOverlay);
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &MeasurementsPanel::syncOverlay);
  syncOverlay();
}

QList<int> MeasurementsPanel::selectedRows() const {
  QList<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows << i.row();
  std::sort(rows.begin(), rows.end());
  return rows;
}

void MeasurementsPanel::deleteSelected() {
  const QList<int> rows = selectedRows();
  if (rows.isEmpty()) return;
  model_->remove(rows);
}

void MeasurementsPanel::copySelected() {
  QList<int> rows = selectedRows();
  if (rows.isEmpty())
    for (int r = 0; r < model_->count(); ++r) rows << r;
  if (rows.isEmpty()) return;
  QApplication::clipboard()->setText(model_->toText(rows));
}

void MeasurementsPanel::syncOverlay() {
  std::vector<widgets::MeasurementOverlay::Shape> shapes;
  for (const Measurement& m : model_->measurements())
    shapes.push_back({m.points, tr("%1: %2").arg(m.name, shortValueText(m))});
  overlay_->setShapes(std::move(shapes));
  const QList<int> rows = selectedRows();
  overlay_->setHighlighted(rows.size() == 1 ? rows.front() : -1);
  delete_->setEnabled(!rows.isEmpty());
  copy_->setEnabled(model_->count() > 0);
}

}  // namespace wl::gui
