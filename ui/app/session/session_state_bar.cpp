#include "ui/app/session/session_state_bar.h"

#include <algorithm>
#include <cmath>

#include <QHBoxLayout>
#include <QLabel>
#include <QPalette>

namespace exo::ui {
namespace {

QLabel* barLabel(const QString& name, const QString& accessible, double scale, QWidget* parent) {
    auto* l = new QLabel(parent);
    l->setObjectName(name);
    l->setAccessibleName(accessible);
    l->setTextFormat(Qt::PlainText);
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * scale);
    f.setBold(true);
    l->setFont(f);
    return l;
}

struct Look {
    const char* key;
    QString words;
    const char* background;
};

Look lookOf(SessionState s) {
    switch (s) {
        case SessionState::Idle:
            return {"idle", SessionStateBar::tr("IDLE"), "#6b6b6b"};
        case SessionState::Preparing:
            return {"preparing", SessionStateBar::tr("PREPARING"), "#1f5fa8"};
        case SessionState::Running:
            return {"running", SessionStateBar::tr("RUNNING"), "#1e7b34"};
        case SessionState::Pausing:
            return {"pausing", SessionStateBar::tr("PAUSING"), "#a86a00"};
        case SessionState::Paused:
            return {"paused", SessionStateBar::tr("PAUSED"), "#a86a00"};
        case SessionState::Stopping:
            return {"stopping", SessionStateBar::tr("STOPPING (returning to rest)"), "#1f5fa8"};
        case SessionState::Completed:
            return {"completed", SessionStateBar::tr("COMPLETED"), "#4f7262"};
        case SessionState::Aborted:
            return {"aborted", SessionStateBar::tr("ABORTED"), "#b3161b"};
        case SessionState::Approaching:
            return {"approaching", SessionStateBar::tr("MOVING TO THE START POSITION"), "#1f5fa8"};
        case SessionState::EndedEarly:
            return {"ended_early", SessionStateBar::tr("ENDED EARLY (fault), back at rest"),
                    "#a8461f"};
    }
    return {"idle", SessionStateBar::tr("IDLE"), "#6b6b6b"};
}

}  // namespace

SessionStateBar::SessionStateBar(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("sessionStateBar"));
    setAccessibleName(tr("Session state"));
    setAutoFillBackground(true);
    state_ = barLabel(QStringLiteral("sessionStateLabel"), tr("Session state"), 1.8, this);
    state_->setWordWrap(true);
    time_ = barLabel(QStringLiteral("sessionTimeLabel"), tr("Elapsed and total time"), 1.8, this);
    session_ = barLabel(QStringLiteral("sessionIdLabel"), tr("Session number"), 1.2, this);
    warm_ = barLabel(QStringLiteral("sessionWarmStartLabel"), tr("Warm start"), 1.2, this);
    drives_ = barLabel(QStringLiteral("sessionDrivesLabel"), tr("Drive states"), 1.2, this);
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(14, 8, 14, 8);
    row->addWidget(state_, 3);
    row->addWidget(time_);
    row->addSpacing(24);
    row->addWidget(drives_, 2);
    row->addWidget(session_);
    row->addSpacing(16);
    row->addWidget(warm_);
    reset();
}

void SessionStateBar::reset() {
    setState(SessionState::Idle);
    clearPlan();
    setSessionId(0);
    setWarmStart({});
    setDrives({});
}

void SessionStateBar::setState(SessionState state, const QString& reason) {
    const Look look = lookOf(state);
    const bool says_why = state == SessionState::Aborted || state == SessionState::EndedEarly;
    setLook(look.key, look.words, look.background, says_why ? reason : QString());
}

void SessionStateBar::setEnded(db::SessionStatus status, const QString& reason) {
    switch (status) {
        case db::SessionStatus::Completed:
            setState(SessionState::Completed);
            return;
        case db::SessionStatus::Stopped:
            // The therapist's Stop: the arm is at rest, the exercise was not all given.
            setLook("stopped", tr("STOPPED, back at rest"), "#56677a", QString());
            return;
        case db::SessionStatus::EndedEarly:
            setState(SessionState::EndedEarly, reason);
            return;
        default:
            setState(SessionState::Aborted, reason);
            return;
    }
}

void SessionStateBar::setLook(const char* key, const QString& words, const char* background,
                              const QString& reason) {
    key_ = QString::fromLatin1(key);
    state_->setText(
        reason.isEmpty() ? words : tr("%1: %2", "the state, then why it ended").arg(words, reason));
    // The palette, not a style sheet: white on the state's colour, whatever the style.
    QPalette p = palette();
    p.setColor(QPalette::Window, QColor(QString::fromLatin1(background)));
    p.setColor(QPalette::WindowText, Qt::white);
    setPalette(p);
}

QString SessionStateBar::stateText() const { return state_->text(); }

QString SessionStateBar::timeText(double seconds) {
    const long total = seconds > 0.0 ? std::lround(std::floor(seconds)) : 0;
    return QStringLiteral("%1:%2")
        .arg(total / 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
}

void SessionStateBar::setTimes(double elapsed_s, double total_s, double rest_s, double approach_s,
                               double pause_s) {
    QString text = tr("%1 / %2 (%3 left)")
                       .arg(timeText(elapsed_s), timeText(total_s),
                            timeText(std::max(0.0, std::floor(total_s) - std::floor(elapsed_s))));
    // Each phase's own time only while the bar shows that phase: none outlives it.
    const bool pausing = key_ == QLatin1String("pausing") || key_ == QLatin1String("paused");
    if (rest_s > 0.0 && key_ != QLatin1String("approaching") && !pausing)
        text += QLatin1Char('\n') + tr("return to rest %1").arg(timeText(rest_s));
    else if (pause_s > 0.0 && pausing)
        text += QLatin1Char('\n') + tr("paused for %1").arg(timeText(pause_s));
    else if (approach_s > 0.0 && key_ == QLatin1String("approaching"))
        text += QLatin1Char('\n') + tr("to the start position %1").arg(timeText(approach_s));
    time_->setText(text);
}

void SessionStateBar::setEndTimes(const QString& given, double rest_s) {
    time_->setText(rest_s > 0.0
                       ? given + QLatin1Char('\n') + tr("return to rest %1").arg(timeText(rest_s))
                       : given);
}

void SessionStateBar::setPlan(double approach_s, double exercise_s) {
    // Whole seconds, rounded up: "about 3 s" should not be over before it is read.
    const auto approach = static_cast<int>(std::ceil(approach_s - 1e-9));
    time_->setText(tr("Ready: about %1 s to the start position,").arg(approach) +
                   QLatin1Char('\n') + tr("then %1 of exercise").arg(timeText(exercise_s)));
}

void SessionStateBar::clearPlan() { time_->setText(tr("nothing to start yet")); }

void SessionStateBar::setSessionId(long long id) {
    // Not yet recorded (idle, preparing): Start makes a new one, whatever came before.
    session_->setText(id > 0 ? tr("session #%1").arg(id) : tr("new session"));
}

void SessionStateBar::setWarmStart(const QString& text) {
    warm_->setText(text.isEmpty() ? tr("warm start: no") : tr("warm start: %1").arg(text));
}

void SessionStateBar::setDrives(const QString& text) { drives_->setText(text); }

QString SessionStateBar::timesShown() const { return time_->text(); }

}  // namespace exo::ui
