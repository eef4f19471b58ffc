#include "services/impedance/session_impedance.h"

#include <stdexcept>

#include <fmt/format.h>

#include "db/assessment_segments.h"
#include "db/db_error.h"
#include "db/telemetry_log.h"
#include "services/impedance/impedance_record.h"
#include "services/impedance/recorded_run.h"
#include "services/impedance/run_estimate.h"
#include "services/records/pending_rescues.h"

namespace exo::services {
namespace {

// The stored log's motion, chunk by chunk: never the whole TelemetrySample log in memory.
MotionLog readMotion(db::Connection& c, std::int64_t session_id) {
    const db::TelemetryLogReader reader(c);
    MotionLog log;
    log.reserve(static_cast<std::size_t>(reader.totals(session_id).samples));
    reader.forEachChunk(session_id,
                        [&](std::span<const TelemetrySample> chunk) { appendMotion(chunk, log); });
    return log;
}

}  // namespace

SessionImpedance storeSessionImpedance(db::Database& database, const RecordedSession& recorded,
                                       const ResolvedRun& run,
                                       const std::vector<AssessmentSegment>& segments) {
    SessionImpedance out;
    if (recorded.file_moved) {
        out.not_estimated.code = NotEstimatedCode::FileMoved;
        return out;
    }
    if (recorded.server_loss.lost && !recorded.rescue_imported) {  // its log is on the station
        out.not_estimated = {
            NotEstimatedCode::StoreFailed,
            fmt::format("its log is not on the clinic server yet (it was away at the end); once "
                        "it is, `exorehab-cli session estimate --id {}` fits it",
                        recorded.session_id)};
        return out;
    }
    if (!recorded.close_error.empty()) {  // the file refuses writes: no fit could be kept
        out.not_estimated = {NotEstimatedCode::StoreFailed, recorded.close_error};
        return out;
    }
    // A stopped session's log is as sound as a completed one's, only shorter.
    if (!run.isAssessment() && !db::ranToItsEnd(recorded.status)) {
        out.not_estimated.code = NotEstimatedCode::NotCompleted;
        return out;
    }
    db::StoredImpedance stored;
    try {
        // Where each stretch met the patient's end-feel: kept with the session, for every
        // later estimate of it.
        if (run.isAssessment())
            db::saveAssessmentSegments(database.connection(), recorded.session_id, segments);
        const MotionLog log = readMotion(database.connection(), recorded.session_id);
        stored = storedImpedance(recorded.session_id, estimateRun(run, log, segments));
        stored.from_assessment = run.isAssessment();
    } catch (const std::exception& e) {
        stored = notFittedImpedance(recorded.session_id, run.isAssessment(), e.what());
    }
    try {
        db::ImpedanceRepository(database.connection()).save(stored);
        out.stored = std::move(stored);
    } catch (const std::exception& e) {
        out.not_estimated = {NotEstimatedCode::StoreFailed, e.what()};
    }
    return out;
}

namespace {

// A session that went on through a lost server: when the server is back by its end, its
// rescue goes in, with any other this station kept for it, so that its record, its weights and
// its fit are on the server as if nothing had happened. One try only: a host that does not
// answer holds a connect for its timeout (10 s), and the summary must not wait on it; a rescue
// left waiting goes in when the station hears the server again (pending_rescues.h).
void bringBackFromRescue(db::Database& database, const db::AuditUser& who,
                         const std::array<JointLimits, kJoints>& limits, RecordedSession& r) {
    try {
        database.reconnectIfLost();
    } catch (const db::DbError& e) {
        r.rescue_not_imported = fmt::format("the server is still away: {}", db::oneLine(e.what()));
        return;
    }
    for (records::PendingImport& p :
         records::importPendingRescues(database.connection(), who, limits)) {
        if (p.path != r.rescue_path) continue;
        if (p.imported) r.rescue_imported = std::move(p.imported);
        if (!p.error.empty()) r.rescue_not_imported = p.error;
        if (!p.moved_to.empty()) r.rescue_path = p.moved_to;
    }
    if (!r.rescue_imported && r.rescue_not_imported.empty())
        r.rescue_not_imported = "its rescue file was not found among the pending ones";
}

}  // namespace

RecordedReport runRecordedSessionAndEstimate(db::Database& database, const StoredRun& stored,
                                             const db::WeightsChoice& weights,
                                             Controller& controller, const SessionOptions& options,
                                             SessionControl& control, SessionListener* listener) {
    RecordedReport r =
        runRecordedSession(database, stored, weights, controller, options, control, listener);
    if (r.recorded.server_loss.lost && !r.recorded.rescue_path.empty())
        bringBackFromRescue(database, options.user, PlantParams{}.limits, r.recorded);
    SessionImpedance imp =
        storeSessionImpedance(database, r.recorded, stored.run, r.session.segments);
    r.impedance = std::move(imp.stored);
    r.impedance_not_estimated = std::move(imp.not_estimated);
    return r;
}

ImpedanceEstimate estimateStoredSession(db::Database& database, std::int64_t session_id) {
    db::Connection& c = database.connection();
    const db::SessionRecord session = db::SessionRepository(c).get(session_id);
    const db::Subject subject = db::SubjectRepository(c).getByCode(session.subject_code);
    const ResolvedRun run = recordedRun(session, subject);
    MotionLog log;
    try {
        log = readMotion(c, session_id);
    } catch (const db::DbError& e) {
        throw std::invalid_argument(
            fmt::format("session {}: its log cannot be read: {}", session_id, e.what()));
    }
    // The segments as it ran them; none stored: an assessment that ran all of its plan.
    const auto segments = db::loadAssessmentSegments(c, session_id);
    ImpedanceEstimate estimate = estimateRun(run, log, segments);
    estimate.from_assessment = session.kind == db::SessionKind::Assessment;
    return estimate;
}

report::SessionImpedanceData loadSessionImpedance(db::Database& database, std::int64_t session_id) {
    report::SessionImpedanceData d;
    try {
        const ImpedanceEstimate e = estimateStoredSession(database, session_id);
        d.fit = storedImpedance(session_id, e);
        for (int j = 0; j < kJoints; ++j) {
            const auto ju = static_cast<std::size_t>(j);
            for (std::size_t i = 0; i < e.t[ju].size(); ++i) {
                d.measured[ju].push_back({e.t[ju][i], e.measured[ju][i]});
                d.fitted[ju].push_back({e.t[ju][i], e.fitted[ju][i]});
            }
        }
    } catch (const std::exception& e) {
        d.error = e.what();
    }
    return d;
}

}  // namespace exo::services
