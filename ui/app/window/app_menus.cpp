#include "ui/app/window/app_menus.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

#include "ui/app/window/about_box.h"
#include "ui/app/window/manual_dialog.h"

namespace exo::ui {

void addFileMenu(QMainWindow& window) {
    QMenu* file = window.menuBar()->addMenu(QMainWindow::tr("&File"));
    file->setObjectName(QStringLiteral("fileMenu"));
    QAction* quit = file->addAction(QMainWindow::tr("&Quit"));
    quit->setObjectName(QStringLiteral("quitAction"));
    quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
    quit->setMenuRole(QAction::QuitRole);
    // close(), not qApp->quit(): the window's close asks while a session runs and stops it.
    QObject::connect(quit, &QAction::triggered, &window, [&window] { window.close(); });
}

void addHelpMenu(QMainWindow& window) {
    QMenu* help = window.menuBar()->addMenu(QMainWindow::tr("&Help"));
    help->setObjectName(QStringLiteral("helpMenu"));
    QAction* manual = help->addAction(QMainWindow::tr("Therapist's &manual"));
    manual->setObjectName(QStringLiteral("manualAction"));
    manual->setShortcut(QKeySequence::HelpContents);
    QObject::connect(manual, &QAction::triggered, &window, [&window] { showManual(&window); });
    help->addSeparator();
    QAction* about = help->addAction(QMainWindow::tr("&About ExoRehab"));
    about->setObjectName(QStringLiteral("aboutAction"));
    about->setMenuRole(QAction::AboutRole);
    QObject::connect(about, &QAction::triggered, &window, [&window] { showAboutBox(&window); });
}

}  // namespace exo::ui
