#pragma once
// The Measurements dock: the project's measurements as a table (name, kind, value; the
// name renamed in place, one undo step), Delete (the button or the Delete key) and Copy
// (the selected rows, or all, as tab-separated text on the clipboard). Selecting a row
// highlights its measurement in the view.
#include <QWidget>

class QPushButton;
class QTableView;

namespace wl::widgets {
class MeasurementOverlay;
}

namespace wl::gui {

class MeasurementModel;

class MeasurementsPanel : public QWidget {
  Q_OBJECT
 public:
  MeasurementsPanel(MeasurementModel* model, widgets::MeasurementOverlay* overlay,
                    QWidget* parent = nullptr);

  QTableView* table() const { return table_; }
  // The selected rows, ascending.
  QList<int> selectedRows() const;
  void deleteSelected();
  void copySelected();

 private:
  void syncOverlay();

  MeasurementModel* model_;
  widgets::MeasurementOverlay* overlay_;
  QTableView* table_;
  QPushButton* delete_;
  QPushButton* copy_;
};

}  // namespace wl::gui
