#pragma once
// The patient's joint impedance of a recorded session: estimated from its log and stored at
// the session's end (called by runRecordedSession, on its caller's thread: never the
// real-time one), estimated again for `session estimate` and the session report.
#include <cstdint>
#include <optional>
#include <string>

#include "db/database.h"
#include "db/impedance_repository.h"
#include "services/impedance/impedance_estimate.h"
#include "services/report/session_impedance_data.h"
#include "services/session/run_request.h"
#include "services/session/session_recording.h"
#include "services/session/session_service.h"

namespace exo::services {

struct SessionImpedance {
    std::optional<db::StoredImpedance> stored;  // what was stored; none when not estimated
    ImpedanceNotEstimated not_estimated;        // why not, when none
};

// After a recorded session: an assessment (whatever its end) and a completed ordinary session
// are fitted and stored; a fit that fails is stored as not fitted with the reason. Others, and
// a session whose database file was lost, are not estimated. Never throws for the estimate's
// sake: a failure to store comes back in not_estimated.
// `segments`: an assessment's as it ran them (SessionReport::segments), stored with it.
SessionImpedance storeSessionImpedance(db::Database& database, const RecordedSession& recorded,
                                       const ResolvedRun& run,
                                       const std::vector<AssessmentSegment>& segments = {});

// runRecordedSession, then storeSessionImpedance: the one way a recorded session runs (`session
// run`, `session assess`, the GUI), its impedance in the report's `impedance` fields.
RecordedReport runRecordedSessionAndEstimate(db::Database& database, const StoredRun& stored,
                                             const db::WeightsChoice& weights,
                                             Controller& controller, const SessionOptions& options,
                                             SessionControl& control,
                                             SessionListener* listener = nullptr);

// Fits a stored session's log again, as its end did. Throws std::invalid_argument for an
// unknown session or one whose log cannot be read.
ImpedanceEstimate estimateStoredSession(db::Database& database, std::int64_t session_id);

// The session report's page: the fit and its torques; fit none with `error` when it failed.
report::SessionImpedanceData loadSessionImpedance(db::Database& database, std::int64_t session_id);

}  // namespace exo::services
