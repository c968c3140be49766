#pragma once
// The GUI's language: English (the sources' own), German (translations/waterline_de.ts), or
// the system's. Chosen by `waterline --lang CODE` for one run, else by Edit > Preferences
// (QSettings "language", from the next start on), else the system locale. The choice sets
// the default QLocale too, so numbers (%L1) follow it, and loads Qt's own translations of
// its dialogs' buttons.
#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <utility>
#include <vector>

namespace wl::gui {

// "system", "en", "de" with their names in their own language, in menu order.
std::vector<std::pair<QString, QString>> availableLanguages();
bool isKnownLanguage(const QString& code);

// The value of --lang CODE or --lang=CODE in argv (empty when absent): read before the
// option parser, since the parser's own help text is translated.
QString languageFromArguments(int argc, char** argv);

// The Preferences choice ("system" when unset or unknown), and saving it.
QString savedLanguage();
void saveLanguage(const QString& code);

// Sets the default locale for code ("system": the system locale) and installs the
// translators of that language into app. Returns false for an unknown code.
bool applyLanguage(QCoreApplication& app, const QString& code);

}  // namespace wl::gui
