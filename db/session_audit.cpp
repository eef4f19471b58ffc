#include "db/session_audit.h"

#include <nlohmann/json.hpp>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/stop_cause.h"
#include "db/weights_repository.h"

namespace exo::db {
namespace {

namespace action = audit_action;

void append(Connection& c, const SessionAudit& who, const char* what, const char* object_type,
            std::int64_t object_id, const nlohmann::json& changes) {
    AuditRecord r = auditRecord(who.user, what, object_type, std::to_string(object_id));
    r.subject_code = who.subject_code;
    r.changes = changes.dump();
    audit::append(c, r);
}

nlohmann::json weightsJson(const WeightsRecord& w, std::int64_t session_id) {
    return {{"session_id", session_id},
            {"controller", w.controller_kind},
            {"version", w.version},
            {"learned_in_session", w.session_id ? nlohmann::json(*w.session_id) : nullptr}};
}

}  // namespace

void auditSessionStart(Connection& c, const SessionAudit& who, std::int64_t session_id,
                       const std::string& exercise_name, const std::string& controller_kind,
                       const std::string& backend, const WeightsRecord* reused) {
    append(c, who, action::kSessionStart, audit_object::kSession, session_id,
           {{"exercise", exercise_name},
            {"controller", controller_kind},
            {"backend", backend},
            {"initial_weights_id", reused ? nlohmann::json(reused->id) : nullptr},
            // The number the therapist sees for the set (the subject's vN); the id joins rows.
            {"initial_weights_version", reused ? nlohmann::json(reused->version) : nullptr}});
    if (reused != nullptr) {
        append(c, who, action::kWeightsReused, audit_object::kWeights, reused->id,
               weightsJson(*reused, session_id));
    }
}

const char* sessionEventAction(const SessionEvent& e) noexcept {
    switch (e.code) {
        case EventCode::StopRequested:
            return action::kSessionStop;
        case EventCode::EmergencyStop:
            return action::kSessionEStop;
        case EventCode::StateChanged: {
            const auto from = static_cast<SessionState>(static_cast<int>(e.values[0]));
            const auto to = static_cast<SessionState>(static_cast<int>(e.values[1]));
            if (to == SessionState::Pausing) return action::kSessionPause;
            if ((from == SessionState::Paused || from == SessionState::Pausing) &&
                to == SessionState::Running)
                return action::kSessionResume;
            return nullptr;
        }
        default:
            return nullptr;
    }
}

bool auditSessionEvent(Connection& c, const SessionAudit& who, std::int64_t session_id,
                       const SessionEvent& e, const EventTime* time) {
    const char* what = sessionEventAction(e);
    if (what == nullptr) return false;
    nlohmann::json changes{{"t", e.t}, {"event", toString(e.code)}};
    if (time != nullptr) {
        changes["tau"] = time->tau;
        if (time->phase != ClockPhase::Exercise) {
            changes["phase"] = toString(time->phase);
            changes["phase_elapsed"] = time->phase_elapsed;
        }
    }
    if (e.code == EventCode::StopRequested) {
        const StopCause by = stopCauseOf(e.values[0]);
        if (by != StopCause::Unknown) changes["stopped_by"] = std::string(toKey(by));
    }
    append(c, who, what, audit_object::kSession, session_id, changes);
    return true;
}

void auditSessionEnd(Connection& c, const SessionAudit& who, std::int64_t session_id,
                     const std::string& status, const std::string& end_reason,
                     const WeightsRecord* saved) {
    append(c, who, status == "aborted" ? action::kSessionAbort : action::kSessionEnd,
           audit_object::kSession, session_id, {{"status", status}, {"end_reason", end_reason}});
    if (saved != nullptr) {
        append(c, who, action::kWeightsSaved, audit_object::kWeights, saved->id,
               weightsJson(*saved, session_id));
    }
}

}  // namespace exo::db
