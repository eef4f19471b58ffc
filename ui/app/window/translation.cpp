#include "ui/app/window/translation.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace exo::ui {
namespace {

// One translator of each kind per process: a second call (tests) replaces the first.
void removeTranslator(QTranslator*& translator) {
    if (translator == nullptr) return;
    QCoreApplication::removeTranslator(translator);
    delete translator;
    translator = nullptr;
}

QTranslator* installed(QTranslator* t) {
    QCoreApplication::installTranslator(t);
    return t;
}

}  // namespace

QStringList supportedLanguages() { return {QStringLiteral("en"), QStringLiteral("fr")}; }

bool installTranslation(QCoreApplication& app, const QString& language) {
    const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
    QLocale::setDefault(locale);
    static QTranslator* ours = nullptr;
    static QTranslator* qt = nullptr;
    removeTranslator(ours);
    removeTranslator(qt);
    if (locale.language() == QLocale::English) return true;
    // Qt's own words (the file dialog, standard buttons, a text field's menu), from Debian's
    // qt6-translations-l10n; without it they stay English and ours still load.
    auto* base = new QTranslator(&app);
    if (base->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                   QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        qt = installed(base);
    else
        delete base;
    auto* t = new QTranslator(&app);
    // The .qm files are embedded by qt_add_translations under :/i18n.
    if (!t->load(locale, QStringLiteral("exorehab"), QStringLiteral("_"),
                 QStringLiteral(":/i18n"))) {
        delete t;
        return false;
    }
    ours = installed(t);
    return true;
}

}  // namespace exo::ui
