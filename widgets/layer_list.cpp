#include "widgets/layer_list.hpp"

#include <QListWidget>
#include <QVBoxLayout>

namespace wl::widgets {
namespace {
constexpr int kLayerIndexRole = Qt::UserRole + 1;
}  // namespace

LayerList::LayerList(QWidget* parent) : QWidget(parent), list_(new QListWidget(this)) {
  setObjectName(QStringLiteral("layerList"));
  list_->setObjectName(QStringLiteral("layerListWidget"));
  list_->setSelectionMode(QAbstractItemView::NoSelection);
  list_->setToolTip(tr("Check a layer to show it in the 3-D view, uncheck it to hide it"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(list_);
  connect(list_, &QListWidget::itemChanged, this, &LayerList::onItemChanged);
}

LayerList::~LayerList() = default;

void LayerList::setLayers(const QList<Layer*>& layers) {
  for (const auto& l : layers_)
    if (l) disconnect(l, nullptr, this, nullptr);
  layers_.clear();
  updating_ = true;
  list_->clear();
  updating_ = false;
  for (Layer* l : layers) {
    layers_.append(l);
    updating_ = true;  // setData on a listed item emits itemChanged: not a user's click
    auto* row = new QListWidgetItem(list_);
    row->setData(kLayerIndexRole, static_cast<int>(layers_.size() - 1));
    updating_ = false;
    // Visibility changed elsewhere (a test, a script, the window) shows in the check box.
    connect(l, &Layer::changed, this, [this, l] { refresh(l); });
    connect(l, &QObject::destroyed, this, [this, l] {
      if (QListWidgetItem* it = item(l)) {
        updating_ = true;
        it->setFlags(Qt::NoItemFlags);
        it->setText(tr("(removed)"));
        updating_ = false;
      }
    });
    refresh(l);
  }
}

QList<Layer*> LayerList::layers() const {
  QList<Layer*> out;
  for (const auto& l : layers_) out.append(l.data());
  return out;
}

void LayerList::setDetail(Layer* layer, const QString& detail) {
  details_[layer] = detail;
  refresh(layer);
}

QListWidgetItem* LayerList::item(Layer* layer) const {
  for (int i = 0; i < layers_.size(); ++i)
    if (layers_[i] == layer) return list_->item(i);
  return nullptr;
}

void LayerList::refresh(Layer* layer) {
  QListWidgetItem* it = item(layer);
  if (!it) return;
  updating_ = true;
  const QString detail = details_.value(layer);
  const bool has_content = layer->bounds().has_value();
  it->setText(detail.isEmpty() ? layer->name() : tr("%1 (%2)").arg(layer->name(), detail));
  it->setFlags(has_content ? (Qt::ItemIsEnabled | Qt::ItemIsUserCheckable)
                           : Qt::ItemIsUserCheckable);  // listed, greyed: nothing to show yet
  it->setCheckState(layer->isVisible() ? Qt::Checked : Qt::Unchecked);
  it->setToolTip(has_content ? tr("Show or hide %1").arg(layer->name())
                             : tr("%1: not in this result").arg(layer->name()));
  updating_ = false;
}

void LayerList::onItemChanged(QListWidgetItem* it) {
  if (updating_) return;
  const int index = it->data(kLayerIndexRole).toInt();
  if (index < 0 || index >= layers_.size() || !layers_[index]) return;
  Layer* layer = layers_[index];
  const bool visible = it->checkState() == Qt::Checked;
  if (visible == layer->isVisible()) return;
  layer->setVisible(visible);
  emit visibilityToggled(layer, visible);
}

}  // namespace wl::widgets
