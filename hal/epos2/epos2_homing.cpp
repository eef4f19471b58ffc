#include "hal/epos2/epos2_homing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

constexpr double kRadPerSecondPerRpm = 2.0 * std::numbers::pi / 60.0;
constexpr double kBandwidth = 40.0;     // rad/s: the velocity loop's (as commissioned)
constexpr double kPositionGain = 20.0;  // 1/s: back to the home
constexpr double kAtHome = 2.0 * 2.0 * std::numbers::pi / 2000.0;  // rad: two counts
// rad/s: standing still, as the encoder's speed shows it (one count a period is 30 rpm)
constexpr double kStill = 2.0;

}  // namespace

void Epos2Homing::start(const epos2::HomingParameters& p, double motor_angle) noexcept {
    method_ = p.method;
    switch_speed_ = p.switch_search_rpm * kRadPerSecondPerRpm;
    zero_speed_ = p.zero_search_rpm * kRadPerSecondPerRpm;
    acceleration_ = p.acceleration_rpm_s * kRadPerSecondPerRpm;
    threshold_ = p.current_threshold_ma * 1e-3;
    reference_due_ = false;
    blocked_for_ = 0.0;
    switch (method_) {
        case epos2::kHomingNegativeLimitSwitchAndIndex:
        case epos2::kHomingCurrentThresholdNegativeAndIndex:
            phase_ = Phase::Search;
            direction_ = -1.0;
            break;
        case epos2::kHomingPositiveLimitSwitchAndIndex:
        case epos2::kHomingCurrentThresholdPositiveAndIndex:
            phase_ = Phase::Search;
            direction_ = 1.0;
            break;
        case epos2::kHomingIndexNegative:
        case epos2::kHomingIndexPositive:
            phase_ = Phase::Index;
            direction_ = method_ == epos2::kHomingIndexPositive ? 1.0 : -1.0;
            break;
        case epos2::kHomingActualPosition:
            home_ = motor_angle;
            reference_due_ = true;
            phase_ = Phase::ToHome;
            break;
        default:
            phase_ = Phase::Error;  // a method we do not emulate (e.g. the power-on 7)
            break;
    }
}

void Epos2Homing::interrupt() noexcept {
    if (phase_ != Phase::Idle && phase_ != Phase::Ready && phase_ != Phase::Error) {
        phase_ = Phase::Halted;
    }
    reference_due_ = false;
}

void Epos2Homing::stop() noexcept {
    phase_ = Phase::Idle;
    reference_due_ = false;
    speed_ref_ = integral_ = last_current_ = 0.0;
    stopped_ = true;
}

void Epos2Homing::ready() noexcept {
    if (phase_ != Phase::Idle) return;
    phase_ = Phase::Ready;
    speed_ref_ = integral_ = last_current_ = 0.0;
}

bool Epos2Homing::takeReference(double& motor_angle) noexcept {
    if (!reference_due_) return false;
    reference_due_ = false;
    motor_angle = home_;
    return true;
}

// The phase's condition on this sample.
void Epos2Homing::find(const HomingSample& s) noexcept {
    const bool switch_method = method_ == epos2::kHomingNegativeLimitSwitchAndIndex ||
                               method_ == epos2::kHomingPositiveLimitSwitchAndIndex;
    const bool expected = method_ == epos2::kHomingNegativeLimitSwitchAndIndex ? s.negative_switch
                                                                               : s.positive_switch;
    const bool wrong = method_ == epos2::kHomingNegativeLimitSwitchAndIndex ? s.positive_switch
                                                                            : s.negative_switch;
    switch (phase_) {
        case Phase::Search:
            if (switch_method) {
                if (expected) {
                    phase_ = Phase::Leave;
                    direction_ = -direction_;
                } else if (wrong) {
                    phase_ = Phase::Error;
                }
            } else if (std::abs(last_current_) > threshold_) {
                phase_ = Phase::Index;  // against the stop: back to the first index
                direction_ = -direction_;
            }
            break;
        case Phase::Leave:
            if (!expected) phase_ = Phase::Index;
            break;
        case Phase::Index:
            if (s.index_passed && (s.index_angle - s.motor_angle) * direction_ <= 0.0) {
                home_ = s.index_angle;
                reference_due_ = true;
                phase_ = Phase::ToHome;
            }
            break;
        case Phase::ToHome:
            if (std::abs(home_ - s.motor_angle) < kAtHome && std::abs(s.motor_velocity) < kStill) {
                phase_ = Phase::Attained;
            }
            break;
        default:
            break;
    }
}

double Epos2Homing::targetSpeed(const HomingSample& s) noexcept {
    switch (phase_) {
        case Phase::Search:
            return direction_ * switch_speed_;
        case Phase::Leave:
        case Phase::Index:
            return direction_ * zero_speed_;
        case Phase::ToHome:
        case Phase::Attained:
            return std::clamp(kPositionGain * (home_ - s.motor_angle), -zero_speed_, zero_speed_);
        default:
            return 0.0;
    }
}

// Blocked: the current at its limit and the motor not following for kBlockedTime.
void Epos2Homing::advance(const HomingSample& s, double current, const HomingDrive& d,
                          double dt) noexcept {
    const bool saturated = std::abs(current) >= 0.98 * d.current_limit;
    const bool searching =
        phase_ == Phase::Search || phase_ == Phase::Leave || phase_ == Phase::Index;
    if (searching && saturated && std::abs(s.motor_velocity) < 0.25 * std::abs(speed_ref_)) {
        blocked_for_ += dt;
        if (blocked_for_ >= kBlockedTime - 1e-9) phase_ = Phase::Error;
    } else {
        blocked_for_ = 0.0;
    }
    stopped_ = std::abs(s.motor_velocity) < kStill && std::abs(speed_ref_) < kStill;
}

double Epos2Homing::step(const HomingSample& s, const HomingDrive& d, double dt) noexcept {
    if (phase_ == Phase::Idle) return 0.0;
    find(s);
    const double target = targetSpeed(s);
    const double dv = acceleration_ * dt;
    speed_ref_ = std::clamp(target, speed_ref_ - dv, speed_ref_ + dv);
    // PI on the motor's speed, tuned for kBandwidth at the joint's inertia now:
    // J / (N kt) motor-side A per rad/s^2.
    const double kp = kBandwidth * d.joint_inertia / (d.gear_ratio * d.torque_per_amp);
    const double ki = kp * kBandwidth / 4.0;
    const double error = speed_ref_ - s.motor_velocity;
    double current = kp * error + integral_;
    if (std::abs(current) < d.current_limit) integral_ += ki * error * dt;  // no wind-up
    current = std::clamp(current, -d.current_limit, d.current_limit);
    advance(s, current, d, dt);
    last_current_ = current;
    return current;
}

std::uint16_t Epos2Homing::statusBits() const noexcept {
    const std::uint16_t reached = stopped_ ? epos2::kStatusTargetReached : 0;
    switch (phase_) {
        case Phase::Idle:
        case Phase::Ready:
            return epos2::kStatusTargetReached;  // not started
        case Phase::Search:
        case Phase::Leave:
        case Phase::Index:
            return 0;  // in progress
        case Phase::ToHome:
            return epos2::kStatusHomingAttained;
        case Phase::Attained:
            return epos2::kStatusHomingAttained | epos2::kStatusTargetReached;
        case Phase::Halted:
            return reached;
        case Phase::Error:
            return epos2::kStatusHomingError | reached;
    }
    return 0;
}

}  // namespace exo::hal
