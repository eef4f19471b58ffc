#include "ui/app/translation.h"

#include <QCoreApplication>
#include <QLocale>
#include <QTranslator>

namespace exo::ui {

QStringList supportedLanguages() { return {QStringLiteral("en"), QStringLiteral("fr")}; }

bool installTranslation(QCoreApplication& app, const QString& language) {
    const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
    QLocale::setDefault(locale);
    // One translator per process: a second call (tests) replaces the first.
    static QTranslator* translator = nullptr;
    if (translator != nullptr) {
        QCoreApplication::removeTranslator(translator);
        delete translator;
        translator = nullptr;
    }
    if (locale.language() == QLocale::English) return true;
    auto* t = new QTranslator(&app);
    // The .qm files are embedded by qt_add_translations under :/i18n.
    if (!t->load(locale, QStringLiteral("exorehab"), QStringLiteral("_"),
                 QStringLiteral(":/i18n"))) {
        delete t;
        return false;
    }
    QCoreApplication::installTranslator(t);
    translator = t;
    return true;
}

}  // namespace exo::ui
