#pragma once
// The layers of a scene as a list with one check box per layer: checking shows the
// layer, unchecking hides it (Layer::setVisible), and a layer's visibility changed
// elsewhere shows in its check box. Each row can carry a detail text ("12,345 points");
// a layer with nothing to show is listed greyed out.
#include <QHash>
#include <QList>
#include <QPointer>
#include <QWidget>

#include "widgets/layer.hpp"

class QListWidget;
class QListWidgetItem;

namespace wl::widgets {

class LayerList : public QWidget {
  Q_OBJECT
 public:
  explicit LayerList(QWidget* parent = nullptr);
  ~LayerList() override;

  // Replaces the listed layers (in this order). The list does not own them.
  void setLayers(const QList<Layer*>& layers);
  QList<Layer*> layers() const;
  // Shown after the layer's name; an empty detail marks the layer as empty (greyed).
  void setDetail(Layer* layer, const QString& detail);
  // The row of a layer (tests, keyboard navigation); nullptr when not listed.
  QListWidgetItem* item(Layer* layer) const;
  QListWidget* listWidget() const { return list_; }

 signals:
  void visibilityToggled(wl::widgets::Layer* layer, bool visible);

 private:
  void refresh(Layer* layer);
  void onItemChanged(QListWidgetItem* item);

  QListWidget* list_;
  QList<QPointer<Layer>> layers_;
  QHash<Layer*, QString> details_;
  bool updating_ = false;
};

}  // namespace wl::widgets
