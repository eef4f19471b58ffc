#include "services/session/session_ending.h"

#include <algorithm>

#include <fmt/format.h>

namespace exo::services {
namespace {

db::EndCause causeOf(db::EndCode code, const SessionEvent& e) {
    db::EndCause c(code);
    c.event_code = static_cast<int>(e.code);
    c.t = e.t;
    if (e.joint >= 0) c.joint = e.joint;
    c.value1 = e.values[0];
    c.value2 = e.values[1];
    return c;
}

// A smooth stop: t is tau at the stop, value1 and value2 the exercise delivered and planned.
db::EndCause stopCause(db::EndCode code, const db::ExerciseTime& x) {
    db::EndCause c(code);
    c.t = x.delivered;
    c.value1 = x.delivered;
    c.value2 = x.planned;
    return c;
}

// What the application stopped for, as an end code and in English.
std::pair<db::EndCode, const char*> applicationStop(db::StopCause who) {
    switch (who) {
        case db::StopCause::RecordingFailed:
            return {db::EndCode::RecordingFailed, "recording failed"};
        case db::StopCause::WindowSilent:
            return {db::EndCode::WindowSilent, "the application window stopped responding"};
        case db::StopCause::Quit:
            return {db::EndCode::Quit, "the application was closed during the session"};
        default:
            return {db::EndCode::RecordingFailed, "recording failed"};
    }
}

}  // namespace

SessionEnding sessionEnding(const SessionResult& r, std::optional<db::StopCause> stop,
                            std::optional<double> end_tau, double planned) {
    SessionEnding out;
    out.exercise.planned = planned;
    out.exercise.delivered = std::clamp(end_tau.value_or(r.exercise_time), 0.0, planned);
    const db::ExerciseTime& x = out.exercise;
    if (r.aborted) {
        out.status = db::SessionStatus::Aborted;
        out.reason = fmt::format("{} at t = {:.3f} s: {}", toString(r.abort_event.code),
                                 r.abort_event.t, r.abort_event.message.data());
        out.cause = causeOf(db::EndCode::SafeState, r.abort_event);
        out.cause.t = end_tau.value_or(r.exercise_time);  // told by the exercise's clock
        return out;
    }
    if (stop == db::StopCause::Therapist) {
        out.status = db::SessionStatus::Stopped;
        out.reason = fmt::format(
            "stopped by the therapist at {:.1f} s of the exercise's {:.1f} s; the arm was "
            "returned to rest",
            x.delivered, x.planned);
        out.cause = stopCause(db::EndCode::Stopped, x);
        return out;
    }
    if (stop && *stop != db::StopCause::AssessmentDone) {
        const auto [code, why] = applicationStop(*stop);
        out.status = db::SessionStatus::EndedEarly;
        out.reason = fmt::format(
            "stopped because {}, at {:.1f} s of the exercise's {:.1f} s; the arm was returned "
            "to rest",
            why, x.delivered, x.planned);
        out.cause = stopCause(code, x);
        return out;
    }
    if (r.ended_early) {
        out.status = db::SessionStatus::EndedEarly;
        out.reason = fmt::format(
            "{} at t = {:.3f} s: {}; the exercise ended early and the arm was returned to rest",
            toString(r.fault_event.code), r.fault_event.t, r.fault_event.message.data());
        out.cause = causeOf(db::EndCode::EndedEarly, r.fault_event);
        out.cause.t = end_tau.value_or(r.exercise_time);
        return out;
    }
    // Run to its end (an assessment's last stretch may end before the plan it started with).
    out.exercise.delivered = planned;
    out.reason = fmt::format("{} after {} cycles", toString(r.final_state), r.cycles);
    out.cause = db::EndCause(db::EndCode::Completed);
    out.cause.value1 = static_cast<double>(r.cycles);
    return out;
}

}  // namespace exo::services
