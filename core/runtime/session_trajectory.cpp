#include "core/runtime/session_trajectory.h"

#include <algorithm>
#include <cmath>

namespace exo {
namespace {

double smoothstep(double u) noexcept { return u * u * (3.0 - 2.0 * u); }
double smoothstepSlope(double u) noexcept { return 6.0 * u * (1.0 - u); }

}  // namespace

SessionTrajectory::SessionTrajectory(const Trajectory& source, double duration, double ramp_time,
                                     double return_speed)
    : source_(source),
      duration_(duration),
      ramp_time_(ramp_time),
      return_speed_(return_speed),
      rest_(source.start()) {}

void SessionTrajectory::startRamp(double target) noexcept {
    ramp_from_ = rate_;
    ramp_to_ = target;
    ramp_elapsed_ = 0.0;
    ramping_ = true;
}

void SessionTrajectory::pause() noexcept {
    if (phase_ == TrajectoryPhase::Running || phase_ == TrajectoryPhase::Resuming) {
        phase_ = TrajectoryPhase::Pausing;
        startRamp(0.0);
    }
}

void SessionTrajectory::resume() noexcept {
    if (phase_ == TrajectoryPhase::Paused || phase_ == TrajectoryPhase::Pausing) {
        phase_ = TrajectoryPhase::Resuming;
        startRamp(1.0);
    }
}

void SessionTrajectory::stop() noexcept {
    switch (phase_) {
        case TrajectoryPhase::Running:
        case TrajectoryPhase::Resuming:
        case TrajectoryPhase::Pausing:
            phase_ = TrajectoryPhase::Decelerating;
            startRamp(0.0);
            break;
        case TrajectoryPhase::Paused:
            beginReturn(warped().q);
            break;
        default:
            break;
    }
}

void SessionTrajectory::beginWithApproach(const QuinticMove& approach) noexcept {
    approach_ = approach;
    if (approach.duration() <= 0.0) return;
    tau_ = -approach.duration();
    tau_anchor_ = tau_;
    steady_steps_ = 0;
}

DesiredState SessionTrajectory::sourceAt(double tau) const noexcept {
    if (tau < 0.0) return approach_.at(tau + approach_.duration());
    return source_.at(tau);
}

DesiredState SessionTrajectory::warped() const noexcept {
    const DesiredState f = sourceAt(tau_);
    double rate_slope = 0.0;
    if (ramping_ && ramp_time_ > 0.0) {
        rate_slope =
            (ramp_to_ - ramp_from_) * smoothstepSlope(ramp_elapsed_ / ramp_time_) / ramp_time_;
    }
    DesiredState d;
    d.q = f.q;
    d.dq = rate_ * f.dq;
    d.ddq = rate_ * rate_ * f.ddq + rate_slope * f.dq;
    return d;
}

void SessionTrajectory::beginReturn(const Vec2& from) noexcept {
    const double distance = (rest_ - from).cwiseAbs().maxCoeff();
    // A rest-to-rest quintic's peak speed is 1.875 distance / T.
    return_ =
        QuinticMove(from, DesiredState{rest_}, std::max(2.0, 1.875 * distance / return_speed_));
    return_elapsed_ = 0.0;
    phase_ = TrajectoryPhase::Returning;
}

DesiredState SessionTrajectory::next(double dt) noexcept {
    if (phase_ == TrajectoryPhase::Running && tau_ >= duration_) stop();
    if (phase_ == TrajectoryPhase::Returning || phase_ == TrajectoryPhase::AtRest) {
        const DesiredState d = return_.at(return_elapsed_);
        if (phase_ == TrajectoryPhase::Returning) {
            return_elapsed_ += dt;
            if (return_elapsed_ >= return_.duration()) phase_ = TrajectoryPhase::AtRest;
        }
        return d;
    }
    const DesiredState d = warped();
    const double rate_before = rate_;
    if (ramping_) {
        ramp_elapsed_ = std::min(ramp_elapsed_ + dt, ramp_time_);
        const double u = ramp_time_ > 0.0 ? ramp_elapsed_ / ramp_time_ : 1.0;
        rate_ = ramp_from_ + (ramp_to_ - ramp_from_) * smoothstep(u);
        if (u >= 1.0) {
            ramping_ = false;
            rate_ = ramp_to_;
            if (phase_ == TrajectoryPhase::Pausing) phase_ = TrajectoryPhase::Paused;
            if (phase_ == TrajectoryPhase::Resuming) phase_ = TrajectoryPhase::Running;
        }
    }
    if (!ramping_ && rate_before == rate_) {
        ++steady_steps_;
        tau_ = tau_anchor_ + static_cast<double>(steady_steps_) * rate_ * dt;
        if (tau_anchor_ < 0.0 && tau_ >= 0.0) {
            // Out of the approach: the exercise's clock counts from its own start, k * dt
            // exactly (tau lands on 0 exactly unless the approach was paused).
            tau_anchor_ = tau_;
            steady_steps_ = 0;
        }
    } else {
        tau_ += 0.5 * (rate_before + rate_) * dt;  // trapezoid: tau follows r smoothly
        tau_anchor_ = tau_;
        steady_steps_ = 0;
    }
    if (phase_ == TrajectoryPhase::Decelerating && !ramping_) beginReturn(warped().q);
    return d;
}

}  // namespace exo
