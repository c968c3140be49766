#pragma once
// The Measurements dock: the project's measurements as a table (name, kind, value; the
// name renamed in place, one undo step), Delete (the button or the Delete key) and Copy
// (the selected rows, or all, as tab-separated text on the clipboard). Selecting a row
// highlights its measurement in the view. Below, for the result shown, the seed paper's
// characteristic lengths (Sec. 5: L, W, D above the waterline in the structure frame) and
// their ratios L/W and L/D as `waterline-cli evaluate` measured them (metrics.json,
// docs/metrics.md "Characteristic-ratio error"), beside the truth's; without metrics.json
// it says how to get them and gives the mesh's extent in the map frame.
#include <QWidget>

class QGroupBox;
class QLabel;
class QPushButton;
class QTableView;
class QTableWidget;

namespace wl::widgets {
class MeasurementOverlay;
}

namespace wl::gui {

class MeasurementModel;
struct ReconstructionResult;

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
  // The characteristic lengths of the result shown (from its folder's metrics.json);
  // clearResult hides them (no result shown).
  void showResult(const ReconstructionResult& result);
  void clearResult();

 private:
  void syncOverlay();

  MeasurementModel* model_;
  widgets::MeasurementOverlay* overlay_;
  QTableView* table_;
  QPushButton* delete_;
  QPushButton* copy_;
  QGroupBox* lengths_box_;
  QTableWidget* lengths_table_;
  QLabel* lengths_note_;
};

}  // namespace wl::gui
