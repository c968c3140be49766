#include "app/gui/measurements_panel.hpp"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/gui/measurements.hpp"
#include "app/gui/reconstruction_result.hpp"
#include "core/io/json_file.hpp"
#include "widgets/measurement_overlay.hpp"

namespace wl::gui {
namespace {

// A positive length from metrics.json's {"L_m", "W_m", "D_m"} object (null or absent: none).
std::optional<double> lengthOf(const nlohmann::json& lengths, const char* key) {
  if (!lengths.is_object() || !lengths.contains(key) || !lengths[key].is_number()) return {};
  return lengths[key].get<double>();
}

QString ratioText(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || *b <= 0) return QStringLiteral("-");
  return QString::number(*a / *b, 'f', 3);
}

QString lengthText(std::optional<double> v) {
  return v ? QString::number(*v, 'f', 2) : QStringLiteral("-");
}

}  // namespace

MeasurementsPanel::MeasurementsPanel(MeasurementModel* model, widgets::MeasurementOverlay* overlay,
                                     QWidget* parent)
    : QWidget(parent),
      model_(model),
      overlay_(overlay),
      table_(new QTableView(this)),
      delete_(new QPushButton(tr("&Delete"), this)),
      copy_(new QPushButton(tr("&Copy"), this)),
      lengths_box_(new QGroupBox(tr("Characteristic lengths"), this)),
      lengths_table_(new QTableWidget(5, 2, lengths_box_)),
      lengths_note_(new QLabel(lengths_box_)) {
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

  lengths_box_->setObjectName(QStringLiteral("characteristicLengths"));
  lengths_box_->setToolTip(
      tr("Seed paper Sec. 5: L along the structure, W across it, D the height of its top over "
         "the waterline, measured above the waterline in the structure frame"));
  lengths_table_->setObjectName(QStringLiteral("characteristicLengthsTable"));
  lengths_table_->setHorizontalHeaderLabels({tr("Reconstruction"), tr("Truth")});
  lengths_table_->setVerticalHeaderLabels(
      {tr("L (m)"), tr("W (m)"), tr("D (m)"), QStringLiteral("L/W"), QStringLiteral("L/D")});
  lengths_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  lengths_table_->horizontalHeader()->setStretchLastSection(true);
  lengths_table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  lengths_note_->setObjectName(QStringLiteral("characteristicLengthsNote"));
  lengths_note_->setWordWrap(true);
  lengths_note_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* lengths_layout = new QVBoxLayout(lengths_box_);
  lengths_layout->addWidget(lengths_table_);
  lengths_layout->addWidget(lengths_note_);
  layout->addWidget(lengths_box_);
  lengths_box_->hide();  // until a result is shown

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

void MeasurementsPanel::clearResult() { lengths_box_->hide(); }

void MeasurementsPanel::showResult(const ReconstructionResult& result) {
  const std::filesystem::path file = result.out_dir / "metrics.json";
  nlohmann::json metrics;
  QString error;
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    try {
      metrics = readJsonFile(file);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
  }
  const nlohmann::json* details =
      metrics.is_object() && metrics.contains("details") && metrics["details"].is_object()
          ? &metrics["details"]
          : nullptr;
  const bool have = details && details->contains("lengths_reconstruction") &&
                    (*details)["lengths_reconstruction"].is_object();
  lengths_table_->setVisible(have);
  if (have) {
    const char* columns[] = {"lengths_reconstruction", "lengths_truth_measured"};
    for (int c = 0; c < 2; ++c) {
      const nlohmann::json& l =
          details->contains(columns[c]) ? (*details)[columns[c]] : nlohmann::json();
      const auto L = lengthOf(l, "L_m"), W = lengthOf(l, "W_m"), D = lengthOf(l, "D_m");
      const QString cells[] = {lengthText(L), lengthText(W), lengthText(D), ratioText(L, W),
                               ratioText(L, D)};
      for (int r = 0; r < 5; ++r) {
        auto* item = new QTableWidgetItem(cells[r]);
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        lengths_table_->setItem(r, c, item);
      }
    }
    const auto pct = [&](const char* key) {
      return metrics.contains(key) && metrics[key].is_number()
                 ? QString::number(metrics[key].get<double>(), 'f', 2)
                 : QStringLiteral("-");
    };
    lengths_note_->setText(tr("Ratio error (mean of the L/W and L/D errors): %1 % against the "
                              "truth, %2 % against its observed part. From %3.")
                               .arg(pct("ratio_error_pct"), pct("ratio_error_observed_pct"),
                                    QString::fromStdString(file.string())));
  } else {
    QString text =
        !error.isEmpty()
            ? tr("Cannot read %1: %2").arg(QString::fromStdString(file.string()), error)
            : tr("The characteristic lengths are measured in the structure frame, against the "
                 "ground truth: run waterline-cli evaluate %1 --truth MISSION_DIR (it writes "
                 "metrics.json) and open the result again.")
                  .arg(QString::fromStdString(result.out_dir.string()));
    if (result.mesh && !result.mesh->vertices.empty()) {
      Eigen::Vector3f lo = result.mesh->vertices.front(), hi = lo;
      for (const auto& v : result.mesh->vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      const Eigen::Vector3f e = hi - lo;
      text += QLatin1Char(' ') + tr("Model extent in the map frame (axis-aligned box of the "
                                    "mesh): %1 x %2 x %3 m.")
                                     .arg(QString::number(e.x(), 'f', 2),
                                          QString::number(e.y(), 'f', 2),
                                          QString::number(e.z(), 'f', 2));
    }
    lengths_note_->setText(text);
  }
  lengths_box_->show();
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
