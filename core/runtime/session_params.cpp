#include "core/runtime/session_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace exo {
namespace {

void requirePositive(double value, const std::string& key) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(
            fmt::format("{} must be a positive number (got {})", key, value));
    }
}

}  // namespace

void SafetyLimits::validate() const {
    for (int j = 0; j < kJoints; ++j) {
        const auto& r = range_of_motion[j];
        if (!(r.position_min < r.position_max)) {
            throw std::invalid_argument(
                fmt::format("safety: range of motion of joint {} ({}) is empty: {} .. {} rad",
                            j + 1, kJointNames[j], r.position_min, r.position_max));
        }
        requirePositive(velocity_limit[j], fmt::format("safety.velocity_limit[{}]", j));
    }
    if (!std::isfinite(position_margin) || position_margin < 0.0) {
        throw std::invalid_argument("safety.position_margin must be zero or positive");
    }
    requirePositive(tracking_error_limit, "safety.tracking_error_limit");
    if (saturation_cycles_limit < 1) {
        throw std::invalid_argument("safety.saturation_cycles_limit must be at least 1");
    }
    requirePositive(stall_warning, "safety.stall_warning");
    requirePositive(max_control_gap, "safety.max_control_gap");
    if (!(stall_warning < max_control_gap)) {
        throw std::invalid_argument(
            fmt::format("safety.stall_warning ({} s) must be below safety.max_control_gap ({} s)",
                        stall_warning, max_control_gap));
    }
    if (!std::isfinite(max_missed_share) || max_missed_share <= 0.0 || max_missed_share >= 1.0) {
        throw std::invalid_argument(fmt::format(
            "safety.max_missed_share must be a share between 0 and 1, e.g. 0.2 (got {})",
            max_missed_share));
    }
    requirePositive(watchdog_timeout, "safety.watchdog_timeout");
}

void SessionParams::validate() const {
    requirePositive(period, "session.period");
    if (realtime && wait_for_consumers) {
        throw std::invalid_argument(
            "a paced (real-time) session never waits for its consumers: it drops and counts");
    }
    if (!std::isfinite(wake_spin_us) || wake_spin_us < 0.0 || wake_spin_us >= period * 1e6) {
        throw std::invalid_argument(
            fmt::format("session.wake_spin_us must be at least 0 and below the period ({} us); "
                        "got {}",
                        period * 1e6, wake_spin_us));
    }
    requirePositive(pause_ramp_time, "session.pause_ramp_time");
    requirePositive(return_speed, "session.return_speed");
    requirePositive(approach.speed, "session.approach_speed");
    if (!std::isfinite(approach.min_time) || approach.min_time < 0.0) {
        throw std::invalid_argument("session.approach_min_time must be zero or positive");
    }
    for (int j = 0; j < kJoints; ++j) {
        if (approach.speed >= safety.velocity_limit[j]) {
            throw std::invalid_argument(fmt::format(
                "session.approach_speed ({} rad/s) must be below safety.velocity_limit of joint "
                "{} ({} rad/s)",
                approach.speed, j + 1, safety.velocity_limit[j]));
        }
    }
    if (!std::isfinite(rest_hold_time) || rest_hold_time < 0.0) {
        throw std::invalid_argument("session.rest_hold_time must be zero or positive");
    }
    hold.validate();
    if (telemetry_capacity < 16 || event_capacity < 16) {
        throw std::invalid_argument("session ring capacities must be at least 16");
    }
    safety.validate();
}

}  // namespace exo
