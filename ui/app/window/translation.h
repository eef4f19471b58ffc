#pragma once
// The interface language: the system locale's, or the one --lang names.
#include <QString>

class QCoreApplication;

namespace exo::ui {

// Installs the translation for `language` ("en", "fr"; empty: the system locale's) into
// `app`, with Qt's own (qtbase) where the system has it, and makes it the default QLocale
// (numbers, decimal comma). Returns false when there is no ExoRehab translation for that
// language (English is then shown).
bool installTranslation(QCoreApplication& app, const QString& language);

// The languages --lang accepts.
QStringList supportedLanguages();

}  // namespace exo::ui
