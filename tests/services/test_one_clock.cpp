// One clock for a session's events (issue 30): a recorded session with a pause, a resume and a
// stop gives every event the same exercise clock tau (with the phase and its elapsed time where
// tau stands still) in its stored row, the JSON export, the audit trail's rows and the CSV's
// tau column beside t; the session's exercise delivered is the stop's tau.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "db/audit_log.h"
#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "service_test_support.h"
#include "services/session/session_export.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

// Pauses once the exercise's clock passes 2 s, resumes 1 s after the hold began.
class PauseAndResume final : public services::SessionListener {
  public:
    explicit PauseAndResume(services::SessionControl& control) : control_(control) {}
    void onSample(const TelemetrySample& s) override {
        if (!paused_ && s.exercise_time >= 2.0) paused_ = control_.pause();
        if (s.state == SessionState::Paused && held_at_ < 0.0) held_at_ = s.t;
        if (held_at_ >= 0.0 && !resumed_ && s.t >= held_at_ + 1.0) resumed_ = control_.resume();
    }
    void onEvent(const SessionEvent&) override {}
    bool resumed() const { return resumed_; }

  private:
    services::SessionControl& control_;
    bool paused_ = false, resumed_ = false;
    double held_at_ = -1.0;
};

// The first event of `code` (a state change: from `from` to `to`).
const db::StoredEvent& find(const std::vector<db::StoredEvent>& events, EventCode code,
                            SessionState from = SessionState::Idle,
                            SessionState to = SessionState::Idle) {
    for (const auto& e : events) {
        if (e.code != static_cast<int>(code)) continue;
        if (code == EventCode::StateChanged && (std::lround(e.value1) != static_cast<int>(from) ||
                                                std::lround(e.value2) != static_cast<int>(to)))
            continue;
        return e;
    }
    throw std::runtime_error("event not found");
}

TEST(OneClock, APauseAResumeAndAStopGiveTheSameTimesInTheRecordTheJsonTheAuditAndTheCsv) {
    const fs::path dir =
        fs::temp_directory_path() / ("exorehab-clock-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    db::Database database((dir / "s.sqlite").string());
    services::StoredRun stored = test::storeSubjectAndResolve(database, 12.0);
    stored.run.config_file.session.telemetry_capacity = 256;
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.injections = {"stop@5"};
    services::SessionControl control;
    PauseAndResume listener(control);
    const services::RecordedReport r =
        services::runRecordedSession(database, stored, db::WeightsChoice::reuse(false), *controller,
                                     options, control, &listener);
    ASSERT_TRUE(listener.resumed());
    ASSERT_EQ(r.recorded.status, db::SessionStatus::Stopped) << r.recorded.end_reason;
    const std::int64_t id = r.recorded.session_id;
    const auto events = db::TelemetryLogReader(database.connection()).events(id);

    const db::StoredEvent& pause =
        find(events, EventCode::StateChanged, SessionState::Running, SessionState::Pausing);
    const db::StoredEvent& resume =
        find(events, EventCode::StateChanged, SessionState::Paused, SessionState::Running);
    const db::StoredEvent& stop = find(events, EventCode::StopRequested);
    for (const auto* e : {&pause, &resume, &stop}) ASSERT_TRUE(e->time.has_value());
    // The pause is told by tau, the resume by the pause's own elapsed time (tau stands still),
    // the stop by tau again: 5 s of exercise, later in session time.
    EXPECT_EQ(pause.time->phase, ClockPhase::Exercise);
    EXPECT_GE(pause.time->tau, 2.0);
    EXPECT_LT(pause.time->tau, 2.5);
    EXPECT_EQ(resume.time->phase, ClockPhase::Hold);
    EXPECT_NEAR(resume.time->phase_elapsed, resume.t - pause.t, 1e-9);
    EXPECT_GT(resume.time->phase_elapsed, 1.0);
    EXPECT_EQ(stop.time->phase, ClockPhase::Exercise);
    EXPECT_GE(stop.time->tau, 5.0 - 1e-9);
    EXPECT_LT(stop.time->tau, 5.0 + 2e-3);
    EXPECT_GT(stop.t, stop.time->tau + 1.0);
    // The session's exercise delivered is the stop's tau.
    const db::SessionRecord row = db::SessionRepository(database.connection()).get(id);
    ASSERT_TRUE(row.exercise.has_value());
    EXPECT_DOUBLE_EQ(row.exercise->delivered, stop.time->tau);

    // The JSON export: t as stored, tau beside it, the phase where tau stands still.
    const nlohmann::json json = services::sessionSummaryJson(database, id);
    std::map<double, nlohmann::json> by_t;
    for (const auto& e : json["events"]) by_t[e["t"].get<double>()] = e;
    EXPECT_DOUBLE_EQ(by_t.at(pause.t)["tau"].get<double>(), pause.time->tau);
    EXPECT_EQ(by_t.at(resume.t)["phase"], "hold");
    EXPECT_DOUBLE_EQ(by_t.at(resume.t)["phase_elapsed"].get<double>(), resume.time->phase_elapsed);
    EXPECT_DOUBLE_EQ(json["exercise_delivered_s"].get<double>(), stop.time->tau);

    // The audit trail's rows of the therapist's commands carry the same clock.
    std::map<std::string, nlohmann::json> audit;
    for (const db::AuditRow& a : db::audit::list(database.connection()))
        audit[a.action] = nlohmann::json::parse(a.changes);
    EXPECT_DOUBLE_EQ(audit.at("session.pause")["tau"].get<double>(), pause.time->tau);
    EXPECT_EQ(audit.at("session.resume")["phase"], "hold");
    EXPECT_DOUBLE_EQ(audit.at("session.resume")["phase_elapsed"].get<double>(),
                     resume.time->phase_elapsed);
    EXPECT_DOUBLE_EQ(audit.at("session.stop")["tau"].get<double>(), stop.time->tau);
    EXPECT_EQ(audit.at("session.stop")["stopped_by"], "therapist");

    // The CSV: the stop's row (its t) has its tau in the tau column.
    const std::string csv = (dir / "s.csv").string();
    services::exportSessionCsv(database, id, csv);
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);  // units
    std::getline(in, line);
    ASSERT_EQ(line.substr(line.rfind(',') + 1), "tau");
    bool found = false;
    while (std::getline(in, line)) {
        const double t = std::stod(line.substr(0, line.find(',')));
        if (t != stop.t) continue;
        EXPECT_DOUBLE_EQ(std::stod(line.substr(line.rfind(',') + 1)), stop.time->tau);
        found = true;
    }
    EXPECT_TRUE(found);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace exo
