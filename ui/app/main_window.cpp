#include "ui/app/main_window.h"

#include <QCloseEvent>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "ui/app/exercises_page.h"
#include "ui/app/history_page.h"
#include "ui/app/placeholder_page.h"
#include "ui/app/subjects_page.h"

namespace exo::ui {

MainWindow::MainWindow(AppContext& context, QWidget* parent)
    : QMainWindow(parent), context_(context) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("ExoRehab"));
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
    tabs_->addTab(subjects_, tr("Subjects"));
    tabs_->addTab(exercises_, tr("Exercises"));
    tabs_->addTab(new PlaceholderPage(QStringLiteral("sessionPage"), tr("Session"),
                                      tr("Running a session from this window is not available "
                                         "yet: the session page is being built. Until then, use "
                                         "exorehab-cli session run."),
                                      tabs_),
                  tr("Session"));
    tabs_->addTab(new HistoryPage(context_, tabs_), tr("History"));

    connect(subjects_, &SubjectsPage::subjectSelected, this, [this](const QString& code) {
        subject_ = code;
        if (!code.isEmpty()) exercises_->setCheckSubject(code);
        updateHeader();
    });
    connect(subjects_, &SubjectsPage::subjectsChanged, exercises_, &ExercisesPage::refresh);
    connect(exercises_, &ExercisesPage::exerciseSelected, this, [this](const QString& name) {
        exercise_ = name;
        updateHeader();
    });

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->addWidget(header_);
    layout->addWidget(tabs_, 1);
    setCentralWidget(central);
    exercise_ = exercises_->currentExerciseName();
    restoreSettings();
    updateHeader();
}

void MainWindow::replacePage(int index, QWidget* page, const QString& title) {
    QWidget* old = tabs_->widget(index);
    tabs_->removeTab(index);
    tabs_->insertTab(index, page, title);
    if (old != nullptr) old->deleteLater();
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
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) {
        resize(1400, 900);
    }
    subjects_->selectSubject(settings.value(QStringLiteral("choices/subject")).toString());
    const QString exercise = settings.value(QStringLiteral("choices/exercise")).toString();
    if (!exercise.isEmpty()) exercises_->selectExercise(exercise);
    tabs_->setCurrentIndex(settings.value(QStringLiteral("window/page"), 0).toInt());
}

void MainWindow::saveSettings() const {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/page"), tabs_->currentIndex());
    settings.setValue(QStringLiteral("choices/subject"), subject_);
    settings.setValue(QStringLiteral("choices/exercise"), exercise_);
}

}  // namespace exo::ui
