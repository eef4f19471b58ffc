#pragma once
// The bar across the top of the session page: the state in plain words and colour
// (idle grey, running green, paused amber, stopping blue, completed green-grey, aborted
// red with the reason on the bar), elapsed / total time, the session id, warm start.
// Idle, the time part says what Start would run: the move to the start position, then the
// exercise's length.
#include <QString>
#include <QWidget>

#include "core/runtime/session_types.h"
#include "db/session_repository.h"

class QLabel;

namespace exo::ui {

class SessionStateBar : public QWidget {
    Q_OBJECT
  public:
    explicit SessionStateBar(QWidget* parent = nullptr);

    // `reason`: shown on the bar when aborted or ended early.
    void setState(SessionState state, const QString& reason = {});
    // The session has ended with this status (stopped reads STOPPED, not the loop's last
    // state); `reason` as for setState.
    void setEnded(db::SessionStatus status, const QString& reason = {});
    // The exercise's clock and planned length; `rest_s` > 0 adds the return to rest, else
    // `pause_s` > 0 the pause going on, else `approach_s` > 0 the move to the start position,
    // each only while the state set last is that phase (call setState first).
    void setTimes(double elapsed_s, double total_s, double rest_s, double approach_s = 0.0,
                  double pause_s = 0.0);
    // Once ended: the exercise given of the planned ("00:06 of 00:40", `given`: nothing is
    // left to count down), and the return to rest's time when there was one.
    void setEndTimes(const QString& given, double rest_s);
    // Idle: about `approach_s` to the start position, then `exercise_s` of exercise.
    void setPlan(double approach_s, double exercise_s);
    void clearPlan();  // idle with nothing that could start
    // Idle and empty, as before any session: no session, no warm start, no drive states.
    void reset();
    void setSessionId(long long id);  // <= 0: not yet recorded ("new session")
    // What the session starts (idle: would start) from; empty: from scratch.
    void setWarmStart(const QString& text);
    void setDrives(const QString& text);

    QString stateText() const;
    QString timesShown() const;  // the time part as shown (elapsed / total, the plan)
    // The state as a stable word for tests: idle, running, paused, stopping, completed, ...
    QString stateKey() const { return key_; }

    static QString timeText(double seconds);  // mm:ss

  private:
    void setLook(const char* key, const QString& words, const char* background,
                 const QString& reason);

    QLabel* state_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* session_ = nullptr;
    QLabel* warm_ = nullptr;
    QLabel* drives_ = nullptr;
    QString key_ = QStringLiteral("idle");
};

}  // namespace exo::ui
