#pragma once
// A session's audit rows: its start (and the weights it reused), the therapist's commands
// as the loop reports them (pause, resume, stop, e-stop: written by the recorder thread
// with the events, never by the real-time thread), and its end (abort or end, and the
// weights it saved).
#include <cstdint>
#include <optional>
#include <string>

#include "core/metrics/event_clock.h"
#include "core/runtime/session_types.h"
#include "db/audit_user.h"
#include "db/connection.h"

namespace exo::db {

struct WeightsRecord;

// Who runs a session and on whom: what its rows name.
struct SessionAudit {
    AuditUser user;
    std::string subject_code;
};

void auditSessionStart(Connection& c, const SessionAudit& who, std::int64_t session_id,
                       const std::string& exercise_name, const std::string& controller_kind,
                       const std::string& backend, const WeightsRecord* reused);
// The action a loop event stands for (session.pause, .resume, .stop, .estop), if any.
const char* sessionEventAction(const SessionEvent& e) noexcept;
// Appends the event's row when it stands for one; returns whether it did. Its changes:
// {t, tau, event} with the phase and its elapsed time where tau stands still (`time`:
// EventClock's; none: t alone), and for a stop who asked for it (stopped_by).
bool auditSessionEvent(Connection& c, const SessionAudit& who, std::int64_t session_id,
                       const SessionEvent& e, const EventTime* time = nullptr);
// session.abort for an aborted session, else session.end; then weights.saved.
void auditSessionEnd(Connection& c, const SessionAudit& who, std::int64_t session_id,
                     const std::string& status, const std::string& end_reason,
                     const WeightsRecord* saved);

}  // namespace exo::db
