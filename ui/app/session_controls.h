#pragma once
// The left column of the session page before and during a session: the pickers
// (subject, exercise, controller, backend), "start from learned weights", Start,
// Pause/Resume and Stop. The pickers lock while a session runs, with the reason shown.
// (The emergency stop is the page's own: it must never be hidden with this panel.)
#include <QString>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace exo::ui {

class SessionControls : public QWidget {
    Q_OBJECT
  public:
    explicit SessionControls(QWidget* parent = nullptr);

    QComboBox* subjectPicker() const { return subject_; }
    QComboBox* exercisePicker() const { return exercise_; }
    QComboBox* controllerPicker() const { return controller_; }
    QComboBox* backendPicker() const { return backend_; }
    QCheckBox* weightsCheck() const { return weights_; }

    QString controllerKind() const;  // nn-itsm, berghuis, slotine-li, pd
    QString backendKey() const;      // sim, can-emulated, can:can0

    // `offer` empty: no set fits (the box is unchecked and disabled, `why` says so).
    void setWeightsOffer(const QString& offer, const QString& why);
    // Running: pickers locked (with the reason), Start off, Pause and Stop on.
    void setRunning(bool running, bool paused);
    void setStartReason(const QString& why_not);  // empty: Start may be pressed

  signals:
    void choicesChanged();
    void startRequested();
    void pauseToggled();
    void stopRequested();

  private:
    void addBackends();

    QComboBox* subject_ = nullptr;
    QComboBox* exercise_ = nullptr;
    QComboBox* controller_ = nullptr;
    QComboBox* backend_ = nullptr;
    QCheckBox* weights_ = nullptr;
    QLabel* weights_why_ = nullptr;
    QLabel* lock_reason_ = nullptr;
    QLabel* start_reason_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* pause_ = nullptr;
    QPushButton* stop_ = nullptr;
    bool running_ = false;
};

}  // namespace exo::ui
