// The session service: one supervised loop for every caller, its stops, its refusals.
#include <atomic>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "db/subject_repository.h"
#include "db/telemetry_log.h"
#include "service_test_support.h"
#include "services/session/live_feed.h"

namespace exo {
namespace {

bool hasCode(const nlohmann::json& events, const std::string& code) {
    for (const auto& e : events) {
        if (e["code"] == code) return true;
    }
    return false;
}

TEST(SessionService, SimulationRunsTheExerciseThenReturnsToRestAndCompletes) {
    const services::ResolvedRun run = test::resolve("s1", 3.0);
    auto controller = makeController(run.config, run.plant);
    const services::SessionReport r = test::simulate(run, *controller);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    // The metrics cover the exercise (3000 steps), the loop ran on through the return.
    EXPECT_EQ(r.summary.steps, 3000);
    EXPECT_GT(r.loop.cycles, 3000u);
    EXPECT_EQ(r.loop.telemetry_dropped, 0u);  // free-running waits for its consumers
    EXPECT_TRUE(hasCode(r.events, "state_changed"));
    EXPECT_EQ(r.end_cause.code, db::EndCode::Completed);
    EXPECT_EQ(r.end_cause.value1, static_cast<double>(r.loop.cycles));
}

// verifies: RC-8 RC-7
TEST(SessionService, InjectedEmergencyStopAbortsAndZeroesTheTorqueAtOnce) {
    const services::ResolvedRun run = test::resolve("s2", 6.0);
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.injections = {"estop@2"};
    test::CollectingListener listener;
    const services::SessionReport r = test::simulate(run, *controller, options, &listener);
    EXPECT_EQ(r.loop.final_state, SessionState::Aborted);
    EXPECT_TRUE(hasCode(r.events, "emergency_stop"));
    EXPECT_TRUE(hasCode(r.events, "safe_state_reached"));
    EXPECT_NE(r.end_reason.find("emergency stop"), std::string::npos) << r.end_reason;
    // The same end as data: the event that ended it, at its time.
    EXPECT_EQ(r.end_cause.code, db::EndCode::SafeState);
    EXPECT_EQ(r.end_cause.event_code, static_cast<int>(EventCode::EmergencyStop));
    EXPECT_NEAR(r.end_cause.t, 2.0, 1e-9);
    bool stopped = false;
    for (const auto& s : listener.samples) {
        if (s.state == SessionState::Aborted) stopped = true;
        if (stopped) {
            EXPECT_EQ(s.u, Vec2::Zero()) << "t = " << s.t;
        }
        if (s.t < 2.0 - 1e-9) {
            EXPECT_NE(s.state, SessionState::Aborted);
        }
    }
    EXPECT_TRUE(stopped);
}

// The GUI's stop button: a command posted from another thread than the loop's.
class StopAt final : public services::SessionListener {
  public:
    StopAt(services::SessionControl& control, double t, bool emergency)
        : control_(control), t_(t), emergency_(emergency) {}
    void onSample(const TelemetrySample& s) override {
        if (!sent_ && s.t >= t_) sent_ = emergency_ ? control_.emergencyStop() : control_.stop();
    }
    void onEvent(const SessionEvent&) override {}

