// Who asked for a session's smooth stop decides how it ends (issue 30): the therapist's Stop
// before the planned end is `stopped`, with the exercise delivered against the time planned;
// a stop the application makes itself (a failed recorder, a silent window, Quit) ends
// `ended_early` with its reason; a stop after the exercise's end changes nothing.
#include <filesystem>
#include <memory>

#include <unistd.h>

#include <gtest/gtest.h>

#include "db/session_repository.h"
#include "db/stop_cause.h"
#include "db/telemetry_log.h"
#include "service_test_support.h"
#include "services/session/session_json.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

class TempFile {
  public:
    explicit TempFile(const char* name)
        : dir_(fs::temp_directory_path() /
               (std::string("exorehab-stops-") + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    ~TempFile() { fs::remove_all(dir_); }
    std::string path() const { return (dir_ / "s.sqlite").string(); }

  private:
    fs::path dir_;
};

// Asks the application's own stop once the exercise's clock passes `at` (or, with `after_end`,
// once the exercise has ended and the arm returns to rest).
class ApplicationStop final : public services::SessionListener {
  public:
    ApplicationStop(services::SessionControl& control, db::StopCause who, double at,
                    bool after_end = false)
        : control_(control), who_(who), at_(at), after_end_(after_end) {}
    void onSample(const TelemetrySample& s) override {
        if (sent_) return;
        const bool now = after_end_ ? s.state == SessionState::Stopping
                                    : s.state == SessionState::Running && s.exercise_time >= at_;
        if (now) sent_ = control_.stop(who_);
    }
    void onEvent(const SessionEvent&) override {}

  private:
    services::SessionControl& control_;
    db::StopCause who_;
    double at_;
    bool after_end_;
    bool sent_ = false;
};

struct Recorded {
    services::RecordedReport report;
    db::SessionRecord row;
    std::vector<db::StoredEvent> events;
};

Recorded record(db::Database& database, services::StoredRun stored,
                const services::SessionOptions& base, services::SessionControl& control,
                services::SessionListener* listener = nullptr) {
    // A small ring: a free-running loop runs at most 0.25 s ahead of a listener's stop.
    stored.run.config_file.session.telemetry_capacity = 256;
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options = base;
    options.command = "test";
    Recorded r{services::runRecordedSession(database, stored, db::WeightsChoice::reuse(false),
                                            *controller, options, control, listener),
               {},
               {}};
    r.row = db::SessionRepository(database.connection()).get(r.report.recorded.session_id);
    r.events = db::TelemetryLogReader(database.connection()).events(r.row.id);
    return r;
}

TEST(SessionStops, TheTherapistsStopBeforeTheEndIsStoppedWithTheExerciseGiven) {
    const TempFile file("therapist");
    db::Database database(file.path());
    const services::StoredRun stored = test::storeSubjectAndResolve(database, 10.0);
    services::SessionOptions options;
    options.injections = {"stop@4"};  // the therapist's Stop, pressed at 4 s of the exercise
    services::SessionControl control;
    const Recorded r = record(database, stored, options, control);

    EXPECT_EQ(r.report.recorded.status, db::SessionStatus::Stopped) << r.report.recorded.end_reason;
    EXPECT_EQ(r.report.session.loop.final_state, SessionState::Completed);  // the loop's own end
    ASSERT_TRUE(r.row.exercise.has_value());
    EXPECT_NEAR(r.row.exercise->delivered, 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(r.row.exercise->planned, 10.0);
    EXPECT_EQ(r.row.status, db::SessionStatus::Stopped);
    ASSERT_TRUE(r.row.end_cause.has_value());
    EXPECT_EQ(r.row.end_cause->code, db::EndCode::Stopped);
    EXPECT_NEAR(r.row.end_cause->value1, 4.0, 1e-9);
    EXPECT_NE(r.report.recorded.end_reason.find("stopped by the therapist at 4.0 s of the "
                                                "exercise's 10.0 s"),
              std::string::npos)
        << r.report.recorded.end_reason;
    // The stop carries who asked for it, in its stored event and in the JSON.
    int stops = 0;
    for (const auto& e : r.events) {
        if (e.code != static_cast<int>(EventCode::StopRequested)) continue;
        ++stops;
        EXPECT_EQ(db::stopCauseOf(e.value1), db::StopCause::Therapist);
        ASSERT_TRUE(e.time.has_value());
        EXPECT_NEAR(e.time->tau, 4.0, 1e-9);
    }
    EXPECT_EQ(stops, 1);
    const nlohmann::json j = r.report.session.toJson(
        stored.run, options, *makeController(stored.run.config, stored.run.plant));
    EXPECT_EQ(j["final_state"], "stopped");
    EXPECT_NEAR(j["exercise_delivered_s"].get<double>(), 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(j["exercise_planned_s"].get<double>(), 10.0);
    // The loop did not fail: its weights are offered next time, named as a stopped session's.
    auto controller = makeController(stored.run.config, stored.run.plant);
    const services::WeightsOffer offer =
        services::offerWeights(database, stored.subject, *controller);
    ASSERT_TRUE(offer.match.has_value());
    EXPECT_EQ(offer.match->session_id, r.row.id);
    EXPECT_EQ(offer.match->session_status, db::SessionStatus::Stopped);
    EXPECT_TRUE(offer.match->fromFinishedSession());
}

TEST(SessionStops, AStopTheApplicationMakesEndsEndedEarlyWithItsReason) {
    const TempFile file("application");
    db::Database database(file.path());
    const services::StoredRun stored = test::storeSubjectAndResolve(database, 10.0);
    for (const auto& [who, code] :
         {std::pair{db::StopCause::Quit, db::EndCode::Quit},
          std::pair{db::StopCause::WindowSilent, db::EndCode::WindowSilent}}) {
        services::SessionControl control;
        ApplicationStop stop(control, who, 3.0);
        const Recorded r = record(database, stored, {}, control, &stop);
        EXPECT_EQ(r.report.recorded.status, db::SessionStatus::EndedEarly)
            << r.report.recorded.end_reason;
        ASSERT_TRUE(r.row.end_cause.has_value());
        EXPECT_EQ(r.row.end_cause->code, code);
        ASSERT_TRUE(r.row.exercise.has_value());
        EXPECT_GE(r.row.exercise->delivered, 3.0);
        EXPECT_LT(r.row.exercise->delivered, 10.0);
        for (const auto& e : r.events) {
            if (e.code != static_cast<int>(EventCode::StopRequested)) continue;
            EXPECT_EQ(db::stopCauseOf(e.value1), who);
        }
        // Not offered next time: the session did not run as planned.
        auto controller = makeController(stored.run.config, stored.run.plant);
        const auto offer = services::offerWeights(database, stored.subject, *controller);
        EXPECT_FALSE(offer.match.has_value());
    }
}

TEST(SessionStops, AStopAfterTheExerciseEndedChangesNothing) {
    const TempFile file("after-end");
    db::Database database(file.path());
    const services::StoredRun stored = test::storeSubjectAndResolve(database, 4.0);
    services::SessionControl control;
    ApplicationStop quit(control, db::StopCause::Quit, 0.0, true);  // during the return to rest
    const Recorded r = record(database, stored, {}, control, &quit);
    EXPECT_EQ(r.report.recorded.status, db::SessionStatus::Completed)
        << r.report.recorded.end_reason;
    ASSERT_TRUE(r.row.exercise.has_value());
    EXPECT_DOUBLE_EQ(r.row.exercise->delivered, 4.0);
    EXPECT_DOUBLE_EQ(r.row.exercise->planned, 4.0);
}

// --inject stop@S falls on the exercise's clock, which a pause holds: after a pause of about
// 1.5 s the stop comes at tau = 4, later in session time.
TEST(SessionStops, TheInjectedStopFallsOnTheExerciseClockAfterAPause) {
    services::ResolvedRun run = test::resolve("s1", 8.0);
    run.config_file.session.telemetry_capacity = 256;
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.injections = {"stop@4"};
    options.command = "test";
    services::SessionControl control;
    struct Pauser final : services::SessionListener {
        explicit Pauser(services::SessionControl& c) : control(c) {}
        void onSample(const TelemetrySample& s) override {
            if (!paused && s.exercise_time >= 1.0) paused = control.pause();
            if (paused && !resumed && s.state == SessionState::Paused) resumed = control.resume();
        }
        void onEvent(const SessionEvent&) override {}
        void onTimedEvent(const TimedEvent& e) override {
            if (e.event.code == EventCode::StopRequested) stop = e;
        }
        services::SessionControl& control;
        bool paused = false, resumed = false;
        std::optional<TimedEvent> stop;
    } pauser(control);
    const services::SessionReport r =
        services::runSession(run, *controller, options, control, &pauser);
    ASSERT_TRUE(pauser.resumed);
    ASSERT_TRUE(pauser.stop.has_value());
    EXPECT_GE(pauser.stop->time.tau, 4.0 - 1e-9);
    EXPECT_LT(pauser.stop->time.tau, 4.0 + 2e-3);
    EXPECT_GT(pauser.stop->event.t, 4.5);  // the pause held the exercise's clock
    EXPECT_EQ(r.status, db::SessionStatus::Stopped);
    EXPECT_NEAR(r.exercise.delivered, pauser.stop->time.tau, 1e-12);
}

}  // namespace
}  // namespace exo
