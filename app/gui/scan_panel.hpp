#pragma once
// The scan timeline: a slider and a spin box that pick the scan, and a label with its
// file name and timestamp. Emits scanRequested() when the user moves either.
#include <QWidget>

class QLabel;
class QSlider;
class QSpinBox;

namespace wl::gui {

class ScanPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ScanPanel(QWidget* parent = nullptr);

  void setScanCount(int count);
  // Shows index without emitting scanRequested().
  void setCurrent(int index, double timestamp_s, const QString& file_name);
  QSlider* slider() const { return slider_; }
  QSpinBox* spinBox() const { return spin_; }
  QLabel* timestampLabel() const { return time_label_; }

 signals:
  void scanRequested(int index);

 private:
  QSlider* slider_;
  QSpinBox* spin_;
  QLabel* count_label_;
  QLabel* time_label_;
  bool updating_ = false;
};

}  // namespace wl::gui
