#include "app/gui/layers_panel.hpp"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QListWidgetItem>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/reconstruction_layers.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/layer_list.hpp"
#include "widgets/occupancy_layer.hpp"

namespace wl::gui {
namespace {
constexpr int kSliderSteps = 100;  // 0.01 per step
}  // namespace

LayersPanel::LayersPanel(widgets::Layer* scan, ReconstructionLayers* layers, QWidget* parent)
    : QWidget(parent),
      scan_(scan),
      layers_(layers),
      list_(new widgets::LayerList(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      by_source_(new QCheckBox(tr("Colour by source (LiDAR blue, sonar red, both amber)"), this)),
      value_label_(new QLabel(this)),
      note_(new QLabel(this)) {
  setObjectName(QStringLiteral("layersPanel"));
  slider_->setObjectName(QStringLiteral("occupancyThreshold"));
  slider_->setRange(0, kSliderSteps);
  slider_->setSingleStep(1);
  slider_->setPageStep(5);
  slider_->setToolTip(
      tr("Occupied-probability threshold: voxels with P(occupied) at or above it are drawn. "
         "A display filter; the occupancy_threshold parameter decides what is exported."));
  value_label_->setObjectName(QStringLiteral("occupancyThresholdValue"));
  value_label_->setMinimumWidth(
      value_label_->fontMetrics().horizontalAdvance(QStringLiteral("0.00")) + 4);
  note_->setObjectName(QStringLiteral("occupancyNote"));
  note_->setWordWrap(true);
  by_source_->setObjectName(QStringLiteral("colourBySource"));
  by_source_->setToolTip(
      tr("Dense cloud, occupancy and mesh by the sensor behind each point, voxel and vertex "
         "(combined mode): above the water the LiDAR, below it the sonar."));

  auto* grid = new QGridLayout;
  grid->addWidget(new QLabel(tr("Occupied threshold"), this), 0, 0);
  grid->addWidget(slider_, 0, 1);
  grid->addWidget(value_label_, 0, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(list_, 1);
  layout->addLayout(grid);
  layout->addWidget(note_);
  layout->addWidget(by_source_);

  QList<widgets::Layer*> all;
  if (scan_) all.append(scan_);
  all.append(layers_->layers());
  list_->setLayers(all);
  connect(slider_, &QSlider::valueChanged, this, &LayersPanel::onSlider);
  connect(by_source_, &QCheckBox::toggled, layers_, &ReconstructionLayers::setColourBySource);
  connect(layers_, &ReconstructionLayers::shown, this, [this] {
    if (const auto& r = layers_->result(); r && r->hasOccupancy())
      setThreshold(r->occupancy_threshold);
    refreshDetails();
  });
  for (widgets::Layer* l : all)
    connect(l, &widgets::Layer::changed, this, &LayersPanel::refreshDetails);
  setThreshold(layers_->threshold());
  refreshDetails();
}

LayersPanel::~LayersPanel() = default;

void LayersPanel::setThreshold(double p) {
  const int v = static_cast<int>(std::lround(p * kSliderSteps));
  if (v == slider_->value())
    onSlider(v);  // sync the layer even when the slider stays
  else
    slider_->setValue(v);
}

double LayersPanel::threshold() const { return layers_->threshold(); }

void LayersPanel::setColourBySource(bool on) { by_source_->setChecked(on); }

void LayersPanel::onSlider(int value) {
  const double p = static_cast<double>(value) / kSliderSteps;
  value_label_->setText(QString::number(p, 'f', 2));
  layers_->setThreshold(p);
  refreshDetails();
}

QStringList LayersPanel::layerKeys() const {
  QStringList keys;
  for (widgets::Layer* l : list_->layers())
    if (l) keys << l->objectName().remove(QStringLiteral("Layer"));
  return keys;
}

widgets::Layer* LayersPanel::layerForKey(const QString& key) const {
  for (widgets::Layer* l : list_->layers())
    if (l && !key.isEmpty() && l->objectName() == key + QStringLiteral("Layer")) return l;
  return nullptr;
}

bool LayersPanel::showOnly(const QStringList& keys, QString* unknown) {
  for (const QString& k : keys)
    if (!layerForKey(k)) {
      if (unknown) *unknown = k;
      return false;
    }
  for (widgets::Layer* l : list_->layers()) {
    if (!l) continue;
    const bool wanted = keys.contains(l->objectName().remove(QStringLiteral("Layer")));
    if (QListWidgetItem* item = list_->item(l))
      item->setCheckState(wanted ? Qt::Checked : Qt::Unchecked);
  }
  return true;
}

void LayersPanel::refreshDetails() {
  if (scan_) {
    auto* cloud = qobject_cast<widgets::CloudLayer*>(scan_);
    list_->setDetail(scan_, cloud && cloud->pointCount()
                                ? tr("%L1 points, raw").arg(cloud->pointCount())
                                : QString());
  }
  for (widgets::Layer* l : layers_->layers()) list_->setDetail(l, layers_->detail(l));
  const auto& r = layers_->result();
  const bool occ = r && r->hasOccupancy();
  slider_->setEnabled(occ);
  if (!occ) {
    note_->setText(r ? tr("No occupancy.ply in this result.") : QString());
  } else if (layers_->threshold() < r->occupancy_threshold - 1e-9) {
    note_->setText(
        tr("occupancy.ply holds the voxels with P >= %1 only; lower the occupancy_threshold "
           "parameter and Reconstruct to see the others (only the export re-runs).")
            .arg(r->occupancy_threshold, 0, 'f', 2));
  } else {
    note_->setText(tr("%L1 of %L2 voxels at P >= %3")
                       .arg(layers_->occupancyLayer()->shownVoxelCount())
                       .arg(layers_->occupancyLayer()->voxelCount())
                       .arg(layers_->threshold(), 0, 'f', 2));
  }
}

}  // namespace wl::gui
