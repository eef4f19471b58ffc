#pragma once
// The left column of the session page before and during a session: the pickers
// (subject, exercise, controller, backend), "start from learned weights" (the latest set
// of a completed or stopped session by default; a set of an unfinished session only when picked on
// purpose, marked as such), Start, Pause/Resume and Stop. The pickers lock while a session
// runs, with the reason shown.
// (The emergency stop is the page's own: it must never be hidden with this panel.)
#include <cstdint>

#include <QList>
#include <QString>
#include <QWidget>

#include "db/weights_choice.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace exo::ui {

// A learned set the session may start from.
struct WeightsItem {
    int version = 0;
    std::int64_t session_id = 0;  // the session that learned it
    bool completed = false;       // false: only on purpose
    QString status;               // that session's end, in words
    QString saved;                // when, in words
};

class SessionControls : public QWidget {
    Q_OBJECT
  public:
    explicit SessionControls(QWidget* parent = nullptr);

    QComboBox* subjectPicker() const { return subject_; }
    QComboBox* exercisePicker() const { return exercise_; }
    QComboBox* controllerPicker() const { return controller_; }
    QComboBox* backendPicker() const { return backend_; }
    QCheckBox* weightsCheck() const { return weights_; }
    QComboBox* weightsPicker() const { return weights_pick_; }

    QString controllerKind() const;  // nn-itsm, berghuis, slotine-li, pd (assessment-pd)
    QString backendKey() const;      // sim, can-emulated, can:can0

    // `items`: the completed session's set first when there is one (then the box is
    // checked), then those of unfinished sessions; empty: no set fits (the box is
    // unchecked and disabled).
    void setWeightsChoices(const QList<WeightsItem>& items);
    // What Start uses: from scratch, the latest completed set, or the picked session's.
    db::WeightsChoice weightsChoice() const;
    // The set Start would use, in words ("v1 of session #3"); empty: from scratch.
    QString weightsChosenText() const;
    // The assessment is chosen: the controller reads as its own fixed-gain one, locked, and
    // no learned weights are offered (it starts from none and saves none).
    void setAssessment(bool chosen);
    // Running: pickers locked (with the reason), Start off, Pause and Stop on.
    void setRunning(bool running, bool paused);
    void setStartReason(const QString& why_not);  // empty: Start may be pressed

  signals:
    void choicesChanged();
    void weightsChanged();  // ticked, unticked, another set picked or offered
    void startRequested();
    void pauseToggled();
    void stopRequested();

  private:
    void explainController();
    void addBackends();
    void showWeightsPick();

    QComboBox* subject_ = nullptr;
    QComboBox* exercise_ = nullptr;
    QComboBox* controller_ = nullptr;
    QComboBox* backend_ = nullptr;
    QCheckBox* weights_ = nullptr;
    QComboBox* weights_pick_ = nullptr;
    QList<WeightsItem> weights_items_;
    QLabel* weights_why_ = nullptr;
    QLabel* controller_info_ = nullptr;  // what the chosen controller does, in one line
    QLabel* lock_reason_ = nullptr;
    QLabel* start_reason_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* pause_ = nullptr;
    QPushButton* stop_ = nullptr;
    bool running_ = false;
    bool assessment_ = false;
    int chosen_controller_ = 0;  // the one picked before the assessment took its place
};

}  // namespace exo::ui
