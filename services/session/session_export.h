#pragma once
// A stored session's 1 kHz log as CSV: the columns of `simulate --csv`, the parameter
// columns named and counted as the session's controller does, under a first line that
// gives each column's unit as a comment ("# t [s],q_1 [rad],..."; CSV readers skip it
// with their comment option, e.g. pandas comment='#'; `replay` skips it too). And the
// session's JSON summary: metadata, stored metrics and timing, events. One copy for the
// CLI (`session export`) and the GUI (History page).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/database.h"
#include "db/telemetry_log.h"

namespace exo::services {

// Writes session `session_id`'s log to `path` and returns the number of rows (samples).
// The rows go to a temporary file next to `path`, renamed over it once complete, so a
// failure leaves no partial file. Throws std::invalid_argument for an unknown session,
// std::runtime_error naming the path when it cannot be written, db::DbError for a bad log.
std::int64_t exportSessionCsv(db::Database& database, std::int64_t session_id,
                              const std::string& path);

// The unit of a CSV column ("s", "rad", "rad/s", "N m", "1"), and the units line.
std::string csvUnit(const std::string& column);
std::string csvUnitsLine(const std::vector<std::string>& columns);

// {id, subject, exercise, controller, backend, realtime, status, started_at, ended_at,
//  end_reason, note, therapist {user_name, display_name}, initial_weights {id, version,
//  learned_in_session} | null, log {samples, chunks, t_last, first_cycle, last_cycle}, metrics
//  (summaryToJson keys), timing, events [{t, tau, code, message[, joint][, phase,
//  phase_elapsed][, stopped_by]}], exercise_delivered_s, exercise_planned_s (null before
//  schema 11), exercise_snapshot, config_snapshot}.
// Throws std::invalid_argument for an unknown session.
nlohmann::json sessionSummaryJson(db::Database& database, std::int64_t session_id);
// A stored session's events as eventToJson writes them ({t, tau, code, message, ...}).
nlohmann::json storedEventsJson(const db::TelemetryLogReader& log, std::int64_t session_id);
// Writes sessionSummaryJson to `path` (a temporary file renamed: no partial file).
void exportSessionJson(db::Database& database, std::int64_t session_id, const std::string& path);

}  // namespace exo::services
