#include "core/exercise/exercise.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace exo {

DesiredState desiredAt(const Exercise& exercise, double t) noexcept {
    DesiredState d;
    for (int j = 0; j < kJoints; ++j) {
        const auto& s = exercise.joints[j];
        const double phase = s.omega * t + s.phi;
        const double sn = std::sin(phase);
        const double cs = std::cos(phase);
        d.q[j] = s.A + s.B * sn;
        d.dq[j] = s.B * s.omega * cs;
        d.ddq[j] = -s.B * s.omega * s.omega * sn;
    }
    return d;
}

Vec2 startPosition(const Exercise& exercise) noexcept {
    return exercise.start_position ? *exercise.start_position : desiredAt(exercise, 0.0).q;
}

Exercise paperProtocol() {
    constexpr double pi = std::numbers::pi;
    Exercise e;
    e.name = "paper";
    e.joints[0] = {pi / 10.0, pi / 10.0, 0.4, 0.0};
    e.joints[1] = {pi / 4.0, pi / 10.0, 0.5, -pi / 2.0};
    e.duration = 40.0;
    e.start_position = Vec2(0.0, pi / 4.0);
    return e;
}

namespace {

std::string jointLabel(int j) { return fmt::format("joint {} ({})", j + 1, kJointNames[j]); }

}  // namespace

void validateExercise(const Exercise& exercise, const std::array<JointLimits, kJoints>& limits) {
    if (!std::isfinite(exercise.duration) || exercise.duration <= 0.0) {
        throw std::invalid_argument(
            fmt::format("exercise '{}': duration must be a positive number of seconds (got {})",
                        exercise.name, exercise.duration));
    }
    for (int j = 0; j < kJoints; ++j) {
        const auto& s = exercise.joints[j];
        const auto& lim = limits[j];
        const std::string who = fmt::format("exercise '{}', {}", exercise.name, jointLabel(j));
        if (!std::isfinite(s.A) || !std::isfinite(s.B) || !std::isfinite(s.omega) ||
            !std::isfinite(s.phi)) {
            throw std::invalid_argument(who + ": A, B, omega and phi must be finite numbers");
        }
        if (s.omega < 0.0) {
            throw std::invalid_argument(fmt::format(
                "{}: omega must be zero or positive (got {} rad/s); use phi for the phase", who,
                s.omega));
        }
        const double amplitude = std::fabs(s.B);
        const double lowest = s.A - amplitude;
        const double highest = s.A + amplitude;
        if (lowest < lim.position_min) {
            throw std::invalid_argument(
                fmt::format("{}: the desired angle goes down to {:.4f} rad (A - |B|), below the "
                            "range-of-motion "
                            "minimum {:.4f} rad",
                            who, lowest, lim.position_min));
        }
        if (highest > lim.position_max) {
            throw std::invalid_argument(fmt::format(
                "{}: the desired angle goes up to {:.4f} rad (A + |B|), above the range-of-motion "
                "maximum {:.4f} rad",
                who, highest, lim.position_max));
        }
        const double peak_velocity = amplitude * s.omega;
        if (peak_velocity > lim.velocity_max) {
            throw std::invalid_argument(fmt::format(
                "{}: peak desired velocity |B| omega = {:.4f} rad/s exceeds the velocity limit "
                "{:.4f} rad/s",
                who, peak_velocity, lim.velocity_max));
        }
        const double peak_acceleration = amplitude * s.omega * s.omega;
        if (peak_acceleration > lim.acceleration_max) {
            throw std::invalid_argument(fmt::format(
                "{}: peak desired acceleration |B| omega^2 = {:.4f} rad/s^2 exceeds the "
                "acceleration limit {:.4f} rad/s^2",
                who, peak_acceleration, lim.acceleration_max));
        }
        if (exercise.start_position) {
            const double q0 = (*exercise.start_position)[j];
            if (!std::isfinite(q0) || q0 < lim.position_min || q0 > lim.position_max) {
                throw std::invalid_argument(
                    fmt::format("{}: start position {:.4f} rad is outside the range of motion "
                                "[{:.4f}, {:.4f}] rad",
                                who, q0, lim.position_min, lim.position_max));
            }
        }
    }
}

}  // namespace exo
