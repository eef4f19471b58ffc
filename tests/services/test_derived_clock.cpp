// The exercise's clock of a stored log (issue 30): the log keeps layout 3, which stores no
// tau; each sample's tau is derived when the log is read (core/metrics/exercise_clock_replay.h,
// db::TelemetryLogReader) and must be the loop's own clock, sample for sample, for a session
// with a pause, a resume and a stop (by --inject on tau, and the therapist's Stop during a
// hold), an approach before the exercise included. The CSV's tau column is the same value.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "db/telemetry_log.h"
#include "service_test_support.h"
#include "services/session/session_export.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

// Keeps the loop's tau of every cycle; pauses at tau 2 s, resumes 1 s into the hold, and
// (stop_in_hold) pauses again at tau 4 s and presses Stop 0.5 s into that hold.
class Recorder final : public services::SessionListener {
  public:
    Recorder(services::SessionControl& control, bool stop_in_hold)
        : control_(control), stop_in_hold_(stop_in_hold) {}
    void onSample(const TelemetrySample& s) override {
        tau[s.cycle] = s.exercise_time;
        if (s.state == SessionState::Stopping) stopping_seen = true;
        if (!paused_ && s.exercise_time >= 2.0) paused_ = control_.pause();
        if (s.state == SessionState::Paused && held_at_ < 0.0) held_at_ = s.t;
        if (held_at_ >= 0.0 && !resumed_ && s.t >= held_at_ + 1.0) resumed_ = control_.resume();
        if (!stop_in_hold_ || !resumed_) return;
        if (!paused_again_ && s.exercise_time >= 4.0) paused_again_ = control_.pause();
        if (paused_again_ && s.state == SessionState::Paused && held_again_at_ < 0.0)
            held_again_at_ = s.t;
        if (held_again_at_ >= 0.0 && !stopped && s.t >= held_again_at_ + 0.5)
            stopped = control_.stop();
    }
    void onEvent(const SessionEvent&) override {}

    std::map<std::uint64_t, double> tau;
    bool stopping_seen = false;
    bool stopped = false;
    bool resumed() const { return resumed_; }

  private:
    services::SessionControl& control_;
    bool stop_in_hold_;
    bool paused_ = false, resumed_ = false, paused_again_ = false;
    double held_at_ = -1.0, held_again_at_ = -1.0;
};

struct Case {
    bool stop_in_hold;
    const char* inject;
};

void expectDerivedClockIsTheLoops(const Case& c) {
    const fs::path dir =
        fs::temp_directory_path() / ("exorehab-derived-clock-" + std::to_string(::getpid()) +
                                     (c.stop_in_hold ? "-hold" : "-tau"));
    fs::remove_all(dir);
    fs::create_directories(dir);
    {
        db::Database database((dir / "s.sqlite").string());
        services::StoredRun stored = test::storeSubjectAndResolve(database, 12.0);
        stored.run.config_file.session.telemetry_capacity = 256;
        auto controller = makeController(stored.run.config, stored.run.plant);
        services::SessionOptions options;
        options.command = "test";
        if (c.inject != nullptr) options.injections = {c.inject};
        services::SessionControl control;
        Recorder live(control, c.stop_in_hold);
        const services::RecordedReport r =
            services::runRecordedSession(database, stored, db::WeightsChoice::reuse(false),
                                         *controller, options, control, &live);
        ASSERT_TRUE(live.resumed());
        ASSERT_TRUE(live.stopping_seen);
        if (c.stop_in_hold) {
            ASSERT_TRUE(live.stopped);
        }
        ASSERT_EQ(r.recorded.status, db::SessionStatus::Stopped) << r.recorded.end_reason;
        const std::int64_t id = r.recorded.session_id;

        const auto stored_samples = db::TelemetryLogReader(database.connection()).readAll(id);
        ASSERT_EQ(stored_samples.size(), live.tau.size());
        bool approach = false, held = false;
        std::size_t mismatches = 0;
        for (const auto& s : stored_samples) {
            ASSERT_EQ(live.tau.count(s.cycle), 1u) << "cycle " << s.cycle;
            const double loop = live.tau.at(s.cycle);
            if (loop < 0.0) approach = true;
            if (s.state == SessionState::Paused) held = true;
            // Bit for bit: the same clock run again on the same steps.
            if (s.exercise_time != loop && mismatches++ < 5) {
                ADD_FAILURE() << "cycle " << s.cycle << " t " << s.t << " state "
                              << static_cast<int>(s.state) << ": derived tau " << s.exercise_time
                              << ", the loop's " << loop;
            }
        }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_TRUE(approach) << "the session had no approach: tau < 0 not covered";
        EXPECT_TRUE(held);

        // The CSV's tau column, row by row (t joins it with the log).
        const std::string csv = (dir / "s.csv").string();
        services::exportSessionCsv(database, id, csv);
        std::map<double, double> tau_at_t;
        for (const auto& s : stored_samples) tau_at_t[s.t] = s.exercise_time;
        std::ifstream in(csv);
        std::string line;
        std::getline(in, line);  // units
        std::getline(in, line);
        ASSERT_EQ(line.substr(line.rfind(',') + 1), "tau");
        std::size_t rows = 0;
        while (std::getline(in, line)) {
            const double t = std::stod(line.substr(0, line.find(',')));
            const double tau = std::stod(line.substr(line.rfind(',') + 1));
            ASSERT_EQ(tau_at_t.count(t), 1u);
            EXPECT_NEAR(tau, tau_at_t.at(t), 1e-12) << "t " << t;
            ++rows;
        }
        EXPECT_EQ(rows, stored_samples.size());
    }
    fs::remove_all(dir);
}

TEST(DerivedClock, AStoredLogsTauIsTheLoopsClockWithAPauseAResumeAndAStopOnTau) {
    expectDerivedClockIsTheLoops({false, "stop@5"});
}

TEST(DerivedClock, AStoredLogsTauIsTheLoopsClockWhenStopIsPressedDuringAHold) {
    expectDerivedClockIsTheLoops({true, nullptr});
}

}  // namespace
}  // namespace exo
