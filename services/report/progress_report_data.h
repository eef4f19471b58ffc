#pragma once
// What a subject's progress report shows: the subject and each of their sessions, oldest
// first, with its stored metrics and whether it started from learned weights (and from
// which session). Read from the database; no painting.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/database.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "services/report/impedance_trend.h"

namespace exo::report {

struct ProgressSession {
    db::SessionRecord session;
    nlohmann::json metrics = nlohmann::json::object();
    bool warm_started = false;                 // started from learned weights
    std::optional<int> weights_version;        // of the set it started from
    std::optional<std::int64_t> weights_from;  // the session that learned that set
};

struct ProgressReportData {
    db::Subject subject;
    std::vector<ProgressSession> sessions;  // oldest first
    ImpedanceTrend impedance;               // the joint impedance fitted from the sessions
    int warmStartedCount() const;
};

// Throws std::invalid_argument naming the code when no subject has it.
ProgressReportData loadProgressReportData(db::Database& database, const std::string& code);

}  // namespace exo::report
