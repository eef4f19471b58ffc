#include "core/exercise/exercise.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/exercise/smootherstep.h"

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
    // Past the ramp-in (or without one) r = 1 and the plain sinusoid above is exact.
    const double T = exercise.ramp_in;
    if (!(T > 0.0) || t >= T) return d;
    // q = A + r w, w = B sin(.): dq = r' w + r w', ddq = r'' w + 2 r' w' + r w''.
    const SmootherStep ramp = smootherStep(t / T);
    const double dr = ramp.dr / T;
    const double ddr = ramp.ddr / (T * T);
    for (int j = 0; j < kJoints; ++j) {
        const double A = exercise.joints[j].A;
        const double w = d.q[j] - A;
        const double dw = d.dq[j];
        const double ddw = d.ddq[j];
        d.q[j] = A + ramp.r * w;
        d.dq[j] = dr * w + ramp.r * dw;
        d.ddq[j] = ddr * w + 2.0 * dr * dw + ramp.r * ddw;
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

void validateRampIn(const Exercise& e) {
    if (!std::isfinite(e.ramp_in) || e.ramp_in < 0.0) {
        throw std::invalid_argument(fmt::format(
            "exercise '{}': ramp_in must be 0 (no ramp-in) or a positive number of seconds (got "
            "{})",
            e.name, e.ramp_in));
    }
    if (e.ramp_in >= e.duration) {
        throw std::invalid_argument(
            fmt::format("exercise '{}': ramp_in {} s must be shorter than the duration {} s",
                        e.name, e.ramp_in, e.duration));
    }
}

// Peak |dq_d| and |ddq_d| of one joint, bounded over the ramp-in: with r' <= 1.875 / T and
// |r''| <= 5.774 / T^2, |dq| <= |B| (omega + max r') and |ddq| <= |B| (omega^2 + 2 omega
// max r' + max |r''|). Without a ramp-in these are the sinusoid's own peaks.
struct Peaks {
    double velocity;
    double acceleration;
};

Peaks peaksOf(const JointSinusoid& s, double ramp_in) {
    const double b = std::fabs(s.B);
    if (!(ramp_in > 0.0)) return {b * s.omega, b * s.omega * s.omega};
    const double slope = kSmootherStepMaxSlope / ramp_in;
    const double curvature = kSmootherStepMaxCurvature / (ramp_in * ramp_in);
    return {b * (s.omega + slope), b * (s.omega * s.omega + 2.0 * s.omega * slope + curvature)};
}

}  // namespace

void validateExercise(const Exercise& exercise, const std::array<JointLimits, kJoints>& limits) {
    if (!std::isfinite(exercise.duration) || exercise.duration <= 0.0) {
        throw std::invalid_argument(
            fmt::format("exercise '{}': duration must be a positive number of seconds (got {})",
                        exercise.name, exercise.duration));
    }
    validateRampIn(exercise);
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
        const Peaks plain = peaksOf(s, 0.0);
        const Peaks ramped = peaksOf(s, exercise.ramp_in);
        if (plain.velocity > lim.velocity_max) {
            throw std::invalid_argument(fmt::format(
                "{}: peak desired velocity |B| omega = {:.4f} rad/s exceeds the velocity limit "
                "{:.4f} rad/s",
                who, plain.velocity, lim.velocity_max));
        }
        if (plain.acceleration > lim.acceleration_max) {
            throw std::invalid_argument(fmt::format(
                "{}: peak desired acceleration |B| omega^2 = {:.4f} rad/s^2 exceeds the "
                "acceleration limit {:.4f} rad/s^2",
                who, plain.acceleration, lim.acceleration_max));
        }
        if (ramped.velocity > lim.velocity_max) {
            throw std::invalid_argument(fmt::format(
                "{}: over the ramp_in of {} s the desired velocity may reach {:.4f} rad/s, above "
                "the velocity limit {:.4f} rad/s; make ramp_in longer",
                who, exercise.ramp_in, ramped.velocity, lim.velocity_max));
        }
        if (ramped.acceleration > lim.acceleration_max) {
            throw std::invalid_argument(fmt::format(
                "{}: over the ramp_in of {} s the desired acceleration may reach {:.4f} rad/s^2, "
                "above the acceleration limit {:.4f} rad/s^2; make ramp_in longer",
                who, exercise.ramp_in, ramped.acceleration, lim.acceleration_max));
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
