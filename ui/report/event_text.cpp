#include "ui/report/event_text.h"

#include <cmath>

#include <QLocale>

#include "core/runtime/session_types.h"
#include "ui/report/event_clock_text.h"
#include "ui/report/report_format.h"

namespace exo::ui {
namespace {

namespace rf = report_format;

QString number(double value, int decimals) { return rf::fixed(value, decimals); }

QString degrees(double rad) { return rf::fixed(rad, 1, rf::kDegreesPerRadian); }

QString milliseconds(double s) { return rf::fixed(s, 0, 1e3); }

// "Shoulder" or "Elbow", or empty when the event names no joint.
QString jointName(const std::optional<int>& joint) {
    if (!joint) return {};
    return *joint == 0 ? EventText::tr("Shoulder") : EventText::tr("Elbow");
}

QString stateChange(SessionState from, SessionState to,
                    const std::optional<db::StopCause>& after_stop) {
    const bool was_paused = from == SessionState::Paused || from == SessionState::Pausing;
    switch (to) {
        case SessionState::Approaching:
            return was_paused ? EventText::tr("Resumed")
                              : EventText::tr("Moving the arm to the start position");
        case SessionState::Running:
            return was_paused ? EventText::tr("Resumed") : EventText::tr("Exercise started");
        case SessionState::Pausing:
            // The therapist's Pause, when pressed: the hold it slows to is no news.
            return was_paused ? QString() : EventText::tr("Paused");
        case SessionState::Stopping:
            if (from == SessionState::Running && !after_stop)
                return EventText::tr("Exercise finished: returning to rest");
            return EventText::tr("Stopped: returning to rest");
        case SessionState::Completed:
            if (!after_stop || *after_stop == db::StopCause::AssessmentDone)
                return EventText::tr("Session completed: the arm is at rest");
            if (*after_stop == db::StopCause::Therapist || *after_stop == db::StopCause::Unknown)
                return EventText::tr("Session stopped: the arm is at rest");
            return EventText::tr("Session ended early: the arm is back at rest");
        case SessionState::EndedEarly:
            return EventText::tr("Session ended early: the arm is back at rest");
        case SessionState::Idle:
        case SessionState::Preparing:
        case SessionState::Paused:
        case SessionState::Aborted:  // the safe state event says it
            return {};
    }
    return {};
}

QString nonFinite(double which) {
    switch (static_cast<NonFiniteSignal>(std::lround(which))) {
        case NonFiniteSignal::Position:
            return EventText::tr("Invalid joint position measured (not a number)");
        case NonFiniteSignal::Velocity:
            return EventText::tr("Invalid joint velocity measured (not a number)");
        case NonFiniteSignal::Desired:
            return EventText::tr("Invalid desired position (not a number)");
        case NonFiniteSignal::Torque:
            return EventText::tr("Invalid torque from the controller (not a number)");
    }
    return EventText::tr("Invalid value (not a number)");
}

QString hardwareFault(const db::StoredEvent& e) {
    const long code = std::lround(e.value1);
    const QString where = e.joint ? EventText::tr("Drive fault (%1)").arg(jointName(e.joint))
                                  : EventText::tr("Drive fault");
    return code != 0 ? EventText::tr("%1, error code 0x%2")
                           .arg(where, QString::number(code, 16).toUpper())
                     : where;
}

}  // namespace

QString EventText::stop(db::StopCause by) {
    switch (by) {
        case db::StopCause::Unknown:
        case db::StopCause::Therapist:
            return tr("Stopped by the therapist");
        case db::StopCause::RecordingFailed:
            return tr("Stopped by the application: the recording failed");
        case db::StopCause::WindowSilent:
            return tr("Stopped by the application: its window stopped responding");
        case db::StopCause::Quit:
            return tr("Stopped by the application: it was closed during the session");
        case db::StopCause::AssessmentDone:
            return tr("Assessment finished: returning to rest");
    }
    return tr("Stopped by the therapist");
}

QString EventText::event(const db::StoredEvent& e, const std::optional<db::StopCause>& after_stop) {
    const double v1 = e.value1, v2 = e.value2;
    switch (static_cast<EventCode>(e.code)) {
        case EventCode::StateChanged:
            return stateChange(static_cast<SessionState>(std::lround(v1)),
                               static_cast<SessionState>(std::lround(v2)), after_stop);
        case EventCode::SafeStateReached:
            if (v1 < 0.0)
                return tr("Safe state: the drives were not enabled, the brakes stayed on");
            if (v1 > 0.0) {
                return tr("Safe state: current off at once, amplifiers off, brakes commanded on "
                          "(holding after %1 ms)")
                    .arg(milliseconds(v1));
            }
            return tr("Safe state: no current, amplifiers off, brakes on");
        case EventCode::BrakesReleased:
            return tr("Drives enabled and brakes released after %1 ms: the arm is held")
                .arg(milliseconds(v1));
        case EventCode::HoldReleased:
            return tr("The controller carries the arm on its own");
        case EventCode::StopRequested:
            return stop(db::stopCauseOf(v1));
        case EventCode::StartRefused:
            return tr("The session could not start: %1").arg(QString::fromStdString(e.message));
        case EventCode::PositionLimit:
            if (!e.joint) {
                return tr("The arm moved %1° before the approach began (limit %2°): the planned "
                          "approach no longer starts where it is")
                    .arg(degrees(v1), degrees(v2));
            }
            return tr("%1 beyond its range of motion: %2° (limit %3°)")
                .arg(jointName(e.joint), degrees(v1), degrees(v2));
        case EventCode::VelocityLimit:
            return tr("%1 too fast: %2°/s (limit %3°/s)")
                .arg(jointName(e.joint), degrees(std::fabs(v1)), degrees(v2));
        case EventCode::TorqueSaturation:
            return tr("Torque at the motor's limit for %1 cycles in a row (limit %2)")
                .arg(std::lround(v1))
                .arg(std::lround(v2));
        case EventCode::TrackingError:
            return tr("%1 off its path by %2° (limit %3°)")
                .arg(jointName(e.joint), degrees(std::fabs(v1)), degrees(v2));
        case EventCode::NonFinite:
            return nonFinite(v1);
        case EventCode::HardwareFault:
            return hardwareFault(e);
        case EventCode::Overruns:
            return tr("Control cycles missed their deadline");
        case EventCode::CommandWatchdog:
            return tr("The application did not answer for %1 s (limit %2 s)")
                .arg(number(v1, 2), number(v2, 2));
        case EventCode::EmergencyStop:
            return tr("Emergency stop");
        case EventCode::ControlStall:
            return tr("%1: %2", "a stall, then what to do")
                .arg(tr("The control loop was held for %1 ms (warning above %2 ms)")
                         .arg(milliseconds(v1), milliseconds(v2)),
                     stallAdvice());
        case EventCode::ControlGap:
            return tr("The control loop was held for %1 ms (limit %2 ms)")
                .arg(milliseconds(v1), milliseconds(v2));
        case EventCode::MissedDeadlines:
            return tr("%1 % of the last second's control deadlines were missed (limit %2 %)")
                .arg(number(v1 * 100.0, 0), number(v2 * 100.0, 0));
        case EventCode::WindowSilent:
            return tr("The application window stopped responding for %1 s (limit %2 s)")
                .arg(number(v1, 1), number(v2, 1));
        case EventCode::TelemetryDropped:
            return tr("Samples were not recorded");
        case EventCode::WriteFailed:
            return tr("The recording failed");
    }
    return QString::fromStdString(e.message);  // a code this build does not know
}

QString EventText::stallAdvice() {
    // A stall is the computer busy elsewhere: what the therapist can do about it.
    return tr(
        "the computer was busy; close other programs, and run the station check on the "
        "Device page to see whether real-time scheduling is in effect");
}

QString EventText::line(const services::EventLine& line, const TimeText& time) {
    if (line.stalls > 1) {
        return tr("%1: %2", "a stall, then what to do")
            .arg(tr("%1 stalls of the control loop from %2 to %3, the longest %4 ms")
                     .arg(line.stalls)
                     .arg(time(line.event.time, line.event.t), time(line.last_time, line.last_t),
                          milliseconds(line.longest_s)),
                 stallAdvice());
    }
    return event(line.event, line.after_stop);
}

QString EventText::endReason(const std::optional<db::EndCause>& cause,
                             const std::optional<std::string>& stored) {
    if (!cause) return QString::fromStdString(stored.value_or(""));
    db::StoredEvent e;
    e.code = cause->event_code;
    e.t = cause->t;
    e.joint = cause->joint;
    e.value1 = cause->value1;
    e.value2 = cause->value2;
    e.message = stored.value_or("");
    // Schema 10 keeps the exercise's clock tau at the end in t (before: the session time).
    const QString at = EventClockText::clock(cause->t);
    const QString of =
        tr("at %1 of %2", "the exercise time delivered, then planned")
            .arg(EventClockText::clock(cause->value1), EventClockText::clock(cause->value2));
    switch (cause->code) {
        case db::EndCode::Completed:
            return tr("Completed");
        case db::EndCode::SafeState:
            return tr("%1 (at %2): safe state").arg(event(e), at);
        case db::EndCode::EndedEarly:
            return tr("Ended early: %1 (at %2); the arm was returned to rest").arg(event(e), at);
        case db::EndCode::Stopped:
            return tr("Stopped by the therapist %1; the arm was returned to rest").arg(of);
        case db::EndCode::RecordingFailed:
            if (cause->value2 <= 0.0) return tr("Ended early: the recording failed");
            return tr("Ended early: the recording failed, %1; the arm was returned to rest")
                .arg(of);
        case db::EndCode::WindowSilent:
            return tr("Ended early: the application window stopped responding, %1; the arm "
                      "was returned to rest")
                .arg(of);
        case db::EndCode::Quit:
            return tr("Ended early: the application was closed during the session, %1; the arm "
                      "was returned to rest")
                .arg(of);
        case db::EndCode::RuntimeFailed:
            return tr("The session could not start or its runtime failed");
        case db::EndCode::Interrupted:
            return tr("Interrupted: the program ended while the session ran; the log is kept "
                      "up to t = %1 s")
                .arg(number(cause->value1, 1));
    }
    return QString::fromStdString(stored.value_or(""));
}

QString EventText::displayDrops(std::uint64_t samples) {
    // Two sentences, not tr()'s %n: English has no translation file to give its plural.
    if (samples == 1) return tr("The display skipped 1 sample; the recording is complete");
    return tr("The display skipped %1 samples; the recording is complete")
        .arg(QLocale().toString(static_cast<qulonglong>(samples)));
}

bool EventText::isTrip(int code) {
    return code >= 100 && code < 200 && code != static_cast<int>(EventCode::ControlStall);
}

QString EventText::kind(int code) {
    switch (static_cast<EventCode>(code)) {
        case EventCode::StateChanged:
        case EventCode::SafeStateReached:
        case EventCode::BrakesReleased:
        case EventCode::HoldReleased:
            return tr("Session");
        case EventCode::StopRequested:
            return tr("Therapist");
        case EventCode::StartRefused:
            return tr("Start refused");
        case EventCode::EmergencyStop:
            return tr("Emergency stop");
        case EventCode::ControlStall:
            return tr("Timing warning");
        case EventCode::ControlGap:
        case EventCode::MissedDeadlines:
            return tr("Timing stop");
        case EventCode::WindowSilent:
            return tr("Window stop");
        case EventCode::TelemetryDropped:
        case EventCode::WriteFailed:
            return tr("Recording");
        default:
            return isTrip(code) ? tr("Safety trip") : tr("Other");
    }
}

}  // namespace exo::ui
