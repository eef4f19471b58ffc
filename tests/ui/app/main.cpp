#include <QApplication>
#include <QTest>

#include "ui/app/window/translation.h"
#include "ui_app_tests.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::UiAppTests tests;
    return QTest::qExec(&tests, argc, argv);
}
