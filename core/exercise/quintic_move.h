#pragma once
// A move from rest to a state along a quintic in time: it leaves `from` with zero velocity
// and acceleration and arrives at `to` with `to`'s own velocity and acceleration, so what
// follows it (an exercise at t = 0, or a hold at rest) continues without a step in q, dq
// or ddq. The one piece of code behind the approach (measured posture -> the exercise's
// state at t = 0) and the return to rest (a hold -> the rest posture, at rest).
#include "core/exercise/exercise.h"

namespace exo {

class QuinticMove {
  public:
    QuinticMove() = default;
    QuinticMove(const Vec2& from, const DesiredState& to, double duration) noexcept;

    // The desired state `elapsed` seconds into the move (clamped to [0, duration]).
    DesiredState at(double elapsed) const noexcept;
    double duration() const noexcept { return duration_; }
    const Vec2& from() const noexcept { return from_; }

    // The largest |dq| of any joint over the move, sampled every `step` seconds.
    double peakSpeed(double step) const noexcept;

  private:
    Vec2 from_ = Vec2::Zero();
    Vec2 delta_ = Vec2::Zero();    // to.q - from
    Vec2 end_dq_ = Vec2::Zero();   // to.dq * duration (the normalised end velocity)
    Vec2 end_ddq_ = Vec2::Zero();  // to.ddq * duration^2
    double duration_ = 0.0;
};

// The shortest move (a whole number of `period`s, at least `min_time`) whose peak joint speed
// stays within max(`peak_speed`, the speed `to` itself asks for).
QuinticMove planQuinticMove(const Vec2& from, const DesiredState& to, double peak_speed,
                            double min_time, double period);

}  // namespace exo
