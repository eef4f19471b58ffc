// One set of exercise phases (core/metrics/exercise_phase.h): the metrics a recorded session
// computes live and the report's digest of its stored log are over the same samples, so they
// agree, on a session that the therapist paused (the pause is not exercise time).
#include <filesystem>
#include <memory>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/metrics/exercise_phase.h"
#include "db/subject_repository.h"
#include "db/telemetry_log.h"
#include "service_test_support.h"
#include "services/report/session_log_digest.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

// Pauses the session once the exercise reaches `pause_at`, resumes it `hold` s later.
class PausingListener final : public services::SessionListener {
  public:
    PausingListener(services::SessionControl& control, double pause_at, double hold)
        : control_(control), pause_at_(pause_at), hold_(hold) {}
    void onSample(const TelemetrySample& s) override {
        if (!paused_ && s.t >= pause_at_) paused_ = control_.pause();
        if (s.state == SessionState::Paused && paused_at_ < 0.0) paused_at_ = s.t;
        if (paused_at_ >= 0.0 && !resumed_ && s.t >= paused_at_ + hold_) {
            resumed_ = control_.resume();
        }
    }
    void onEvent(const SessionEvent& /*event*/) override {}

  private:
    services::SessionControl& control_;
    double pause_at_;
    double hold_;
    bool paused_ = false;
    bool resumed_ = false;
    double paused_at_ = -1.0;
};

TEST(ExercisePhases, LiveMetricsAndTheReportsDigestAgreeOnASessionWithAPause) {
    const fs::path dir =
        fs::temp_directory_path() / ("exorehab-phases-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    {
        db::Database database((dir / "s.sqlite").string());
        services::StoredRun stored = test::storeSubjectAndResolve(database, 12.0);
        // Free-running, the loop may run as far ahead of this listener (the recorder's
        // thread) as the ring holds: 4 s of samples keeps the pause asked at t = 3 s inside
        // the 12 s exercise however slowly the recorder commits (65 s let it miss it).
        stored.run.config_file.session.telemetry_capacity = 4096;
        auto controller = makeController(stored.run.config, stored.run.plant);
        services::SessionOptions options;
        options.command = "test";
        services::SessionControl control;
        PausingListener pauser(control, 3.0, 2.0);
        const auto r = services::runRecordedSession(database, stored, db::WeightsChoice::scratch(),
                                                    *controller, options, control, &pauser);
        ASSERT_EQ(r.recorded.status, db::SessionStatus::Completed) << r.recorded.end_reason;
        const std::int64_t id = r.recorded.session_id;

        // The stored log holds a pause inside the exercise, and samples left out of it.
        std::int64_t paused = 0;
        std::int64_t exercise = 0;
        std::int64_t on_exercise_clock = 0;
        db::TelemetryLogReader(database.connection())
            .forEachChunk(id, [&](std::span<const TelemetrySample> samples) {
                for (const TelemetrySample& s : samples) {
                    if (s.t >= 0.0) ++on_exercise_clock;
                    if (s.t >= 0.0 && s.state == SessionState::Paused) ++paused;
                    if (isExerciseSample(s)) ++exercise;
                }
            });
        ASSERT_GT(paused, 1000) << "the session was not paused for a second or more";
        ASSERT_LT(exercise + paused, on_exercise_clock);

        const TrackingSummary& live = r.session.summary;
        const report::SessionLogFigures digest =
            report::digestSessionLog(database.connection(), id, r.session.delta).figures;
        EXPECT_EQ(live.steps, exercise);
        EXPECT_EQ(digest.exercise_samples, exercise);
        for (int j = 0; j < kJoints; ++j) {
            const auto& d = digest.joint[static_cast<std::size_t>(j)];
            EXPECT_NEAR(d.rms_e, live.rms_error[j], 1e-12 * (1.0 + live.rms_error[j])) << j;
            EXPECT_EQ(d.max_abs_e, live.max_abs_error[j]) << j;
            EXPECT_EQ(d.peak_abs_u, live.peak_abs_u[j]) << j;
        }
        EXPECT_EQ(digest.peak_s_norm, live.peak_s_norm);
        EXPECT_EQ(digest.final_w_norm, live.final_w_norm);
        EXPECT_EQ(digest.last_above_s, live.last_time_s_at_or_above_delta);
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace exo
