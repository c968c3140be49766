#include "app/gui/preferences_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/language.hpp"

namespace wl::gui {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("preferencesDialog"));
  setWindowTitle(tr("Preferences"));
  language_ = new QComboBox(this);
  language_->setObjectName(QStringLiteral("languageCombo"));
  for (const auto& [code, name] : availableLanguages()) language_->addItem(name, code);
  language_->setCurrentIndex(std::max(0, language_->findData(savedLanguage())));
  auto* form = new QFormLayout;
  form->addRow(tr("&Language:"), language_);
  auto* note = new QLabel(tr("The language changes at the next start of Waterline "
                             "(waterline --lang CODE overrides it for one run)."),
                          this);
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &PreferencesDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note);
  layout->addWidget(buttons);
}

void PreferencesDialog::accept() {
  saveLanguage(language_->currentData().toString());
  QDialog::accept();
}

}  // namespace wl::gui
