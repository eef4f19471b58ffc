#include "ui/app/window/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QComboBox>
#include <QGuiApplication>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ui/app/accounts/current_user.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/server_changes.h"
#include "ui/app/device/device_page.h"
#include "ui/app/exercises/exercises_page.h"
#include "ui/app/history/history_page.h"
#include "ui/app/history/history_plots.h"
#include "ui/app/session/estop_button.h"
#include "ui/app/session/session_banner.h"
#include "ui/app/session/session_controls.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_plots.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/app_icon.h"
#include "ui/app/window/app_menus.h"
#include "ui/app/window/app_settings.h"
#include "ui/app/window/pending_rescue_import.h"
#include "ui/app/window/server_status.h"
#include "ui/app/window/window_access.h"

namespace exo::ui {

MainWindow::MainWindow(AppContext& context, QWidget* parent)
    : QMainWindow(parent), context_(context) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("ExoRehab"));
    setWindowIcon(applicationIcon());
    header_ = new QLabel(this);
    header_->setObjectName(QStringLiteral("headerLabel"));
    header_->setAccessibleName(tr("Current subject, exercise and backend"));
    QFont f = header_->font();
    f.setPointSizeF(f.pointSizeF() * 1.25);
    f.setBold(true);
    header_->setFont(f);
    header_->setTextFormat(Qt::PlainText);

    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("pageTabs"));
    tabs_->setAccessibleName(tr("Pages"));
    subjects_ = new SubjectsPage(context_, tabs_);
    exercises_ = new ExercisesPage(context_, tabs_);
    session_ = new SessionPage(context_, tabs_);
    history_ = new HistoryPage(context_, tabs_);
    tabs_->addTab(subjects_, tr("Subjects"));
    tabs_->addTab(exercises_, tr("Exercises"));
    tabs_->addTab(session_, tr("Session"));
    tabs_->addTab(history_, tr("History"));
    device_ = new DevicePage(context_, tabs_);
    tabs_->addTab(device_, tr("Device"));

    connect(subjects_, &SubjectsPage::subjectSelected, this, [this](const QString& code) {
        subject_ = code;
        if (!code.isEmpty()) exercises_->setCheckSubject(code);
        updateHeader();
    });
    connect(exercises_, &ExercisesPage::exerciseSelected, this, [this](const QString& name) {
        exercise_ = name;
        updateHeader();
    });

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->addWidget(header_);
    layout->addWidget(tabs_, 1);
    // Not in the layout: it floats over the header and tab rows (nothing moves when it shows).
    banner_ = new SessionBanner(*session_, *tabs_, *header_, central);
    setCentralWidget(central);
    if (const ServerChanges* server = context_.worker.serverChanges()) {
        statusBar()->addPermanentWidget(new ServerStatus(*server, this));
        // The window's own connection (the Session page's reads, a session's start) is opened
        // again once the server is heard again, never while it is away: a connect to an
        // unreachable host could hold the window for its timeout.
        connect(server, &ServerChanges::listeningChanged, this, [this](bool listening) {
            if (!listening) return;
            try {
                context_.database.reconnectIfLost();
            } catch (const std::exception& e) {
                statusBar()->showMessage(
                    tr("The clinic server is back, but this window could not connect: %1")
                        .arg(QString::fromUtf8(e.what())),
                    10000);
            }
        });
        new PendingRescueImport(context_, *server, *statusBar(), this);
    }
    addFileMenu(*this);
    buildEditMenu();
    buildViewMenu();
    addHelpMenu(*this);
    wireSessionPage();
    access_ = new WindowAccess(*this, context_);  // adds the Audit page
    exercise_ = exercises_->currentExerciseName();
    restoreSettings();  // the pages exist: the page that was open reopens
    updateHeader();
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("editMenu"));
    QAction* undo = context_.undo.createUndoAction(this, tr("Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = context_.undo.createRedoAction(this, tr("Redo"));
    redo->setObjectName(QStringLiteral("redoAction"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    // An undo or redo refused by the database (a subject who has had a session since).
    connect(&context_.worker, &DatabaseWorker::writeFailed, this,
            [this](const QString& what, const QString& error) {
                statusBar()->showMessage(tr("Could not %1: %2").arg(what, error), 10000);
            });
}

namespace {

QString viewKey(const CurrentUser& user) {
    return QStringLiteral("view/engineering/") +
           QString::fromStdString(user.signedIn() ? user.actor().user_name : std::string());
}

}  // namespace

void MainWindow::buildViewMenu() {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    QAction* engineering = view->addAction(tr("&Engineering view"));
    engineering->setObjectName(QStringLiteral("engineeringViewAction"));
    engineering->setCheckable(true);
    engineering->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+E")));
    engineering->setToolTip(
        tr("The controller's internals in the plots (u_NN, u_SM, ||s||, ||W_hat||), for the "
           "engineer; the therapist's view shows the angles, the errors and the torques"));
    connect(engineering, &QAction::toggled, this, [this](bool on) {
        if (context_.user.signedIn()) QSettings().setValue(viewKey(context_.user), on);
        applyView(on);
    });
    // Each user's own choice, from their login on; the therapist's view by default.
    const auto restore = [this, engineering] {
        engineering->setChecked(QSettings().value(viewKey(context_.user), false).toBool());
        applyView(engineering->isChecked());
    };
    connect(&context_.user, &CurrentUser::changed, this, restore);
    restore();
}

void MainWindow::applyView(bool engineering) {
    const PlotView view = engineering ? PlotView::Engineering : PlotView::Therapist;
    session_->plots()->setView(view);
    history_->plots()->setView(view);
}

void MainWindow::wireSessionPage() {
    // The header names the subject, exercise and backend chosen on the Session page.
    SessionControls* controls = session_->controls();
    const auto show_choices = [this, controls] {
        setBackend(controls->backendPicker()->currentText());
        if (!controls->subjectPicker()->currentText().isEmpty())
            setSubject(controls->subjectPicker()->currentText());
        if (!controls->exercisePicker()->currentText().isEmpty())
            setExercise(controls->exercisePicker()->currentText());
    };
    connect(controls, &SessionControls::choicesChanged, this, show_choices);
    show_choices();
    // The session's own recorder wrote its rows: the lists that show them are stale.
    connect(session_, &SessionPage::sessionEnded, this, [this] {
        context_.worker.announce(DatabaseWorker::Change::Sessions, 0);
        context_.worker.announce(DatabaseWorker::Change::Weights, 0);
    });
    // The station check and a session never run together: the one waits for the other.
    session_->setStartBlocker([this] { return device_->busyReason(); });
    device_->setSessionRunning([this] { return session_->sessionRunning(); });
    addEmergencyStopKeys(this, [this] { session_->emergencyStop(); });
    setCloseGuard([this] { return session_->sessionRunning(); },
                  [this](std::function<void()> stopped) { session_->stopThen(stopped); });
}

void MainWindow::setBackend(const QString& backend) {
    backend_ = backend;
    updateHeader();
}

void MainWindow::setSubject(const QString& code) {
    subject_ = code;
    updateHeader();
}

void MainWindow::setExercise(const QString& name) {
    exercise_ = name;
    updateHeader();
}

void MainWindow::updateHeader() {
    const QString none = tr("none");
    header_->setText(tr("Subject: %1   ·   Exercise: %2   ·   Backend: %3")
                         .arg(subject_.isEmpty() ? none : subject_,
                              exercise_.isEmpty() ? none : exercise_,
                              backend_.isEmpty() ? tr("not chosen") : backend_));
}

void MainWindow::setCloseGuard(std::function<bool()> session_running, StopSession stop) {
    session_running_ = std::move(session_running);
    stop_session_ = std::move(stop);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (close_confirmed_ || !session_running_ || !session_running_()) {
        saveSettings();
        event->accept();
        return;
    }
    event->ignore();
    if (close_question_ != nullptr) return;  // already asking
    close_question_ = new QMessageBox(QMessageBox::Warning, tr("A session is running"),
                                      tr("A session is running. Stop it smoothly (the arm returns "
                                         "to rest) and close ExoRehab?"),
                                      QMessageBox::NoButton, this);
    close_question_->setObjectName(QStringLiteral("closeWhileRunningQuestion"));
    auto* stop =
        close_question_->addButton(tr("Stop the session and close"), QMessageBox::AcceptRole);
    stop->setObjectName(QStringLiteral("stopAndCloseButton"));
    auto* keep =
        close_question_->addButton(tr("Keep the session running"), QMessageBox::RejectRole);
    keep->setObjectName(QStringLiteral("keepRunningButton"));
    close_question_->setDefaultButton(keep);
    close_question_->setAttribute(Qt::WA_DeleteOnClose);
    connect(close_question_, &QMessageBox::finished, this, [this, stop] {
        const bool confirmed = close_question_->clickedButton() == stop;
        close_question_ = nullptr;
        if (!confirmed) return;
        stop_session_([this] {
            close_confirmed_ = true;
            // Queued: `stopped` may be called from inside the session page's own slot.
            QTimer::singleShot(0, this, &QWidget::close);
        });
    });
    close_question_->open();
}

void MainWindow::restoreSettings() {
    const AppSettings settings;
    if (!restoreGeometry(settings.windowGeometry())) resize(1400, 900);
    fitScreen();
    subjects_->selectSubject(settings.subject());
    if (const QString exercise = settings.exercise(); !exercise.isEmpty()) {
        exercises_->selectExercise(exercise);
    }
    tabs_->setCurrentIndex(settings.lastPage());
}

void MainWindow::fitScreen() {
    // Never larger than the screen it opens on (a laptop's 1366x768), wherever it was saved.
    const QScreen* screen = QGuiApplication::screenAt(geometry().center());
    if (screen == nullptr) screen = QGuiApplication::primaryScreen();
    if (screen == nullptr) return;
    const QRect room = screen->availableGeometry();
    const QSize frame = frameGeometry().size() - geometry().size();  // title bar and borders
    const QSize most = room.size() - frame;
    if (width() <= most.width() && height() <= most.height()) return;
    resize(size().boundedTo(most));
    move(room.topLeft());
}

void MainWindow::saveSettings() const {
    AppSettings settings;
    settings.setWindowGeometry(saveGeometry());
    settings.setLastPage(tabs_->currentIndex());
    settings.setSubject(subject_);
    settings.setExercise(exercise_);
}

}  // namespace exo::ui
