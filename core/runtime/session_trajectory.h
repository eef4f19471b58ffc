#pragma once
// The desired trajectory of a session, with smooth pause, resume and stop. The source
// trajectory (an exercise, or the payload arm's line) runs on its own clock tau with tau' = r(t),
// the rate r moving between 1 and 0 by a smoothstep over `ramp_time`, so q_d = f(tau), dq_d = r
// f'(tau) and ddq_d = r^2 f''(tau) + r' f'(tau) stay continuous: no step in q_d or dq_d. A stop
// first slows to a hold, then returns to the rest posture along a quintic. With an approach,
// tau starts at -T: for tau < 0 the source is the approach (a QuinticMove from the measured
// posture to the source at 0), so pause, resume and stop work during it as they do after.
#include <cstdint>

#include "core/exercise/quintic_move.h"
#include "core/exercise/trajectory.h"

namespace exo {

enum class TrajectoryPhase { Running, Pausing, Paused, Resuming, Decelerating, Returning, AtRest };

class SessionTrajectory {
  public:
    // `source` must outlive this object. The session rests where the source starts.
    SessionTrajectory(const Trajectory& source, double duration, double ramp_time,
                      double return_speed);

    // Before the first next(): start with `approach` (it must end at source.at(0)).
    void beginWithApproach(const QuinticMove& approach) noexcept;
    // The source's desired state at tau = 0, where an approach must arrive.
    DesiredState exerciseStart() const noexcept { return source_.at(0.0); }

    // The desired state at the current time; then the clocks advance by dt.
    DesiredState next(double dt) noexcept;

    void pause() noexcept;
    void resume() noexcept;
    void stop() noexcept;

    TrajectoryPhase phase() const noexcept { return phase_; }
    double exerciseTime() const noexcept { return tau_; }
    // On the approach (tau < 0), whatever the phase.
    bool approaching() const noexcept { return tau_ < 0.0; }

  private:
    void startRamp(double target) noexcept;
    DesiredState sourceAt(double tau) const noexcept;
    DesiredState warped() const noexcept;
    void beginReturn(const Vec2& from) noexcept;

    const Trajectory& source_;
    double duration_;
    double ramp_time_;
    double return_speed_;
    Vec2 rest_;
    TrajectoryPhase phase_ = TrajectoryPhase::Running;
    double tau_ = 0.0;
    // While the rate is steady, tau = anchor + steps * rate * dt: exactly k * dt at full
    // speed, so a recorded run replays on the same times (a running sum would drift).
    double tau_anchor_ = 0.0;
    std::int64_t steady_steps_ = 0;
    double rate_ = 1.0;
    // The current rate ramp.
    double ramp_from_ = 1.0, ramp_to_ = 1.0, ramp_elapsed_ = 0.0;
    bool ramping_ = false;
    QuinticMove approach_;  // duration 0: none
    // The return to rest.
    QuinticMove return_;
    double return_elapsed_ = 0.0;
};

}  // namespace exo
