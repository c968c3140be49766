#include "app/gui/scan_panel.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <algorithm>

namespace wl::gui {

ScanPanel::ScanPanel(QWidget* parent)
    : QWidget(parent),
      slider_(new QSlider(Qt::Horizontal, this)),
      spin_(new QSpinBox(this)),
      count_label_(new QLabel(this)),
      time_label_(new QLabel(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  auto* caption = new QLabel(tr("Scan"), this);
  layout->addWidget(caption);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_);
  layout->addWidget(count_label_);
  layout->addWidget(time_label_);
  slider_->setObjectName(QStringLiteral("scanSlider"));
  spin_->setObjectName(QStringLiteral("scanSpin"));
  time_label_->setObjectName(QStringLiteral("scanTime"));
  slider_->setToolTip(tr("Scan shown in the view (Page Up / Page Down step through scans)"));
  slider_->setPageStep(10);
  time_label_->setMinimumWidth(220);
  caption->setBuddy(slider_);
  setScanCount(0);

  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (updating_) return;
    emit scanRequested(v);
  });
  connect(spin_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int v) {
    if (updating_) return;
    emit scanRequested(v - 1);  // the spin box counts from 1, as users do
  });
}

void ScanPanel::setScanCount(int count) {
  updating_ = true;
  slider_->setRange(0, std::max(0, count - 1));
  spin_->setRange(count > 0 ? 1 : 0, std::max(0, count));
  count_label_->setText(tr("of %1").arg(count));
  setEnabled(count > 0);
  updating_ = false;
}

void ScanPanel::setCurrent(int index, double timestamp_s, const QString& file_name) {
  updating_ = true;
  slider_->setValue(index);
  spin_->setValue(index + 1);
  time_label_->setText(tr("t = %1 s  %2").arg(timestamp_s, 0, 'f', 3).arg(file_name));
  updating_ = false;
}

}  // namespace wl::gui
