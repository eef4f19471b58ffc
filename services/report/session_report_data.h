#pragma once
// Everything a session's PDF report shows, read from the database: the session row, its
// subject, the learned weights it started from, its events, stored metrics and timing,
// the exercise's parameters and the controller's gains (from the snapshots), and one pass
// over the 1 kHz log (plots and log figures). No Qt painting here: loading runs on any
// thread, over its own connection.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/audit_witness.h"
#include "db/database.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/telemetry_log.h"
#include "db/weights_repository.h"
#include "services/report/session_impedance_data.h"
#include "services/report/session_log_digest.h"

namespace exo::report {

using ParameterList = std::vector<std::pair<std::string, std::string>>;  // name, value

struct SessionReportData {
    db::SessionRecord session;
    std::optional<db::Subject> subject;  // absent only if the file lost the row
    // The learned set the session started from (version, the session that learned it).
    std::optional<db::WeightsRecord> initial_weights;
    std::vector<db::StoredEvent> events;
    nlohmann::json metrics = nlohmann::json::object();  // summaryToJson keys; {} if none
    nlohmann::json timing = nlohmann::json::object();   // timingToJson keys; {} if none
    ParameterList exercise_parameters;
    ParameterList controller_gains;
    double delta = 0.2;  // the ||s|| dead zone the metrics used (the paper's when unknown)
    SessionLogDigest log;
    std::string log_error;  // why the log could not be read; empty when it was
    // An assessment's joint impedance (its own page); none for an ordinary session. Filled by
    // services/impedance's loadSessionImpedance, which runs the estimator on the log.
    std::optional<SessionImpedanceData> impedance;
    // The audit chain's head when the report's data was read (db/audit_witness.h).
    std::optional<db::audit::Head> audit_head;

    bool completed() const { return session.status == db::SessionStatus::Completed; }
};

// Throws std::invalid_argument naming the id for an unknown session.
SessionReportData loadSessionReportData(db::Database& database, std::int64_t session_id);

// "name = value" lines of a YAML snapshot: the exercise's (exercise: ...) and the
// controller's gains for `kind` (config: | controller: ...). Empty when unreadable.
ParameterList exerciseParameters(const std::string& exercise_snapshot_yaml);
ParameterList controllerGains(const std::string& config_snapshot_yaml, const std::string& kind);

}  // namespace exo::report
