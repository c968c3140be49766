#pragma once
// Edit > Preferences: the settings that belong to the user, not to a project (QSettings):
// the GUI's language, applied from the next start (Qt widgets do not re-translate their
// texts in place).
#include <QDialog>

class QComboBox;

namespace wl::gui {

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(QWidget* parent = nullptr);
  // Saves the choices (the dialog's OK).
  void accept() override;

 private:
  QComboBox* language_;
};

}  // namespace wl::gui