  private:
    services::SessionControl& control_;
    double t_;
    bool emergency_;
    bool sent_ = false;
};

// A free-running loop runs ahead of its consumers by at most the telemetry ring: with a
// small ring, a command the listener posts at 1 s lands within 256 cycles.
services::ResolvedRun withSmallRing(services::ResolvedRun run) {
    run.config_file.session.telemetry_capacity = 256;
    return run;
}

// verifies: RC-10
TEST(SessionService, StopFromTheCallerReturnsToRestAndCompletes) {
    const services::ResolvedRun run = withSmallRing(test::resolve("s1", 20.0));
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.command = "test";
    services::SessionControl control;
    StopAt stop(control, 1.0, false);
    const services::SessionReport r =
        services::runSession(run, *controller, options, control, &stop);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    EXPECT_EQ(control.state(), SessionState::Completed);
    EXPECT_GT(r.summary.duration, 1.0);
    EXPECT_LT(r.summary.duration, 1.0 + 0.256 + 0.02);  // the exercise ended at the stop
}

// verifies: RC-8
TEST(SessionService, EmergencyStopFromTheCallerAborts) {
    const services::ResolvedRun run = withSmallRing(test::resolve("s1", 20.0));
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.command = "test";
    services::SessionControl control;
    StopAt estop(control, 1.0, true);
    const services::SessionReport r =
        services::runSession(run, *controller, options, control, &estop);
    EXPECT_EQ(r.loop.final_state, SessionState::Aborted);
    EXPECT_EQ(r.loop.abort_event.code, EventCode::EmergencyStop);
    EXPECT_LT(r.loop.abort_event.t, 1.0 + 0.256 + 0.02);
}

// verifies: RC-16
TEST(SessionService, ARealCanInterfaceIsNeverDrivenFreeRunning) {
    const services::ResolvedRun run = test::resolve("s1", 1.0);
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.command = "simulate";
    options.backend = "can:can0";
    services::SessionControl control;
    try {
        services::runSession(run, *controller, options, control);
        FAIL() << "accepted";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("paced and supervised"), std::string::npos) << what;
        EXPECT_NE(what.find("exorehab-cli run --backend can:can0 --realtime"), std::string::npos)
            << what;
    }
}

TEST(SessionService, BadInjectionIsRefusedBeforeAnythingMoves) {
    const services::ResolvedRun run = test::resolve("s1", 1.0);
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.injections = {"heartbeat-loss@1"};  // sim cannot
    EXPECT_THROW(test::simulate(run, *controller, options), std::invalid_argument);
}

// verifies: RC-29
TEST(SessionService, RecordedSessionsReuseTheLearnedWeights) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("exorehab-service-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        db::Database database((dir / "s.sqlite").string());
        const services::StoredRun stored = test::storeSubjectAndResolve(database, 3.0);
        services::SessionOptions options;
        options.command = "test";
        std::int64_t first_id = 0;
        for (int i = 0; i < 2; ++i) {
            auto controller = makeController(stored.run.config, stored.run.plant);
            if (i == 1) {
                const services::WeightsOffer offer =
                    services::offerWeights(database, stored.subject, *controller);
                ASSERT_TRUE(offer.match);
                EXPECT_EQ(offer.match->session_id, first_id);
            }
            services::SessionControl control;
            const services::RecordedReport r = services::runRecordedSession(
                database, stored, db::WeightsChoice::reuse(i == 1), *controller, options, control);
            EXPECT_EQ(r.recorded.status, db::SessionStatus::Completed) << r.recorded.end_reason;
            EXPECT_GT(r.recorded.recorder.samples_written, 3000u);
            ASSERT_TRUE(r.recorded.saved_weights);
            if (i == 0) first_id = r.recorded.session_id;
            if (i == 1) {
                ASSERT_TRUE(r.recorded.initial_weights);
                EXPECT_EQ(r.recorded.initial_weights->session_id, first_id);
            }
        }
    }
    std::filesystem::remove_all(dir);
}

// The GUI's LiveFeed drops what its display cannot take (it is never drained here): the
// recorder stored every sample all the same, so a drop is the display's, not the log's.
TEST(SessionService, LiveFeedDropsAreTheDisplaysNotTheLogs) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("exorehab-feed-drops-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        db::Database database((dir / "s.sqlite").string());
        const services::StoredRun stored = test::storeSubjectAndResolve(database, 1.0);
        auto controller = makeController(stored.run.config, stored.run.plant);
        services::SessionOptions options;
        options.command = "test";
        services::SessionControl control;
        services::LiveFeed feed(64, 16);
        const services::RecordedReport r = services::runRecordedSession(
            database, stored, db::WeightsChoice::scratch(), *controller, options, control, &feed);
        ASSERT_EQ(r.recorded.status, db::SessionStatus::Completed) << r.recorded.end_reason;
        const std::size_t kept =
            feed.drain([](const TimedEvent&) {}, [](const TelemetrySample&) {});
        EXPECT_GT(feed.droppedSamples(), 0u);
        EXPECT_EQ(kept + feed.droppedSamples(), r.session.loop.cycles);
        EXPECT_EQ(r.recorded.recorder.samples_written, r.session.loop.cycles);
        EXPECT_EQ(
            db::TelemetryLogReader(database.connection()).totals(r.recorded.session_id).samples,
            static_cast<std::int64_t>(r.session.loop.cycles));
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exo
