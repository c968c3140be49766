#include "app/gui/language.hpp"

#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>
#include <cstring>

namespace wl::gui {
namespace {
const char* const kSettingsKey = "language";
}

std::vector<std::pair<QString, QString>> availableLanguages() {
  return {{QStringLiteral("system"), QCoreApplication::translate("language", "System language")},
          {QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("de"), QStringLiteral("Deutsch")}};
}

bool isKnownLanguage(const QString& code) {
  for (const auto& [c, name] : availableLanguages())
    if (c == code) return true;
  return false;
}

QString languageFromArguments(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--lang") == 0 && i + 1 < argc)
      return QString::fromLocal8Bit(argv[i + 1]);
    if (std::strncmp(argv[i], "--lang=", 7) == 0) return QString::fromLocal8Bit(argv[i] + 7);
  }
  return {};
}

QString savedLanguage() {
  const QString code = QSettings().value(QLatin1String(kSettingsKey)).toString();
  return isKnownLanguage(code) ? code : QStringLiteral("system");
}

void saveLanguage(const QString& code) {
  QSettings().setValue(QLatin1String(kSettingsKey),
                       isKnownLanguage(code) ? code : QStringLiteral("system"));
}

bool applyLanguage(QCoreApplication& app, const QString& code) {
  if (!isKnownLanguage(code)) return false;
  const QLocale locale = code == QLatin1String("system") ? QLocale::system() : QLocale(code);
  QLocale::setDefault(locale);
  // English is the sources' language: no translator (a German system's Qt dialogs would
  // otherwise speak German beside an English window).
  if (locale.language() == QLocale::English) return true;
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt);
  auto* ours = new QTranslator(&app);
  if (ours->load(locale, QStringLiteral("waterline"), QStringLiteral("_"),
                 QStringLiteral(":/i18n")))
    QCoreApplication::installTranslator(ours);
  return true;
}

}  // namespace wl::gui
