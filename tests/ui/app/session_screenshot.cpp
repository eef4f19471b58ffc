// exorehab_ui_session_screenshot OUT.png [SECONDS [CONFIG [estop]]]: the main window on the
// Session page over a fresh database: idle before the first session (OUT-idle.png), a paced
// simulator session of the paper protocol running, saved as PNG after SECONDS (default 12),
// after the end (OUT-end.png; with `estop`, the emergency stop is pressed at SECONDS), and
// after "New session" (OUT-new.png). Run it under xvfb-run. Not a test: it asserts nothing.
#include <cstdio>

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>

#include "ui/app/session/session_page.h"
#include "ui/app/window/translation.h"
#include "ui_app_fixture.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: exorehab_ui_session_screenshot OUT.png [SECONDS [CONFIG [estop|run "
                     "[en|fr]]]]\n");
        return 2;
    }
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-screenshots"));
    exo::ui::installTranslation(app,
                                argc > 5 ? QString::fromLocal8Bit(argv[5]) : QStringLiteral("en"));
    const QString out = QString::fromLocal8Bit(argv[1]);
    const int wait_ms = argc > 2 ? std::atoi(argv[2]) * 1000 : 12000;

    exo::ui::test::UiAppFixture fixture;
    fixture.setUp();
    exo::ui::test::addSubjectWithElbowRange(fixture.database(), "P-0042");
    exo::ui::MainWindow& w = fixture.window();
    w.resize(1580, 960);
    exo::ui::SessionPage* page = w.sessionPage();
    w.pages()->setCurrentWidget(page);
    if (argc > 3) page->setConfigPath(QString::fromLocal8Bit(argv[3]));
    page->refresh();
    QTest::qWait(200);
    const auto save = [&w, &out](const char* suffix) {
        QString path = out;
        path.replace(QStringLiteral(".png"), QString::fromLatin1(suffix) + QStringLiteral(".png"));
        w.grab().save(path);
        std::printf("saved %s\n", qPrintable(path));
    };
    save("-idle");
    page->findChild<QPushButton*>(QStringLiteral("sessionStartButton"))->click();
    QTest::qWait(wait_ms);
    w.grab().save(out);
    std::printf("saved %s\n", qPrintable(out));
    if (argc > 4 && QByteArray(argv[4]) == "estop")
        page->findChild<QPushButton*>(QStringLiteral("sessionEmergencyStopButton"))->click();
    QElapsedTimer t;
    t.start();
    while (page->sessionRunning() && t.elapsed() < 120000) QTest::qWait(100);
    QTest::qWait(300);
    save("-end");
    page->findChild<QPushButton*>(QStringLiteral("sessionNewButton"))->click();
    QTest::qWait(300);
    save("-new");
    fixture.tearDown();
    return 0;
}
