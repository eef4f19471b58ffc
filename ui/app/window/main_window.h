#pragma once
// The main window only assembles the pages (Subjects | Exercises | Session | History |
// Device),
// built once here, under a header naming the current subject, exercise and backend, with
// File (Quit), Edit (Undo/Redo of the pages' edits) and Help (the manual, About); WindowAccess adds
// who is logged in, the lock screen and the Audit page. It keeps its geometry, the open page and
// the last choices in AppSettings (restored once the pages exist), and asks before closing while a
// session runs.
#include <functional>

#include <QMainWindow>

#include "ui/app/common/app_context.h"

class QCloseEvent;
class QLabel;
class QMessageBox;
class QTabWidget;

namespace exo::ui {

class DevicePage;
class ExercisesPage;
class HistoryPage;
class SessionBanner;
class SessionPage;
class SubjectsPage;
class WindowAccess;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    // Calls `stopped` once the session has come to rest (it may take a few seconds).
    using StopSession = std::function<void(std::function<void()> stopped)>;

    explicit MainWindow(AppContext& context, QWidget* parent = nullptr);

    // `sessionRunning`: whether closing now would cut a session; `stop`: stops it
    // smoothly. The Session page's, unless a test sets its own.
    void setCloseGuard(std::function<bool()> session_running, StopSession stop);

    SubjectsPage* subjectsPage() const { return subjects_; }
    ExercisesPage* exercisesPage() const { return exercises_; }
    SessionPage* sessionPage() const { return session_; }
    HistoryPage* historyPage() const { return history_; }
    DevicePage* devicePage() const { return device_; }
    QTabWidget* pages() const { return tabs_; }
    // The running session over the other pages: its state and its emergency stop.
    SessionBanner* sessionBanner() const { return banner_; }
    // Who uses the window: the user bar, the lock screen, the Audit page.
    WindowAccess* access() const { return access_; }

    void setBackend(const QString& backend);
    // What the header names (the Subjects and Session pages both choose a subject).
    void setSubject(const QString& code);
    void setExercise(const QString& name);
    // The open "a session is running" question, if any (tests answer it).
    QMessageBox* closeQuestion() const { return close_question_; }

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildEditMenu();
    // View > Engineering view: the controller's internals in the plots, remembered per user.
    void buildViewMenu();
    void applyView(bool engineering);
    void wireSessionPage();
    void updateHeader();
    void restoreSettings();
    // Shrinks the window to the screen it is on when it is larger (never grows it).
    void fitScreen();
    void saveSettings() const;

    AppContext& context_;
    QTabWidget* tabs_ = nullptr;
    SubjectsPage* subjects_ = nullptr;
    ExercisesPage* exercises_ = nullptr;
    SessionPage* session_ = nullptr;
    HistoryPage* history_ = nullptr;
    DevicePage* device_ = nullptr;
    SessionBanner* banner_ = nullptr;
    WindowAccess* access_ = nullptr;
    QLabel* header_ = nullptr;
    QString subject_, exercise_, backend_;
    std::function<bool()> session_running_;
    StopSession stop_session_;
    QMessageBox* close_question_ = nullptr;
    bool close_confirmed_ = false;
};

}  // namespace exo::ui
