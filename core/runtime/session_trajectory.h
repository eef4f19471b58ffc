#pragma once
// The desired trajectory of a session, with smooth pause, resume and stop. The exercise
// runs on its own clock tau with tau' = r(t), the rate r moving between 1 and 0 by a
// smoothstep over `ramp_time`, so q_d = f(tau), dq_d = r f'(tau) and
// ddq_d = r^2 f''(tau) + r' f'(tau) stay continuous: no step in q_d or dq_d. A stop
// first slows to a hold, then returns to the rest posture along a quintic.
#include "core/exercise/exercise.h"

namespace exo {

enum class TrajectoryPhase { Running, Pausing, Paused, Resuming, Decelerating, Returning, AtRest };

class SessionTrajectory {
  public:
    SessionTrajectory(const Exercise& exercise, double duration, double ramp_time,
                      double return_speed, const Vec2& rest);

    // The desired state at the current time; then the clocks advance by dt.
    DesiredState next(double dt) noexcept;

    void pause() noexcept;
    void resume() noexcept;
    void stop() noexcept;

    TrajectoryPhase phase() const noexcept { return phase_; }
    double exerciseTime() const noexcept { return tau_; }

  private:
    void startRamp(double target) noexcept;
    DesiredState warped() const noexcept;
    DesiredState returning() const noexcept;
    void beginReturn(const Vec2& from) noexcept;

    Exercise exercise_;
    double duration_;
    double ramp_time_;
    double return_speed_;
    Vec2 rest_;
    TrajectoryPhase phase_ = TrajectoryPhase::Running;
    double tau_ = 0.0;
    double rate_ = 1.0;
    // The current rate ramp.
    double ramp_from_ = 1.0, ramp_to_ = 1.0, ramp_elapsed_ = 0.0;
    bool ramping_ = false;
    // The return to rest.
    Vec2 return_from_ = Vec2::Zero();
    double return_time_ = 0.0, return_elapsed_ = 0.0;
};

}  // namespace exo
