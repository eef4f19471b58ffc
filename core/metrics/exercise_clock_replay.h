#pragma once
// The exercise's clock tau of every sample of a stored log, derived from what the log keeps
// (telemetry layout 3 stores no tau): the loop's own clock (SessionTrajectory) run again over
// the samples, cycle by cycle, with the therapist's commands read from the samples' states
// (a Pausing sample after a running one: Pause; a running one after a pause: Resume; the first
// Stopping sample: Stop, or the planned end). tau starts with the first sample that moves
// (the samples before it, while the drives are enabled, read the loop's initial 0): at that
// cycle's t, negative by the approach's length (the loop's approach lasts a whole number of
// periods and t = 0 where the exercise starts), 0 without an approach. With the period and
// the pause ramp the session ran with, this gives the loop's tau bit for bit; a lost sample
// (a gap in the cycles) is stepped over at the rate of the one before it.
// The one place tau of a stored sample comes from: db::TelemetryLogReader fills
// TelemetrySample::exercise_time with it, for the CSV export, the reports and the GUI.
#include <cstdint>
#include <optional>

#include "core/exercise/trajectory.h"
#include "core/runtime/session_trajectory.h"
#include "core/runtime/session_types.h"

namespace exo {

struct ExerciseClockParams {
    double period = 0.001;         // s, the loop's cycle
    double pause_ramp_time = 1.5;  // s, session.pause_ramp_time
};

class ExerciseClockReplay {
  public:
    explicit ExerciseClockReplay(const ExerciseClockParams& params);
    ExerciseClockReplay(const ExerciseClockReplay&) = delete;
    ExerciseClockReplay& operator=(const ExerciseClockReplay&) = delete;

    // The samples of one session in cycle order: tau of `sample`.
    double next(const TelemetrySample& sample) noexcept;

  private:
    struct Still final : Trajectory {  // tau does not depend on where the source goes
        DesiredState at(double) const noexcept override { return DesiredState{}; }
        Vec2 start() const noexcept override { return Vec2::Zero(); }
    };
    void command(SessionState from, SessionState to) noexcept;

    ExerciseClockParams params_;
    Still still_;
    std::optional<SessionTrajectory> clock_;
    bool started_ = false;
    std::uint64_t next_cycle_ = 0;
    SessionState state_ = SessionState::Running;
};

}  // namespace exo
