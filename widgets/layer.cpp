#include "widgets/layer.hpp"

#include <vtkProp.h>

#include <utility>

namespace wl::widgets {

Layer::Layer(QString name, QObject* parent) : QObject(parent), name_(std::move(name)) {}

Layer::~Layer() = default;

void Layer::setVisible(bool visible) {
  if (visible == visible_) return;
  visible_ = visible;
  applyVisibility();
  emit changed();
}

void Layer::setDevicePixelRatio(double ratio) {
  if (!(ratio > 0) || ratio == device_pixel_ratio_) return;
  device_pixel_ratio_ = ratio;
  applyPixelSizes();
  emit changed();
}

void Layer::addSceneProp(vtkProp* prop) { scene_props_.emplace_back(prop); }

void Layer::addOverlayProp(vtkProp* prop) { overlay_props_.emplace_back(prop); }

void Layer::applyVisibility() {
  for (auto& p : scene_props_) p->SetVisibility(visible_);
  for (auto& p : overlay_props_) p->SetVisibility(visible_);
}

}  // namespace wl::widgets
