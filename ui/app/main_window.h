#pragma once
// The main window only assembles the pages (Subjects | Exercises | Session | History)
// under a header naming the current subject, exercise and backend. It keeps its
// geometry and the last choices in QSettings, and asks before closing while a session
// runs (the session page tells it through setCloseGuard).
#include <functional>

#include <QMainWindow>

#include "ui/app/app_context.h"

class QCloseEvent;
class QLabel;
class QMessageBox;
class QTabWidget;

namespace exo::ui {

class ExercisesPage;
class SubjectsPage;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    // Calls `stopped` once the session has come to rest (it may take a few seconds).
    using StopSession = std::function<void(std::function<void()> stopped)>;

    explicit MainWindow(AppContext& context, QWidget* parent = nullptr);

    // `sessionRunning`: whether closing now would cut a session; `stop`: stops it
    // smoothly. Until set, the window closes without asking.
    void setCloseGuard(std::function<bool()> session_running, StopSession stop);

    SubjectsPage* subjectsPage() const { return subjects_; }
    ExercisesPage* exercisesPage() const { return exercises_; }
    QTabWidget* pages() const { return tabs_; }
    // Replaces the placeholder at `index` (Session: 2, History: 3) with the real page.
    void replacePage(int index, QWidget* page, const QString& title);

    void setBackend(const QString& backend);
    // What the header names (the Subjects and Session pages both choose a subject).
    void setSubject(const QString& code);
    void setExercise(const QString& name);
    // The open "a session is running" question, if any (tests answer it).
    QMessageBox* closeQuestion() const { return close_question_; }

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void updateHeader();
    void restoreSettings();
    void saveSettings() const;

    AppContext& context_;
    QTabWidget* tabs_ = nullptr;
    SubjectsPage* subjects_ = nullptr;
    ExercisesPage* exercises_ = nullptr;
    QLabel* header_ = nullptr;
    QString subject_, exercise_, backend_;
    std::function<bool()> session_running_;
    StopSession stop_session_;
    QMessageBox* close_question_ = nullptr;
    bool close_confirmed_ = false;
};

}  // namespace exo::ui
